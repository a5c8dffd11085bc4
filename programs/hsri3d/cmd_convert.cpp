// hsri3d convert IN -o OUT [--units report|si] [--unit N=FILE ...]: card deck to scenario and
// scenario to card deck (docs/scenario.md). The direction comes from OUT's extension: .yaml or
// .yml writes a scenario, anything else a deck. OUT is written whole or not at all.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "command.h"
#include "hsri3d/deck/deck.h"
#include "hsri3d/output/results_csv.h"
#include "hsri3d/scenario/scenario.h"
#include "unit_map.h"

namespace fs = std::filesystem;

namespace hsri3d::cli {
namespace {

struct ConvertArgs {
  std::string input, output, units = "report";
  std::vector<std::string> unit_files;
};

bool is_yaml_name(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  return ext == ".yaml" || ext == ".yml";
}

[[noreturn]] void bad_input(const DeckError& e, const std::string& file) {
  fail(std::string(e.what()) + "\n" + std::to_string(e.error_count()) + " error(s) in " + file +
           "; nothing was written",
       kExitBadInput);
}

void convert(const ConvertArgs& a) {
  std::ifstream in(a.input, std::ios::binary);
  if (!in) fail(a.input + ": cannot open the file", kExitBadInput);
  std::ostringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  const bool from_scenario = looks_like_scenario(text);
  std::string result;
  try {
    if (is_yaml_name(a.output)) {
      std::vector<CardRecord> cards;
      if (from_scenario) {
        DiagnosticList diagnostics;
        cards = cards_from_scenario(text, a.input, diagnostics);
        read_scenario_text(text, a.input);  // every problem of the file, or none
      } else {
        cards = read_deck_text(text, a.input, parse_unit_map(a.unit_files)).cards;
      }
      result =
          scenario_from_cards(cards, a.units == "si" ? ScenarioUnits::SI : ScenarioUnits::Report);
    } else {
      // A deck written again is the deck of its scenario (Q cards followed, one card each).
      const std::string scenario =
          from_scenario ? text
                        : scenario_from_cards(
                              read_deck_text(text, a.input, parse_unit_map(a.unit_files)).cards,
                              ScenarioUnits::Report);
      result = deck_from_scenario(scenario, a.input);
    }
  } catch (const DeckError& e) {
    bad_input(e, a.input);
  }
  write_file_atomically(a.output, result);
}

const RegisterCommand convert_command(
    "convert",
    "Convert a card deck to a scenario (YAML) or a scenario to a card deck; OUT's extension "
    "(.yaml/.yml or another) says which",
    [](CLI::App* sub) {
      auto args = std::make_shared<ConvertArgs>();
      sub->add_option("input", args->input, "card deck or scenario")->required();
      sub->add_option("-o,--output", args->output,
                      "output file: .yaml/.yml a scenario, else a deck")
          ->required();
      sub->add_option("--units", args->units,
                      "units of a scenario written: report (in, lb, s, deg; default) or si")
          ->check(CLI::IsMember({"report", "si"}));
      sub->add_option("--unit", args->unit_files,
                      "map logical unit N (0-9) of Q cards to FILE: N=FILE");
      sub->callback([args] { convert(*args); });
    });

}  // namespace
}  // namespace hsri3d::cli
