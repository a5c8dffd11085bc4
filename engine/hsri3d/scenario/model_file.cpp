// A file of decks or a scenario, told apart by the content: a scenario's first line that is
// neither blank nor a comment begins with its format key (hsri3d_scenario: 1), which no card
// deck can (column 1 of a card is its letter and "h" is none).

#include <fstream>
#include <sstream>

#include "hsri3d/scenario/scenario.h"

namespace hsri3d {

DeckSet read_model_file(const std::string& path, const std::map<int, std::string>& units) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    DeckDiagnostic d;
    d.where = SourceLocation{path, 0, 0, 0};
    d.message = "cannot open the file";
    throw DeckError({d});
  }
  std::ostringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  const bool scenario = looks_like_scenario(text);
  DeckSet set = scenario ? read_scenario_text(text, path) : read_deck_text(text, path, units);
  // Every Model carries its file's scenario (a deck's in the report's units) for the results.
  const std::string yaml = scenario ? text : scenario_from_cards(set.cards, ScenarioUnits::Report);
  for (Model& m : set.decks) m.scenario = yaml;
  return set;
}

}  // namespace hsri3d
