#pragma once
// The exit codes of every hsri3d subcommand (README, "Exit codes"): one table, so that scripts
// and study drivers can tell bad input from a run that stopped from a failed gate.

namespace hsri3d::cli {

enum ExitCode : int {
  kExitDone = 0,        // done (also --help and --version)
  kExitFailure = 1,     // the program itself or the system failed (an output cannot be written)
  kExitBadInput = 2,    // bad input: a bad deck, file or data set, a missing file, a usage error
  kExitRunStopped = 3,  // a run stopped by a fatal error (report Table 19); what it had is kept
  kExitBelowGate = 4,   // an agreement or rating below a gate the user asked for
  // Stopped by Ctrl-C (SIGINT) before it was done, what it had kept whole (a study goes on
  // where it stopped when run again): 128 + SIGINT, as a shell reports a program it interrupted.
  kExitInterrupted = 130,
};

}  // namespace hsri3d::cli
