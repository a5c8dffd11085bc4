#include "hsri3d/scenario/schema.h"

#include <algorithm>
#include <map>
#include <memory>
#include <vector>

#include "hsri3d/scenario/scenario.h"
#include "hsri3d/scenario/schema_keys.h"
#include "hsri3d/scenario/units.h"

namespace hsri3d {

namespace {

using scenario::KeyPattern;
using Json = nlohmann::ordered_json;

struct SchemaNode {
  std::vector<std::pair<std::string, std::unique_ptr<SchemaNode>>> properties;
  std::unique_ptr<SchemaNode> any;    // "*": names the scenario chooses
  std::unique_ptr<SchemaNode> items;  // "[]": list items
  const KeyPattern* leaf = nullptr;
  std::string path;  // pattern up to here

  SchemaNode& property(const std::string& key) {
    for (auto& [k, v] : properties)
      if (k == key) return *v;
    properties.emplace_back(key, std::make_unique<SchemaNode>());
    properties.back().second->path = path.empty() ? key : path + "." + key;
    return *properties.back().second;
  }
};

std::string regex_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (std::string("^$.|?*+()[]{}\\").find(c) != std::string::npos) out += '\\';
    out += c;
  }
  return out;
}

std::vector<std::string> split_bar(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size() && !s.empty()) {
    const auto end = s.find('|', start);
    out.push_back(s.substr(start, end == std::string::npos ? end : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

// The units a value of these card units may be written in: every unit of the same quantities.
std::vector<std::string> accepted_units(const std::string& card_units) {
  std::vector<std::string> out;
  for (const std::string& u : split_bar(card_units)) {
    const Unit* unit = find_unit(u);
    if (!unit) continue;
    for (const Unit& other : unit_table())
      if (std::string(other.quantity) == unit->quantity &&
          std::find(out.begin(), out.end(), other.symbol) == out.end())
        out.push_back(other.symbol);
  }
  return out;
}

// The number of a value with a unit, as a regular expression that allows what the field's
// range allows by its sign: no minus for values that must not be negative, and a digit other
// than zero as well for values that must be positive.
std::string signed_number_pattern(const FieldSpec* f) {
  const FieldRange r = f ? f->range : FieldRange::Any;
  if (r == FieldRange::Positive)
    return "\\+?([0-9]*[1-9][0-9]*\\.?[0-9]*|[0-9]*\\.[0-9]*[1-9][0-9]*)";
  if (r == FieldRange::NonNegative) return "\\+?([0-9]+\\.?[0-9]*|\\.[0-9]+)";
  return "[-+]?([0-9]+\\.?[0-9]*|\\.[0-9]+)";
}

// The bounds of a plain number or whole number, as the table of card fields gives them.
void add_bounds(Json& j, const FieldSpec* f) {
  if (!f) return;
  switch (f->range) {
    case FieldRange::NonNegative:
      j["minimum"] = 0;
      break;
    case FieldRange::Positive:
      j["exclusiveMinimum"] = 0;
      break;
    case FieldRange::Probability:
      j["minimum"] = 0;
      j["maximum"] = 1;
      break;
    case FieldRange::AboveAtMost:
      j["exclusiveMinimum"] = f->lo;
      j["maximum"] = f->hi;
      break;
    case FieldRange::Whole:
    case FieldRange::Identifier:
      j["minimum"] = f->lo;
      j["maximum"] = f->hi;
      break;
    default:
      break;
  }
}

Json leaf_schema(const KeyPattern& k) {
  Json j;
  if (!k.unit.empty()) {
    std::string alternatives;
    for (const std::string& u : accepted_units(k.unit))
      alternatives += (alternatives.empty() ? "" : "|") + regex_escape(u);
    Json value = {{"type", "string"},
                  {"pattern", "^" + signed_number_pattern(k.spec) + "([eE][-+]?[0-9]+)? (" +
                                  alternatives + ")$"}};
    if (k.choices.empty())
      j = value;
    else
      j["anyOf"] = Json::array({value, {{"enum", split_bar(k.choices)}}});
  } else if (k.kind == "number") {
    j["type"] = "number";
    add_bounds(j, k.spec);
  } else if (k.kind == "integer") {
    j["type"] = "integer";
    if (k.spec)
      add_bounds(j, k.spec);
    else
      j["minimum"] = 1;  // a card number (ellipsoids.*.number): the compiler checks the limit
  } else if (k.kind == "flag" || k.choices == "false|true" || k.choices == "true|false") {
    j["type"] = "boolean";
  } else if (k.kind == "choice") {
    j["enum"] = split_bar(k.choices);
  } else {
    j["type"] = "string";
  }
  j["description"] =
      k.meaning + (k.card != ' ' && k.field > 0
                       ? " (" + std::string(1, k.card) + " field " + std::to_string(k.field) + ")"
                       : "");
  return j;
}

// Adds what `src` holds to `dst` (a report's name that is also one of the names a scenario
// chooses: vehicle.pulses.x holds the U card's multiplier and the N cards' points).
void merge_into(SchemaNode& dst, const SchemaNode& src) {
  if (!dst.leaf) dst.leaf = src.leaf;
  for (const auto& [k, v] : src.properties) merge_into(dst.property(k), *v);
  if (src.any) {
    if (!dst.any) dst.any = std::make_unique<SchemaNode>();
    merge_into(*dst.any, *src.any);
  }
  if (src.items) {
    if (!dst.items) {
      dst.items = std::make_unique<SchemaNode>();
      dst.items->path = dst.path + "[]";
    }
    merge_into(*dst.items, *src.items);
  }
}

Json to_json(SchemaNode& n) {
  if (n.any)
    for (auto& [k, v] : n.properties) merge_into(*v, *n.any);
  if (n.leaf && n.properties.empty() && !n.items && !n.any) return leaf_schema(*n.leaf);
  Json j;
  if (n.items) {
    j["type"] = "array";
    j["items"] = to_json(*n.items);
    if (auto len = scenario::fixed_length(n.path + "[]")) {
      j["minItems"] = *len;
      j["maxItems"] = *len;
    }
    return j;
  }
  j["type"] = "object";
  Json props = Json::object();
  for (const auto& [k, v] : n.properties) props[k] = to_json(*v);
  if (!props.empty()) j["properties"] = props;
  j["additionalProperties"] = n.any ? to_json(*n.any) : Json(false);
  return j;
}

void insert(SchemaNode& root, const KeyPattern& k) {
  SchemaNode* n = &root;
  std::string path;
  for (const std::string& s : scenario::pattern_steps(k.pattern)) {
    if (s == "[]") {
      if (!n->items) {
        n->items = std::make_unique<SchemaNode>();
        n->items->path = n->path + "[]";
      }
      n = n->items.get();
    } else if (s == "*") {
      if (!n->any) {
        n->any = std::make_unique<SchemaNode>();
        n->any->path = n->path + ".*";
      }
      n = n->any.get();
    } else {
      n = &n->property(s);
    }
  }
  n->leaf = &k;
}

}  // namespace

nlohmann::ordered_json scenario_schema() {
  SchemaNode deck;
  for (const KeyPattern& k : scenario::deck_key_patterns()) insert(deck, k);
  // A list written empty ("forward_structure: []") is still a list.
  Json run = to_json(deck);
  Json top;
  top["$schema"] = "http://json-schema.org/draft-07/schema#";
  top["$id"] = "https://hsri3d.invalid/scenario.schema.json";
  top["title"] = "hsri3d scenario";
  top["description"] =
      "A crash victim simulation of the HSRI three-dimensional model (1971): everything a card "
      "deck says, with names and units (docs/scenario.md). Written from the table of card "
      "fields by `hsri3d schema`.";
  top["type"] = "object";
  top["required"] = Json::array({kScenarioKey});
  Json props = Json::object();
  props[kScenarioKey] = {{"const", kScenarioVersion},
                         {"description", "format and version of the scenario"}};
  props["units"] = {{"enum", {"report", "si"}},
                    {"description", "the units the scenario was written in (any are accepted)"}};
  for (auto& [k, v] : run["properties"].items()) props[k] = v;
  props["runs"] = {
      {"type", "array"},
      {"description", "later runs (decks), each saying only what it changes from the run before"},
      {"items", run}};
  top["properties"] = props;
  top["additionalProperties"] = false;
  return top;
}

std::string scenario_keys_markdown() {
  std::string out =
      "| key | meaning | unit on the card (units accepted) | range | card field |\n"
      "|---|---|---|---|---|\n";
  for (const KeyPattern& k : scenario::deck_key_patterns()) {
    std::string unit;
    if (!k.unit.empty()) {
      std::string accepted;
      for (const std::string& u : accepted_units(k.unit))
        accepted += (accepted.empty() ? "" : ", ") + u;
      unit = k.unit;
      for (auto& c : unit)
        if (c == '|') c = '/';
      unit = "`" + unit + "` (" + accepted + ")";
    } else if (!k.choices.empty()) {
      std::string c = k.choices;
      std::string list;
      for (const std::string& x : split_bar(c))
        list += (list.empty() ? "" : ", ") + ("`" + x + "`");
      unit = list;
    }
    std::string meaning = k.meaning;
    for (auto& c : meaning)
      if (c == '|') c = '/';
    std::string range = k.spec ? range_symbols(*k.spec) : "";
    if (k.spec && !range.empty() && *k.spec->note) range += " (" + std::string(k.spec->note) + ")";
    out +=
        "| `" + k.pattern + "` | " + meaning + " | " + unit + " | " + range + " | " +
        (k.card != ' ' ? std::string(1, k.card) + (k.field > 0 ? " " + std::to_string(k.field) : "")
                       : "") +
        " |\n";
  }
  return out;
}

}  // namespace hsri3d
