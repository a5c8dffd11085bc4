// hsri3d: the HSRI three-dimensional crash victim simulator and its companion programs.
#include <iostream>

#include "command.h"
#include "exit_codes.h"
#include "hsri3d/simulation/process_memory.h"

int main(int argc, char** argv) {
  // A file of decks, a study's runs: each run reuses the memory the one before it freed.
  hsri3d::keep_freed_memory();
  CLI::App app{"hsri3d " HSRI3D_VERSION
               ": HSRI three-dimensional crash victim simulator (report of 1971, re-implemented)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("hsri3d ") + HSRI3D_VERSION);
  // Called with a subcommand's name first (`hsri3d run deck`), the program adds that subcommand
  // alone: adding the options of all twelve was 3.5 % of a run of the sample deck. Otherwise
  // (`hsri3d --help`, a name misspelt) it adds all, for the list and the messages.
  const hsri3d::cli::Command* named = nullptr;
  if (argc > 1)
    for (const auto& c : hsri3d::cli::commands())
      if (c.name == argv[1]) named = &c;
  auto add = [&app](const hsri3d::cli::Command& c) {
    c.setup(app.add_subcommand(c.name, c.description));
  };
  if (named)
    add(*named);
  else
    for (const auto& c : hsri3d::cli::commands()) add(c);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    if (e.what() && *e.what()) std::cerr << "hsri3d: " << e.what() << '\n';
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    // --help and --version end with success; every other parse error (unknown option, missing
    // argument, a file that does not exist, a value out of range) is bad input. CLI11's own codes
    // (105 and the like) are not ours.
    const int code = app.exit(e);
    return code == 0 ? hsri3d::cli::kExitDone : hsri3d::cli::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "hsri3d: " << e.what() << '\n';
    return hsri3d::cli::kExitFailure;
  }
  return hsri3d::cli::kExitDone;
}
