#pragma once
// The keys a scenario may hold, made from the table of card fields (deck/fields.h) and the few
// structural keys of the format, as patterns: "*" for a name the scenario chooses
// (ellipsoids.*.center), "[]" for a list item. The reader checks every key against them (unknown
// keys, with "did you mean"); the JSON Schema and docs/scenario.md are written from them.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hsri3d/deck/fields.h"

namespace hsri3d::scenario {

struct KeyPattern {
  std::string pattern;  // "contacts.*.corners[].middle[]"
  std::string meaning;  // "corner 1 (middle) x, in" or what a structural key is
  std::string unit;     // unit on the card, "" none
  std::string choices;  // "behind|in_front", "" none
  std::string kind;     // "number", "text", "choice", "name", "flag", "integer"
  char card = ' ';      // the card it fills (' ' structural)
  int field = 0;
  const FieldSpec* spec = nullptr;  // the card field's entry in the table (its range), or none
};

// The steps of a pattern: "contacts.*.corners[].time" -> contacts, *, corners, [], time.
std::vector<std::string> pattern_steps(const std::string& pattern);

// Every key of one deck (the top of a scenario and each run), in table order.
const std::vector<KeyPattern>& deck_key_patterns();

// The keys that may stand directly under `pattern` ("" for the top of the scenario).
std::vector<std::string> keys_under(const std::string& pattern);

// keys_under remembered per pattern: a scenario's maps of one kind (its 25 contact surfaces,
// its corners) share their pattern, and keys_under goes through every key of the table. For one
// reading or writing of a scenario (one thread); a list stays where it is while others are added.
class KeysUnder {
 public:
  const std::vector<std::string>& operator()(const std::string& pattern);

 private:
  std::map<std::string, std::vector<std::string>, std::less<>> known_;
};

// The length a list at `pattern` must have (3 for vectors), or nullopt when any.
std::optional<std::size_t> fixed_length(const std::string& pattern);

}  // namespace hsri3d::scenario
