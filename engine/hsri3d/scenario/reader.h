#pragma once
// The scenario reader's parts (scenario -> card records), split by what they read:
//   reader.cpp           values, fields and card records; one deck (a run) and the whole file;
//                        the check of every key; the public functions of scenario.h
//   reader_segments.cpp  body segments (A) and joints (C, D)
//   reader_contacts.cpp  ellipsoids (B), contact surfaces (J), designations (K), pairs (W)
//   reader_controls.cpp  belts (L, M), vehicle pulses (N, O, U), debug words (O, P) and the
//                        cards of a fixed place (E-I, R, S, T, X, Y)
// Every value is looked up by the key the table of card fields (deck/fields.h) gives it,
// converted to the unit of its card field and written into the field's columns; the records
// keep the file:line:column and key path of every value, so that the deck compiler's checks
// speak of the scenario. A later run's card takes the values its run does not give from the
// card of the run before (a run says only what it changes).

#include <yaml-cpp/yaml.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hsri3d/deck/card.h"
#include "hsri3d/deck/diagnostic.h"
#include "hsri3d/deck/fields.h"
#include "hsri3d/scenario/deck_format.h"
#include "hsri3d/scenario/schema_keys.h"

namespace hsri3d::scenario {

std::string join_path(const std::string& a, const std::string& b);
// Looks a relative key ("center[1]", "yaw.spring") up under `node`; undefined when absent.
YAML::Node lookup(const YAML::Node& node, const std::string& key);
bool present(const YAML::Node& n);
// What a node holds, for "found ...": "nothing", "a map", "a list" or its text in quotes.
std::string found_text(const YAML::Node& n);

// The deck value of a field from a scenario value's text: converted to the unit of its card
// field (a named choice to its number); nullopt, with the reader's message in `problem`, for a
// text the field does not take. The field's columns hold format_field(value, field_width(...)).
std::optional<double> field_value(const FieldSpec& f, const std::string& text,
                                  std::string& problem);
// The width (columns) of field `field` of a kind of card.
int field_width(CardKind kind, int field);

class Reader {
 public:
  Reader(std::string name, DiagnosticList& diagnostics)
      : name_(std::move(name)), diagnostics_(diagnostics) {}

  std::vector<CardRecord> read(const YAML::Node& root);

 private:
  struct Place {
    std::string key;
    SourceLocation at;
  };
  // A key left out whose value when absent lies outside the field's range (a segment's
  // mass, the run's duration): reported as missing when the card is made.
  struct Missing {
    const FieldSpec* spec;
    std::string key;
  };
  struct Fields {
    std::vector<std::pair<int, std::string>> text;  // field number -> columns
    std::map<int, Place> where;
    bool any = false;  // a key of the card was given
    std::vector<Missing> missing;
  };
  // One entry of a named map of a deck (segments, joints, ellipsoids, contacts, belts).
  struct Named {
    std::string name;  // the key
    YAML::Node key;    // the key's node (where a wrong name is reported)
    YAML::Node value;
    std::string path;  // "runs[1].belts.left_shoulder"
  };

  SourceLocation at(const YAML::Node& n) const {
    const YAML::Mark m = n.Mark();
    return SourceLocation{name_, m.line + 1, m.column + 1, m.column + 1};
  }
  void error(const YAML::Node& n, const std::string& key, const std::string& message,
             const std::string& meaning = "");

  void check_keys(const YAML::Node& node, const std::string& path,
                  const std::vector<std::string>& patterns);
  void deck(const YAML::Node& d, const std::string& prefix, bool first);

  // The entries of the map `key` of deck `d`, in the file's order (none when absent).
  std::vector<Named> named(const YAML::Node& d, const std::string& prefix,
                           const std::string& key) const;
  // The deck value of a field from its node: nullopt (reported) when it is not one.
  std::optional<double> number(const FieldSpec& f, const YAML::Node& n, const std::string& key);
  std::optional<double> reference(const FieldSpec& f, const YAML::Node& n, const std::string& key);
  // Fills the fields of `spec` from `object` (absent keys from the last card of `identity`).
  Fields fields(const CardSpec& spec, const YAML::Node& object, const std::string& path,
                const std::string& identity);
  CardRecord make(CardKind kind, char letter, Fields f, const YAML::Node& node,
                  const std::string& path);
  // The 1-based index of one of the report's names of the objects of `spec` (torso, head, legs
  // for the A card), 0 (reported with the limit its field 1 states in the table) for another.
  int model_index(const Named& entry, const CardSpec& spec);
  std::string field_text(CardKind kind, int field, double v) const {
    return scenario::format_field(v, field_width(kind, field));
  }
  // The card number of a named ellipsoid or contact: its `number` key, the number in a name
  // such as contact_7, or the lowest number no other name holds.
  int number_of(std::map<std::string, int>& names, const std::string& kind, const Named& entry);
  // O cards deleting the points of table `table` in the ranges of `list` ([[lo, hi], ...]).
  void deletions(const YAML::Node& list, const std::string& path, const CardSpec& o, int table);

  void segments(const YAML::Node& d, const std::string& prefix, bool first);
  void ellipsoids(const YAML::Node& d, const std::string& prefix);
  void joints(const YAML::Node& d, const std::string& prefix);
  void simple(char letter, const std::string& variant, const YAML::Node& d,
              const std::string& prefix, const std::string& name = "", int id = 0);
  void contacts(const YAML::Node& d, const std::string& prefix);
  void designations(const YAML::Node& d, const std::string& prefix);
  void belts(const YAML::Node& d, const std::string& prefix);
  void pulses(const YAML::Node& d, const std::string& prefix);
  void debug(const YAML::Node& d, const std::string& prefix);
  void pairs(const YAML::Node& d, const std::string& prefix);

  std::string name_;
  DiagnosticList& diagnostics_;
  std::vector<CardRecord> cards_;
  std::map<std::string, std::map<int, std::string>> last_;  // identity -> field -> columns
  std::map<std::string, int> ellipsoid_numbers_, contact_numbers_;
  std::map<std::string, std::string> a_variant_;
  KeysUnder keys_under_;  // the keys under each pattern, for check_keys
};

}  // namespace hsri3d::scenario
