// One table of card fields (deck/fields.h), really one: for every field with a range, a value
// just outside it is refused by the deck compiler with the table's message at its card and
// field; the same value in a scenario is refused at its key with the same message; the JSON
// Schema's bounds are the table's; docs/scenario.md prints the same range. The values are
// set one at a time into the deck and the scenario of tests/fixtures/decks/all_cards.deck,
// which has every kind of card.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "hsri3d/deck/deck.h"
#include "hsri3d/deck/fields.h"
#include "hsri3d/scenario/deck_format.h"
#include "hsri3d/scenario/scenario.h"
#include "hsri3d/scenario/schema.h"
#include "hsri3d/scenario/schema_keys.h"
#include "model_compare.h"
#include "run_command.h"

namespace hsri3d {
namespace {

std::string source(const std::string& relative) {
  return std::string(HSRI3D_SOURCE_DIR) + "/" + relative;
}

// The all-cards deck made self-contained (its Q card's unit written inline) and its scenario.
struct Base {
  std::string deck, yaml;
};
const Base& base() {
  static const Base b = [] {
    const DeckSet set = read_deck_file(source("tests/fixtures/decks/all_cards.deck"),
                                       {{1, source("tests/fixtures/decks/all_cards_unit1.deck")}});
    Base out;
    out.yaml = scenario_from_cards(set.cards, ScenarioUnits::Report);
    out.deck = deck_from_scenario(out.yaml, "base.yaml");
    return out;
  }();
  return b;
}

bool checked_field(const FieldSpec& f) {
  switch (f.range) {
    case FieldRange::NonNegative:
    case FieldRange::Positive:
    case FieldRange::Whole:
    case FieldRange::Probability:
    case FieldRange::AboveAtMost:
    case FieldRange::Identifier:
    case FieldRange::NonZero:
    case FieldRange::Pitch:
      return true;
    default:
      return false;
  }
}

// Values just outside the range (and one just inside, for the schema's patterns).
std::vector<double> outside(const FieldSpec& f) {
  switch (f.range) {
    case FieldRange::NonNegative:
      return {-0.001};
    case FieldRange::Positive:
      return {0.0, -0.001};
    case FieldRange::Whole:
    case FieldRange::Identifier:
      return {f.lo - 1, f.hi + 1};
    case FieldRange::Probability:
      return {-0.001, 1.001};
    case FieldRange::AboveAtMost:
      return {f.lo, f.hi + 0.001};
    case FieldRange::NonZero:
      return {0.0};
    case FieldRange::Pitch:
      return {90.0, -90.0};
    default:
      return {};
  }
}
double inside(const FieldSpec& f) {
  switch (f.range) {
    case FieldRange::NonNegative:
      return 0.0;
    case FieldRange::Positive:
      return 0.001;
    case FieldRange::Probability:
      return 1.0;
    case FieldRange::AboveAtMost:
      return f.hi;
    case FieldRange::Pitch:
      return 89.99;
    default:
      return f.lo;
  }
}

// The kind of card a field of the table is on.
CardKind kind_of(const FieldSpec& f) {
  for (const CardSpec& c : card_specs())
    for (const FieldSpec& g : c.fields)
      if (&g == &f) return c.kind;
  return CardKind::Standard;
}

int width(CardKind kind, int field) {
  for (const FieldLayout& l : card_layout(kind))
    if (l.number == field) return l.end - l.begin + 1;
  return 0;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}

// The first card record of the spec in the cards of a deck (specials included).
const CardRecord* find_card(const std::vector<CardRecord>& cards, const CardSpec& spec) {
  for (const CardRecord& c : cards) {
    if (card_spec(c) == &spec) return &c;
    for (const CardRecord& s : c.special)
      if (card_spec(s) == &spec) return &s;
  }
  return nullptr;
}

bool has_error(const std::vector<DeckDiagnostic>& all, const std::string& key, int line, int field,
               const std::string& message) {
  for (const DeckDiagnostic& d : all)
    if (d.is_error() && d.where.line == line && d.message == message &&
        (key.empty() ? d.field == field : d.key == key))
      return true;
  return false;
}

std::string list(const std::vector<DeckDiagnostic>& all) {
  std::string s;
  for (const auto& d : all) s += d.text() + "\n";
  return s;
}

std::vector<DeckDiagnostic> deck_errors(const std::string& text) {
  try {
    read_deck_text(text, "t.deck");
  } catch (const DeckError& e) {
    return e.diagnostics();
  }
  return {};
}

std::vector<DeckDiagnostic> scenario_errors(const std::string& text) {
  try {
    read_scenario_text(text, "t.yaml");
  } catch (const DeckError& e) {
    return e.diagnostics();
  }
  return {};
}

// The concrete key path of the first value of `pattern` ("contacts.*.corners[].time") in the
// scenario, and its node; "" when the scenario has none.
std::string concrete(const YAML::Node& node, const std::vector<std::string>& steps, std::size_t i,
                     const std::string& path, YAML::Node& found) {
  if (i == steps.size()) {
    if (!node.IsScalar()) return "";
    found.reset(node);
    return path;
  }
  const std::string& s = steps[i];
  if (s == "[]") {
    if (!node.IsSequence()) return "";
    for (std::size_t k = 0; k < node.size(); ++k) {
      std::string p = concrete(node[k], steps, i + 1, path + "[" + std::to_string(k) + "]", found);
      if (!p.empty()) return p;
    }
    return "";
  }
  if (!node.IsMap()) return "";
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (s != "*" && s != key) continue;
    std::string p =
        concrete(it->second, steps, i + 1, path.empty() ? key : path + "." + key, found);
    if (!p.empty()) return p;
  }
  return "";
}

// The schema of a key pattern's value.
nlohmann::ordered_json schema_at(const nlohmann::ordered_json& root, const std::string& pattern) {
  nlohmann::ordered_json n = root;
  for (const std::string& s : scenario::pattern_steps(pattern)) {
    if (s == "[]")
      n = n.at("items");
    else if (s != "*" && n.contains("properties") && n["properties"].contains(s))
      n = n["properties"][s];
    else
      n = n.at("additionalProperties");
  }
  return n;
}

std::string scalar_text(const scenario::KeyPattern& k, double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  if (*k.spec->refers_to)
    return std::string(k.spec->refers_to[0] == 'c' ? "contact_" : "ellipsoid_") + s.str();
  return k.unit.empty() ? s.str() : s.str() + " " + std::string(k.spec->unit);
}

// The deck with fields of one card set to the given texts (in the fields' columns).
std::string deck_with(const std::vector<std::string>& lines, const CardRecord& card,
                      const std::map<int, std::string>& fields, char letter) {
  std::vector<std::string> l = lines;
  std::string& line = l[card.where.line - 1];
  line.resize(80, ' ');
  if (letter != ' ') line[0] = letter;
  for (const auto& [number, text] : fields) {
    const CardField* f = card.field(number);
    std::string padded = text;
    padded.resize(f->column_end - f->column_begin + 1, ' ');
    line.replace(f->column_begin - 1, padded.size(), padded);
  }
  std::string deck;
  for (const auto& x : l) deck += x + "\n";
  return deck;
}

TEST(FieldsAgree, TheDeckCompilerRefusesJustOutsideEveryRangeWithTheTablesMessage) {
  const Base& b = base();
  const DeckSet set = read_deck_text(b.deck, "t.deck");
  const auto lines = lines_of(b.deck);
  int tested = 0;
  for (const CardSpec& spec : card_specs()) {
    const CardRecord* card = find_card(set.cards, spec);
    std::map<int, std::string> form;
    // The deck's K card is of the full form; K field 1 = 0 makes it the forward form (its
    // fields 2-8 are forward structure contacts).
    if (!card && spec.letter == 'K') {
      card = find_card(set.cards, *card_spec('K', CardKind::Standard, "full"));
      form[1] = "0.";
    }
    // Its N cards are of the linear tables; N field 1 = 4 makes one angular.
    char letter = ' ';
    if (!card && spec.letter == 'N') {
      card = find_card(set.cards, *card_spec('N', CardKind::Standard, "linear"));
      form[1] = "4.";
    }
    // It has no O card (the scenario holds the points that remain): an N card made one.
    if (!card && spec.letter == 'O') {
      card = find_card(set.cards, *card_spec('N', CardKind::Standard, "linear"));
      letter = 'O';
      form = {{1, *spec.variant == 'd' ? "7." : "1."}, {2, "0."}, {3, ".1"}};
    }
    for (const FieldSpec& f : spec.fields) {
      if (!checked_field(f)) continue;
      // The number of time points is how many cards follow; tests/deck/limits_test.cpp has
      // its limit. A negative time of a P card ends the sequence (Table 7).
      if (spec.letter == 'J' && f.number == 2) continue;
      if (spec.letter == 'P') continue;
      ASSERT_NE(card, nullptr) << spec.letter << " " << spec.variant << ": not in the deck";
      for (double v : outside(f)) {
        // Table 7 is the debug table: an N card naming it has its own message.
        if (spec.letter == 'N' && v == 7) v = 8;
        // A's sign selects its form: the magnitude is checked.
        if (spec.letter == 'A' && f.number == 1) v = v < 1 ? 0 : (*spec.variant == 'd' ? -v : v);
        std::map<int, std::string> fields = form;
        // The first zero among K's forward structure contacts ends the card (Table 7).
        if (spec.letter == 'K')
          for (int g = *spec.variant == 'f' && form.empty() ? 5 : 2; g < f.number; ++g)
            fields[g] = "1.";
        const std::string text = scenario::format_field(v, width(card->kind, f.number));
        fields[f.number] = text;
        std::string found = text;
        found.erase(0, found.find_first_not_of(' '));
        const std::string message = range_message(f, found);
        const auto errors = deck_errors(deck_with(lines, *card, fields, letter));
        EXPECT_TRUE(has_error(errors, "", card->where.line, f.number, message))
            << spec.letter << " " << card_kind_name(spec.kind) << " " << spec.variant << " field "
            << f.number << " = " << text << ": expected \"" << message << "\" at line "
            << card->where.line << ", got:\n"
            << list(errors);
        ++tested;
      }
    }
  }
  EXPECT_GE(tested, 100);
}

TEST(FieldsAgree, AScenarioIsRefusedAtTheKeyWithTheSameRangeAndTheSchemaHasIt) {
  const Base& b = base();
  const auto schema = scenario_schema();
  int tested = 0;
  for (const scenario::KeyPattern& k : scenario::deck_key_patterns()) {
    if (!k.spec || !checked_field(*k.spec)) continue;
    const FieldSpec& f = *k.spec;
    const auto leaf = schema_at(schema, k.pattern);
    if (*f.choices) {
      // Named values: the schema's enum is the table's names; other names are refused.
      std::vector<std::string> names;
      for (const auto& [name, value] : field_choices(f)) names.push_back(name);
      const auto e = leaf.contains("enum") ? leaf["enum"] : leaf["anyOf"][1]["enum"];
      EXPECT_EQ(e.get<std::vector<std::string>>(), names) << k.pattern;
      continue;
    }
    YAML::Node root = YAML::Load(b.yaml);
    YAML::Node node;
    const std::string path = concrete(root, scenario::pattern_steps(k.pattern), 0, "", node);
    ASSERT_FALSE(path.empty()) << k.pattern << ": not in the scenario";
    for (double v : outside(f)) {
      // A reference names a contact or ellipsoid: contact_26 is number 26.
      if (*f.refers_to && v < f.lo) continue;
      YAML::Node doc = YAML::Load(b.yaml);
      YAML::Node at;
      concrete(doc, scenario::pattern_steps(k.pattern), 0, "", at);
      at = scalar_text(k, v);
      YAML::Emitter out;
      out << doc;
      const std::string text = out.c_str();
      YAML::Node again;
      concrete(YAML::Load(text), scenario::pattern_steps(k.pattern), 0, "", again);
      std::string found = scenario::format_field(v, width(kind_of(f), f.number));
      found.erase(0, found.find_first_not_of(' '));
      const std::string message = range_message(f, found);
      const auto errors = scenario_errors(text);
      EXPECT_TRUE(has_error(errors, path, again.Mark().line + 1, f.number, message))
          << path << " = " << scalar_text(k, v) << ": expected \"" << message << "\" at line "
          << again.Mark().line + 1 << ", got:\n"
          << list(errors);
      ++tested;
      // The schema refuses it too.
      if (!k.unit.empty()) {
        const std::regex re(leaf.at("pattern").get<std::string>(), std::regex::ECMAScript);
        EXPECT_FALSE(std::regex_match(scalar_text(k, v), re)) << k.pattern << " " << v;
        EXPECT_TRUE(std::regex_match(scalar_text(k, inside(f)), re)) << k.pattern;
      }
    }
    if (k.unit.empty() && !*f.refers_to) {
      // The schema's bounds are the table's.
      const bool above = f.range == FieldRange::Positive || f.range == FieldRange::AboveAtMost;
      const double lo =
          f.range == FieldRange::Whole || f.range == FieldRange::AboveAtMost ? f.lo : 0.0;
      EXPECT_EQ(leaf.at(above ? "exclusiveMinimum" : "minimum").get<double>(), lo) << k.pattern;
      const bool bounded = f.range == FieldRange::Whole || f.range == FieldRange::AboveAtMost ||
                           f.range == FieldRange::Probability;
      if (bounded)
        EXPECT_EQ(leaf.at("maximum").get<double>(), f.range == FieldRange::Probability ? 1 : f.hi)
            << k.pattern;
      else
        EXPECT_FALSE(leaf.contains("maximum")) << k.pattern;
    }
  }
  EXPECT_GE(tested, 60);
  // Yaw, pitch and roll share a key pattern (initial.torso.angles[]); only the pitch has a
  // range (not 90 degrees in magnitude), which the compiler checks at its key.
  std::string yaml = b.yaml;
  const auto at = yaml.find("angles: [");
  ASSERT_NE(at, std::string::npos);
  const auto pitch = yaml.find(", ", at) + 2;
  yaml.replace(pitch, yaml.find(',', pitch) - pitch, "-90 deg");
  const auto line = std::count(yaml.begin(), yaml.begin() + static_cast<long>(pitch), '\n') + 1;
  const FieldSpec& f1 = *card_spec('F', CardKind::Standard)->field(1);
  EXPECT_TRUE(has_error(scenario_errors(yaml), "initial.torso.angles[1]", static_cast<int>(line), 1,
                        range_message(f1, "-90.")))
      << list(scenario_errors(yaml));
}

// The defaults agree: a scenario that gives one key of the R, S and U cards makes those cards
// with the table's values for the keys it leaves out, and its Model is the Model of the deck
// without those cards (the values the deck compiler uses when a card is absent).
TEST(FieldsAgree, TheTablesDefaultsAreTheCompilersWhenACardIsAbsent) {
  std::string deck;
  {
    std::ifstream in(source("examples/a045.deck"));
    std::string line;
    for (int n = 1; std::getline(in, line); ++n)
      if (n != 80 && n != 81 && n != 82 && n != 84) deck += line + "\n";  // R, S (2), U
  }
  const DeckSet without = read_deck_text(deck, "without.deck");
  YAML::Node doc = YAML::Load(scenario_from_cards(without.cards, ScenarioUnits::Report));
  ASSERT_FALSE(doc["integration"]);
  doc["output"]["recording"] = "none";                   // R field 6
  doc["integration"]["execution_time_limit"] = "0 min";  // S field 4
  doc["vehicle"]["pulses"]["x"]["multiplier"] = "1";     // U field 1
  YAML::Emitter out;
  out << doc;
  DiagnosticList diagnostics;
  const auto cards = cards_from_scenario(out.c_str(), "with.yaml", diagnostics);
  std::string letters;
  for (const CardRecord& c : cards) letters += c.letter;
  for (char c : {'R', 'S', 'U'}) EXPECT_NE(letters.find(c), std::string::npos) << c;
  const DeckSet with = read_scenario_text(out.c_str(), "with.yaml");
  test::ModelDiff diff;
  diff.model(without.decks.at(0), with.decks.at(0));
  EXPECT_TRUE(diff.differences().empty()) << diff.text();
}

// The program says the same: `hsri3d check` on a deck and on a scenario, exit code 2.
TEST(FieldsAgree, CheckRefusesBothFacesWithTheTablesMessage) {
  const FieldSpec& lambda = *card_spec('J', CardKind::ContactName)->field(2);
  std::string yaml = base().yaml;
  const auto at = yaml.find("edge_constant: 0.455");
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, 20, "edge_constant: 0.6");
  const std::string dir = std::string(HSRI3D_BINARY_DIR) + "/fields_agree";
  std::string out;
  test::run_command("mkdir -p " + dir, out);
  std::string deck = deck_from_scenario(base().yaml, "b.yaml");
  const auto name = deck.find("BACK SEAT           .455");
  ASSERT_NE(name, std::string::npos);
  deck.replace(name, 24, "BACK SEAT           .6  ");
  std::ofstream(dir + "/lambda.yaml") << yaml;
  std::ofstream(dir + "/lambda.deck") << deck;
  EXPECT_EQ(test::run_program("check " + dir + "/lambda.yaml", out), 2);
  EXPECT_NE(out.find("contacts.back_seat.edge_constant (edge constant lambda): " +
                     range_message(lambda, ".6")),
            std::string::npos)
      << out;
  EXPECT_EQ(test::run_program("check " + dir + "/lambda.deck", out), 2);
  EXPECT_NE(
      out.find("card J name card field 2 (edge constant lambda): " + range_message(lambda, ".6")),
      std::string::npos)
      << out;
}

}  // namespace
}  // namespace hsri3d
