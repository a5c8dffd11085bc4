#pragma once
// Scenarios: the YAML face of a data deck (docs/scenario.md). A scenario names what a deck
// numbers (contacts: {seat_cushion: ...}, belts: {left_shoulder: ...}), writes the unit beside
// every dimensional value, and holds the runs of a file of several decks as a list, each saying
// only what it changes. Cards and scenarios are two faces of one Model: the scenario reader
// makes the card records that the deck compiler (deck/compiler.h) compiles, field by field from
// the table of card fields (deck/fields.h), so the same checks apply and the Models are equal.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hsri3d/deck/card.h"
#include "hsri3d/deck/deck.h"
#include "hsri3d/deck/diagnostic.h"
#include "hsri3d/deck/fields.h"

namespace YAML {
class Node;
}

namespace hsri3d {

enum class ScenarioUnits { Report, SI };

// The first key of every scenario (its format and version), and how a file is told to be one.
inline constexpr const char* kScenarioKey = "hsri3d_scenario";
inline constexpr int kScenarioVersion = 1;
bool looks_like_scenario(const std::string& text);

// Card records (one deck or several, as read_card_records gives them) -> scenario text.
std::string scenario_from_cards(const std::vector<CardRecord>& cards, ScenarioUnits units);

// Scenario text -> the card records of its decks (each ended by a Z card); every problem goes
// to `diagnostics` with its file:line:column and key path.
std::vector<CardRecord> cards_from_scenario(const std::string& text, const std::string& name,
                                            DiagnosticList& diagnostics);

// Reads a scenario and compiles its decks; throws DeckError with every problem of the file.
DeckSet read_scenario_text(const std::string& text, const std::string& name);
// The same from the scenario already parsed (a study sets its runs' values into one parsed copy
// of its base instead of parsing each run's text, study/variant.h).
DeckSet read_scenario_node(const YAML::Node& root, const std::string& name);

// The columns of a card field of this kind of card for a scenario value's text, as the reader
// writes them (the value converted to the field's unit and written into the field's width):
// a study's runs rewrite the fields of its base's cards with them (study/variant.h). nullopt,
// with the reader's message in `problem`, for a text the field does not take.
std::optional<std::string> card_field_columns(CardKind kind, const FieldSpec& field,
                                              const std::string& text, std::string& problem);

// Reads a deck file or a scenario file, told apart by the content.
DeckSet read_model_file(const std::string& path, const std::map<int, std::string>& units = {});

// Deck text of a scenario (throws DeckError when it has errors).
std::string deck_from_scenario(const std::string& text, const std::string& name);

}  // namespace hsri3d
