// hsri3d check DECK [--unit N=FILE ...]: reads the deck(s) of a file (report 4.1) and prints a
// one-line summary per deck, or every error; exit code 2 on a bad deck.

#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "command.h"
#include "hsri3d/deck/deck.h"
#include "hsri3d/scenario/scenario.h"
#include "unit_map.h"

namespace {

const hsri3d::cli::RegisterCommand check_command(
    "check",
    "Read a deck or scenario file and report what it holds or what is "
    "wrong with it (exit code 2 on a bad deck)",
    [](CLI::App* cmd) {
      auto deck = std::make_shared<std::string>();
      auto units = std::make_shared<std::vector<std::string>>();
      cmd->add_option("DECK", *deck, "deck file (80-column cards, report 4.1) or scenario (YAML)")
          ->required();
      cmd->add_option("--unit", *units, "map logical unit N (0-9) of Q cards to FILE: N=FILE");
      cmd->callback([deck, units] {
        const std::map<int, std::string> map = hsri3d::cli::parse_unit_map(*units);
        try {
          const hsri3d::DeckSet set = hsri3d::read_model_file(*deck, map);
          for (const auto& w : set.warnings) std::cerr << w.text() << '\n';
          for (const auto& m : set.decks) std::cout << hsri3d::deck_summary(m) << '\n';
        } catch (const hsri3d::DeckError& e) {
          hsri3d::cli::fail(std::string(e.what()) + "\n" + std::to_string(e.error_count()) +
                                " error(s); no deck of " + *deck + " can run",
                            hsri3d::cli::kExitBadInput);
        }
      });
    });

}  // namespace
