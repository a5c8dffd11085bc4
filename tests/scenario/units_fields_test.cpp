// The units table and the table of card fields: every unit a field names is in the units
// table, conversions are the defined factors, the deck compiler's field meanings come from the
// table, and every scenario key belongs to one field.

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "hsri3d/deck/compiler.h"
#include "hsri3d/deck/fields.h"
#include "hsri3d/scenario/deck_format.h"
#include "hsri3d/scenario/naming.h"
#include "hsri3d/scenario/schema.h"
#include "hsri3d/scenario/schema_keys.h"
#include "hsri3d/scenario/units.h"

namespace hsri3d {
namespace {

double convert(double v, const char* from, const char* to) {
  return convert_unit(v, *find_unit(from), *find_unit(to));
}

TEST(Units, EveryFieldUnitIsInTheTableAndNamedInItsMeaning) {
  for (const CardSpec& c : card_specs())
    for (const FieldSpec& f : c.fields) {
      if (!*f.unit) continue;
      EXPECT_NE(find_unit(f.unit), nullptr) << c.letter << " field " << f.number << ": " << f.unit;
      // The deck reader's messages say the same unit.
      EXPECT_NE(std::string(f.meaning).find(f.unit), std::string::npos)
          << c.letter << " field " << f.number << ": " << f.meaning;
    }
}

TEST(Units, ConversionsAreTheDefinedFactors) {
  EXPECT_DOUBLE_EQ(convert(0.4928, "m", "in"), 0.4928 / 0.0254);
  EXPECT_DOUBLE_EQ(convert(1, "kg", "lb s^2/in"), 0.0254 / 4.4482216152605);
  EXPECT_DOUBLE_EQ(convert(43.8, "kN/m", "lb/in"), 43800 * 0.0254 / 4.4482216152605);
  EXPECT_DOUBLE_EQ(convert(1, "g", "m/s^2"), 386.4 * 0.0254);  // the report's g
  EXPECT_DOUBLE_EQ(convert(9.81, "m/s^2", "ft/s^2"), 9.81 / 0.3048);
  EXPECT_DOUBLE_EQ(convert(180, "deg", "rad"), 3.14159265358979323846);
  EXPECT_DOUBLE_EQ(convert(30, "ms", "s"), 0.03);
  EXPECT_DOUBLE_EQ(convert(1, "N m/rad", "in lb/rad"), 1 / (4.4482216152605 * 0.0254));
  // The same unit converts exactly (a deck's numbers stay the deck's).
  EXPECT_EQ(convert(19.4, "in", "in"), 19.4);
  EXPECT_EQ(convert(0.234, "lbf s^2/in", "lb s^2/in"), 0.234);
}

TEST(Units, SiUnitsOfTheCardUnits) {
  EXPECT_EQ(si_unit_for("in"), "m");
  EXPECT_EQ(si_unit_for("lb s^2/in"), "kg");
  EXPECT_EQ(si_unit_for("in lb s/rad"), "N m s/rad");
  EXPECT_EQ(si_unit_for("g"), "m/s^2");
  EXPECT_EQ(si_unit_for("ft/s^2"), "m/s^2");
  EXPECT_EQ(si_unit_for("min"), "s");
  EXPECT_EQ(si_unit_for("deg"), "deg");  // degrees stay (SI accepts them for plane angles)
}

TEST(Units, ValuesWithUnits) {
  std::string problem;
  auto v = parse_value_with_unit("19.4 in", problem);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->value, 19.4);
  EXPECT_EQ(v->unit, "in");
  v = parse_value_with_unit("-1.5e-3 lb s^2/in", problem);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->value, -1.5e-3);
  EXPECT_EQ(v->unit, "lb s^2/in");
  v = parse_value_with_unit("0.455", problem);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->unit, "");
  EXPECT_FALSE(parse_value_with_unit("19.4in", problem));
  EXPECT_EQ(problem, "\"19.4in\": put a blank between the number and its unit");
  EXPECT_FALSE(parse_value_with_unit("in 19.4", problem));
  EXPECT_EQ(problem, "\"in 19.4\" does not start with a number");
}

TEST(Fields, TheCompilerMeaningsComeFromTheTable) {
  DiagnosticList list;
  const CardRecord l = make_card_record(CardKind::Standard, 'L', "L1.       0.", {});
  EXPECT_EQ(field_meaning(l, 2), "anchor x in the vehicle, in");
  const CardRecord x = make_card_record(CardKind::Standard, 'X', "X1.", {});
  EXPECT_EQ(field_meaning(x, 6), "hip pitch lower limit, deg");
  const CardRecord a = make_card_record(CardKind::Standard, 'A', "A-1.", {});
  EXPECT_EQ(card_variant(a), "dimensions");
  EXPECT_EQ(std::string(card_spec('A', CardKind::Standard, "dimensions")->field(3)->key),
            "dimensions[0]");
}

TEST(Fields, EveryScenarioKeyBelongsToOneField) {
  std::set<std::string> seen;
  for (const auto& p : scenario::deck_key_patterns()) {
    EXPECT_TRUE(seen.insert(p.pattern).second) << p.pattern;
    EXPECT_FALSE(p.meaning.empty()) << p.pattern;
  }
  EXPECT_TRUE(seen.count("belts.*.slack"));
  EXPECT_TRUE(seen.count("contacts.*.corners[].middle[]"));
  EXPECT_TRUE(seen.count("vehicle.pulses.*.points[][]"));
  EXPECT_EQ(scenario::fixed_length("ellipsoids.*.center[]"), 3u);
  EXPECT_EQ(scenario::fixed_length("integration.weights[]"), 12u);
  EXPECT_EQ(scenario::fixed_length("contacts.*.corners[]"), std::nullopt);
}

TEST(DeckFormat, NumbersFitTheirFieldsAndReadBack) {
  EXPECT_EQ(scenario::format_field(19.4, 10), "19.4");
  EXPECT_EQ(scenario::format_field(0.0005, 9), ".0005");
  EXPECT_EQ(scenario::format_field(-0.25, 10), "-.25");
  EXPECT_EQ(scenario::format_field(3, 10), "3.");
  EXPECT_EQ(scenario::format_field(1e-7, 10), ".0000001");
  EXPECT_EQ(scenario::format_field(1.5e-12, 10), "   1.5E-12");
  // An SI value in inches holds as many digits as the field has.
  EXPECT_EQ(scenario::format_field(0.4928 / 0.0254, 10), "19.4015748");
  EXPECT_EQ(scenario::format_field(1.0 / 3.0, 8), ".3333333");
}

TEST(Naming, KeysFromLabelsAndNearMisses) {
  EXPECT_EQ(scenario::key_for_label("SEAT CUSHION", "contact", 2), "seat_cushion");
  EXPECT_EQ(scenario::label_for_key("seat_cushion"), "SEAT CUSHION");
  EXPECT_EQ(scenario::key_for_label("", "contact", 7), "contact_7");
  EXPECT_EQ(scenario::number_in_name("contact", "contact_7"), 7);
  EXPECT_EQ(scenario::did_you_mean("slak", {"slack", "anchor", "damping"}), "slack");
  EXPECT_EQ(scenario::did_you_mean("zebra", {"slack", "anchor", "damping"}), "");
}

std::string read_source(const std::string& relative) {
  std::ifstream in(std::string(HSRI3D_SOURCE_DIR) + "/" + relative, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The schema and the key table in docs/ are what the table of card fields gives (hsri3d schema).
TEST(Fields, TheSchemaAndTheKeyTableInDocsAreWrittenFromTheTable) {
  EXPECT_EQ(read_source("docs/scenario.schema.json"), scenario_schema().dump(2) + "\n")
      << "run: build/hsri3d schema > docs/scenario.schema.json";
  const std::string md = read_source("docs/scenario.md");
  const std::string begin = "<!-- keys:begin -->\n", end = "<!-- keys:end -->";
  const auto a = md.find(begin), b = md.find(end);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(md.substr(a + begin.size(), b - a - begin.size()), scenario_keys_markdown())
      << "write build/hsri3d schema --markdown between the markers of docs/scenario.md";
  // A few keys as the table gives them, with their ranges.
  EXPECT_NE(scenario_keys_markdown().find("| `belts.*.slack` | slack at t=0, in (negative "
                                          "preloads) | `in` (in, m, mm, cm, ft) |  | M 6 |"),
            std::string::npos);
  EXPECT_NE(
      scenario_keys_markdown().find("| `contacts.*.edge_constant` | edge constant lambda |  | "
                                    "> 0 and <= 0.5 (equation 2.5.2) | J 2 |"),
      std::string::npos);
}

}  // namespace
}  // namespace hsri3d
