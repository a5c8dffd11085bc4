#pragma once
// The hsri3d program is thin: each subcommand (run, query, picture, report, ...) lives in its own
// file and registers itself here; the engine does the work.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "exit_codes.h"
#include "hsri3d/simulation/time_history.h"

namespace hsri3d::cli {

// Adds a subcommand's options, arguments and callback to it. main makes the subcommand itself,
// with the command's name and description (a pointer: CLI11 passes subcommands so).
using CommandSetup = std::function<void(CLI::App* sub)>;

// A subcommand: its name (what the user types first), its one-line description (the help's
// list), and what fills it in.
struct Command {
  std::string name;
  std::string description;
  CommandSetup setup;
};

inline std::vector<Command>& commands() {
  static std::vector<Command> list;
  return list;
}

// Adds `name` to the program's subcommands. main adds only that subcommand when the program is
// called with it (tests/cli/exit_codes_test.cpp calls every one).
struct RegisterCommand {
  RegisterCommand(std::string name, std::string description, CommandSetup setup) {
    commands().push_back({std::move(name), std::move(description), std::move(setup)});
  }
};

// Ends the program with `code` (exit_codes.h) after printing `message` to stderr.
[[noreturn]] inline void fail(const std::string& message, int code) {
  throw CLI::RuntimeError(message, code);
}

// After the outputs of a run are written: a run that stopped on a fatal error (Table 19) ends the
// program with kExitRunStopped, saying where it stopped.
inline void end_if_stopped(const RunResult& run, const std::string& what) {
  if (!run.completed)
    fail(what + ": the run stopped at t = " + std::to_string(run.stop_time) +
             " s: " + run.stop_reason,
         kExitRunStopped);
}

}  // namespace hsri3d::cli
