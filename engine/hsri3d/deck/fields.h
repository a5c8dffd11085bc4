#pragma once
// The table of card fields (Table 7 of the report), one entry per field of every kind of card:
// what it means, its unit on the card, the range the deck compiler checks, the value a scenario
// takes when it leaves the key out, and the scenario key that holds it. The deck compiler's
// messages, the scenario reader and writer (scenario/), the JSON Schema and docs/scenario.md are
// all made from this table, so that they cannot disagree.
//
// A scenario key is a path relative to the card's object ("mass", "inertia[0]", "yaw.spring");
// the object is the card's `object` path with "{}" standing for the name its field 1 selects
// ("segments.{}" with torso, head, legs for A field 1 = 1, 2, 3).

#include <string>
#include <vector>

#include "hsri3d/deck/card.h"

namespace hsri3d {

// The values a card field allows. The deck compiler checks every field against its range
// (with the message range_message() makes), the scenario reader's values reach the same check
// at their key, and the JSON Schema and docs/scenario.md state the same range.
enum class FieldRange {
  Any,          // any number
  NonNegative,  // >= 0
  Positive,     // > 0
  Whole,        // a whole number lo..hi (an enumeration when `choices` is given)
  Probability,  // 0..1
  AboveAtMost,  // lo < value <= hi (the edge constant of (2.5.2))
  Identifier,   // field 1: a whole number lo..hi that selects the object (segment, belt ...)
  Switch,       // read as zero or not zero: any number on a card, false/true in a scenario
  Sign,         // read by its sign (negative, zero, positive): any number on a card
  NonZero,      // read by its sign; zero is refused
  Pitch,        // an angle in degrees, but not 90 in magnitude (Table 7: (2.3.5) is singular)
  Text,         // an alphanumeric field
};

struct FieldSpec {
  int number = 0;            // as Table 7 numbers the fields of this kind of card
  const char* key = "";      // scenario key relative to the card's object; "" none (the writer
                             // derives the field: a count, a switch, the card's form)
  const char* meaning = "";  // as the deck compiler's messages print it (with the unit)
  const char* unit = "";     // unit on the card (a symbol of scenario/units.h), "" none
  FieldRange range = FieldRange::Any;
  double fallback = 0.0;       // the value a scenario takes when the key is absent
  const char* choices = "";    // "name=value|name=value": names a scenario writes for values
  double lo = 0, hi = 0;       // Whole, Identifier, AboveAtMost
  const char* refers_to = "";  // "contacts" or "ellipsoids": the value is a number of one
  const char* note = "";       // why the range is what it is ("the 1971 model has 10 ellipsoids")
  double zero_takes = 0.0;     // the report's default that a zero or blank stands for (X form 0)
};

// Whether `v` lies in the field's range.
bool in_range(const FieldSpec& f, double v);

// What the field's range asks for, as the compiler's messages say it ("must not be negative",
// "expected a whole number 1-10 (the 1971 model has 10 ellipsoids)"); "" for Any and Text.
std::string range_expected(const FieldSpec& f);

// The compiler's message for a value outside the range: range_expected() + ", found " + found.
std::string range_message(const FieldSpec& f, const std::string& found);

// The range in a few symbols for the documentation (">= 0", "1-10", "> 0 and <= 0.5"); "" none.
std::string range_symbols(const FieldSpec& f);

struct CardSpec {
  char letter = ' ';
  CardKind kind = CardKind::Standard;
  const char* variant = "";  // A: "inertia"/"dimensions"; K: "full"/"forward"; X: "0"/"1"/"2"
  const char* object = "";   // scenario path of the object the card describes
  const char* names = "";    // "torso|head|legs": the name "{}" takes for field 1 = 1, 2, ...
  const char* summary = "";  // one line for the documentation
  std::vector<FieldSpec> fields;
  const FieldSpec* field(int n) const;
};

// Every card spec, in the order a scenario is written (and the cards of a deck made from it).
const std::vector<CardSpec>& card_specs();

// The spec of a card of this letter and kind (and variant when it has several); nullptr if none.
const CardSpec* card_spec(char letter, CardKind kind, const std::string& variant = "");

// The spec of a card record (its letter, kind and the variant its field 1 selects).
const CardSpec* card_spec(const CardRecord& card);

// The variant of a standard card: A "dimensions" when field 1 is negative, K "forward" when
// field 1 is zero, X its form; "" for cards of one kind only.
std::string card_variant(const CardRecord& card);

// The name `names` gives to an index (1-based); "" when out of range.
std::string spec_name(const char* names, int index);

// Choices of a field as (name, value).
std::vector<std::pair<std::string, double>> field_choices(const FieldSpec& f);

}  // namespace hsri3d
