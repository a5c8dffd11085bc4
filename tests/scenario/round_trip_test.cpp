// Card decks and scenarios are two faces of one Model: deck -> scenario -> deck gives the same
// Models (compared field by field) for every deck in examples/ and tests/fixtures/, scenario ->
// deck -> scenario the same scenario, in the report's units and in SI (to the printed precision
// of a deck field).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "every_deck.h"
#include "hsri3d/deck/deck.h"
#include "hsri3d/scenario/scenario.h"
#include "model_compare.h"

namespace hsri3d {
namespace {

std::string source(const std::string& relative) {
  return std::string(HSRI3D_SOURCE_DIR) + "/" + relative;
}

using test::DeckCase;

void expect_same_models(const DeckSet& a, const DeckSet& b, double tolerance,
                        const std::string& what) {
  ASSERT_EQ(a.decks.size(), b.decks.size()) << what;
  for (std::size_t i = 0; i < a.decks.size(); ++i) {
    test::ModelDiff diff(tolerance);
    diff.model(a.decks[i], b.decks[i]);
    EXPECT_TRUE(diff.differences().empty()) << what << " deck " << i + 1 << ":\n" << diff.text();
  }
}

class RoundTrip : public ::testing::TestWithParam<DeckCase> {};

TEST_P(RoundTrip, DeckScenarioDeckGivesTheSameModels) {
  const DeckCase& c = GetParam();
  const DeckSet deck = read_deck_file(source(c.path), c.units);
  ASSERT_GE(deck.decks.size(), 1u);
  const std::string yaml = scenario_from_cards(deck.cards, ScenarioUnits::Report);
  ASSERT_TRUE(looks_like_scenario(yaml));
  // The scenario's Models are the deck's, bit for bit.
  expect_same_models(deck, read_scenario_text(yaml, "s.yaml"), 0.0, "scenario");
  // The deck written from the scenario compiles to the same Models ...
  const std::string deck2 = deck_from_scenario(yaml, "s.yaml");
  ASSERT_FALSE(looks_like_scenario(deck2));
  const DeckSet again = read_deck_text(deck2, "again.deck");
  expect_same_models(deck, again, 0.0, "deck again");
  // ... and gives the same scenario.
  EXPECT_EQ(scenario_from_cards(again.cards, ScenarioUnits::Report), yaml);
}

TEST_P(RoundTrip, SiScenarioRoundTripsToTheDeckPrecision) {
  const DeckCase& c = GetParam();
  const DeckSet deck = read_deck_file(source(c.path), c.units);
  const std::string si = scenario_from_cards(deck.cards, ScenarioUnits::SI);
  EXPECT_NE(si.find("units: si"), std::string::npos);
  // Six significant digits in SI; a deck field holds more.
  expect_same_models(deck, read_scenario_text(si, "si.yaml"), 5e-6, "SI scenario");
  const std::string deck2 = deck_from_scenario(si, "si.yaml");
  const DeckSet again = read_deck_text(deck2, "si.deck");
  expect_same_models(deck, again, 5e-6, "SI deck");
  EXPECT_EQ(scenario_from_cards(again.cards, ScenarioUnits::SI), si);
}

INSTANTIATE_TEST_SUITE_P(EveryDeck, RoundTrip, ::testing::ValuesIn(test::every_deck()),
                         [](const ::testing::TestParamInfo<DeckCase>& i) {
                           return test::deck_case_name(i.param);
                         });

// The decks found are the ones the tests are meant to cover (a folder moved would lose them).
TEST(EveryDeck, TheExamplesAndFixturesAreFound) {
  std::vector<std::string> paths;
  for (const DeckCase& c : test::every_deck()) paths.push_back(c.path);
  EXPECT_EQ(paths,
            (std::vector<std::string>{"examples/a045.deck", "tests/fixtures/decks/all_cards.deck",
                                      "tests/fixtures/decks/energy_conservation.deck",
                                      "tests/fixtures/decks/report_limits.deck",
                                      "tests/fixtures/decks/variants.deck",
                                      "tests/fixtures/fuzz/deck/a045_pulse_1e30g.deck",
                                      "tests/fixtures/fuzz/deck/a045_torso_thrown.deck",
                                      "tests/fixtures/results/a045_short.deck"}));
  EXPECT_EQ(test::every_deck()[1].units.size(), 1u);  // all_cards.deck reads unit 1
}

TEST(MultiDeck, LaterRunsSayOnlyWhatTheyChange) {
  const DeckSet deck = read_deck_file(source("tests/fixtures/decks/variants.deck"));
  const std::string yaml = scenario_from_cards(deck.cards, ScenarioUnits::Report);
  const auto runs = yaml.find("\nruns:\n");
  ASSERT_NE(runs, std::string::npos);
  const std::string later = yaml.substr(runs);
  // Run 2 changes the shoulder belts' slack only (not their springs), removes the left pan edge.
  EXPECT_NE(later.find("left_shoulder:\n        slack: 1.5 in"), std::string::npos) << later;
  EXPECT_EQ(later.find("k1: 350"), std::string::npos) << later;
  EXPECT_NE(later.find("left_pan_edge:\n        number: 3\n        removed: true"),
            std::string::npos)
      << later;
  // The O card deleted .0025-.015 s of the X pulse and an N card added a point at .01 s.
  EXPECT_NE(later.find("delete: [[0.0025 s, 0.015 s]]"), std::string::npos) << later;
  EXPECT_NE(later.find("points:\n            - [0.01 s, -25 g]"), std::string::npos) << later;
  // Run 3 gives the torso's new mass only.
  EXPECT_NE(later.find("torso:\n        mass: 0.25 lb s^2/in\n"), std::string::npos) << later;
}

// The scenarios written by hand (examples/*.yaml, in SI or the report's units): the deck made
// from one compiles to its Models to the digits a card field holds, and the scenario written
// from that deck is a fixed point (scenario -> deck -> scenario gives the same scenario).
TEST(HandWritten, ExampleScenariosToDecksAndBack) {
  namespace fs = std::filesystem;
  int count = 0;
  for (const auto& e : fs::directory_iterator(source("examples"))) {
    if (e.path().extension() != ".yaml") continue;
    std::ifstream in(e.path());
    std::stringstream text;
    text << in.rdbuf();
    // Study files (docs/studies.md) live beside the scenarios; their first key says so.
    if (text.str().find("\nhsri3d_study:") != std::string::npos ||
        text.str().rfind("hsri3d_study:", 0) == 0)
      continue;
    ++count;
    const std::string name = e.path().filename().string();
    const DeckSet scenario = read_scenario_text(text.str(), name);
    const DeckSet deck = read_deck_text(deck_from_scenario(text.str(), name), "from.deck");
    expect_same_models(scenario, deck, 1e-6, name + " -> deck");
    for (ScenarioUnits units : {ScenarioUnits::Report, ScenarioUnits::SI}) {
      const std::string written = scenario_from_cards(deck.cards, units);
      const DeckSet again = read_deck_text(deck_from_scenario(written, "w.yaml"), "again.deck");
      EXPECT_EQ(scenario_from_cards(again.cards, units), written) << name;
      expect_same_models(deck, again, units == ScenarioUnits::SI ? 5e-6 : 0.0, name + " again");
    }
  }
  EXPECT_EQ(count, 4);
}

}  // namespace
}  // namespace hsri3d
