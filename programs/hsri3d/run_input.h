#pragma once
// RUN arguments of the subcommands that take a finished run or one to make: a results file
// (CSV or JSON, output/results_json.h) is read; anything else is a deck, which is run.

#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "command.h"
#include "hsri3d/deck/deck.h"
#include "hsri3d/output/results_json.h"
#include "hsri3d/scenario/scenario.h"
#include "hsri3d/simulation/simulate.h"

namespace hsri3d::cli {

struct RunInput {
  ResultsFile table;             // print-step results (from the file, or tabulated from the run)
  std::optional<RunResult> run;  // when RUN was a deck: the run, with its integration steps
};

inline RunInput load_run_input(const std::string& path, int deck_number = 1) {
  RunInput in;
  if (!std::filesystem::is_regular_file(path))
    fail(path + ": no such file (RUN: a results CSV/JSON or a deck)", kExitBadInput);
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".csv" || ext == ".json") {
    try {
      in.table = read_results(path);
    } catch (const ResultsError& e) {
      fail(e.what(), kExitBadInput);
    }
    return in;
  }
  DeckSet set;
  try {
    set = read_model_file(path);
  } catch (const DeckError& e) {
    for (const auto& d : e.diagnostics()) std::cerr << d.text() << '\n';
    fail(path + ": the deck has errors", kExitBadInput);
  }
  if (set.decks.empty()) fail(path + ": no data deck (a deck ends with a Z card)", kExitBadInput);
  if (deck_number < 1 || deck_number > static_cast<int>(set.decks.size()))
    fail(path + ": --deck-number " + std::to_string(deck_number) + " but the file has " +
             std::to_string(set.decks.size()) + " deck(s)",
         kExitBadInput);
  in.run = simulate(set.decks[static_cast<std::size_t>(deck_number - 1)]);
  if (!in.run->completed)
    std::cerr << path << ": the run stopped at t = " << in.run->stop_time
              << " s: " << in.run->stop_reason << '\n';
  in.table = tabulate(*in.run);
  if (in.table.deck_source.empty()) in.table.deck_source = path;
  return in;
}

}  // namespace hsri3d::cli
