// Scenario -> card records (YAML -> cards). Every value is looked up by the key the table of
// card fields (deck/fields.h) gives it, converted to the unit of its card field and written into
// the field's columns; the records keep the file:line:column and key path of every value, so
// that the deck compiler's checks speak of the scenario. A later run's card takes the values
// its run does not give from the card of the run before (a run says only what it changes).

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "hsri3d/deck/fields.h"
#include "hsri3d/scenario/deck_format.h"
#include "hsri3d/scenario/naming.h"
#include "hsri3d/scenario/scenario.h"
#include "hsri3d/scenario/schema_keys.h"
#include "hsri3d/scenario/tree.h"
#include "hsri3d/scenario/units.h"

namespace hsri3d {

namespace {

using scenario::did_you_mean;

// One step of a key path: a map key, or a list index as "[n]".
std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : key) {
    if (ch == '.' || ch == '[') {
      if (!cur.empty()) out.push_back(cur);
      cur = ch == '[' ? "[" : "";
    } else if (ch == ']') {
      out.push_back(cur + "]");
      cur.clear();
    } else {
      cur += ch;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

std::string join_path(const std::string& a, const std::string& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return b[0] == '[' ? a + b : a + "." + b;
}

// Looks a relative key up under `node`; an undefined node when absent.
YAML::Node lookup(const YAML::Node& node, const std::string& key) {
  YAML::Node cur = node;
  for (const std::string& s : split_key(key)) {
    if (!cur || !cur.IsDefined() || cur.IsNull()) return YAML::Node(YAML::NodeType::Undefined);
    if (s[0] == '[') {
      const auto i = static_cast<std::size_t>(std::atoi(s.c_str() + 1));
      if (!cur.IsSequence() || i >= cur.size()) return YAML::Node(YAML::NodeType::Undefined);
      cur.reset(cur[i]);  // reset: operator= would write into the document
    } else {
      if (!cur.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
      YAML::Node next = cur[s];
      if (!next) return YAML::Node(YAML::NodeType::Undefined);
      cur.reset(next);
    }
  }
  return cur;
}

bool present(const YAML::Node& n) { return n && n.IsDefined() && !n.IsNull(); }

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
  struct Fields {
    std::vector<std::pair<int, std::string>> text;  // field number -> columns
    std::map<int, Place> where;
    bool any = false;  // a key of the card was given
  };

  SourceLocation at(const YAML::Node& n) const {
    const YAML::Mark m = n.Mark();
    return SourceLocation{name_, m.line + 1, m.column + 1, m.column + 1};
  }
  void error(const YAML::Node& n, const std::string& key, const std::string& message,
             const std::string& meaning = "") {
    DeckDiagnostic d;
    d.where = n ? at(n) : SourceLocation{name_, 0, 0, 0};
    d.key = key.empty() ? "(top)" : key;
    d.field_meaning = meaning;
    d.message = message;
    diagnostics_.add(std::move(d));
  }

  void check_keys(const YAML::Node& node, const std::string& path,
                  const std::vector<std::string>& patterns);
  void deck(const YAML::Node& d, const std::string& prefix, bool first);

  // The deck value of a field from its node: nullopt (reported) when it is not one.
  std::optional<double> number(const FieldSpec& f, const YAML::Node& n, const std::string& key);
  std::optional<double> reference(const FieldSpec& f, const YAML::Node& n, const std::string& key);
  // Fills the fields of `spec` from `object` (absent keys from the last card of `identity`).
  Fields fields(const CardSpec& spec, const YAML::Node& object, const std::string& path,
                const std::string& identity);
  CardRecord make(CardKind kind, char letter, Fields f, const YAML::Node& node,
                  const std::string& path);
  int width(CardKind kind, int field) const;
  // The 1-based index of a report's name (torso, head, legs ...), 0 (reported) for another.
  int model_index(const YAML::Node& key_node, const std::string& path, const char* names,
                  const std::string& what);
  std::string field_text(CardKind kind, int field, double v) const {
    return format_field_for(kind, field, v);
  }
  std::string format_field_for(CardKind kind, int field, double v) const {
    return scenario::format_field(v, width(kind, field));
  }
  int number_of(std::map<std::string, int>& names, const std::string& kind, const std::string& key,
                const YAML::Node& object, const std::string& path, int limit);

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
};

int Reader::model_index(const YAML::Node& key_node, const std::string& path, const char* names,
                        const std::string& what) {
  const std::string key = key_node.Scalar();
  std::vector<std::string> all;
  for (int i = 1; !spec_name(names, i).empty(); ++i) {
    all.push_back(spec_name(names, i));
    if (all.back() == key) return i;
  }
  const std::string near = did_you_mean(key, all);
  error(key_node, path,
        "the 1971 model has " + what + "; found \"" + key + "\"" +
            (near.empty() ? "" : " (did you mean " + near + "?)"));
  return 0;
}

int Reader::width(CardKind kind, int field) const {
  for (const FieldLayout& l : card_layout(kind))
    if (l.number == field) return l.end - l.begin + 1;
  return 10;
}

std::optional<double> Reader::number(const FieldSpec& f, const YAML::Node& n,
                                     const std::string& key) {
  if (!n.IsScalar()) {
    error(n, key, "expected a single value, found a " + std::string(n.IsMap() ? "map" : "list"),
          f.meaning);
    return std::nullopt;
  }
  const std::string text = n.Scalar();
  // A value with a unit that may also be named (run.gravity: standard).
  if (*f.choices && *f.unit)
    for (const auto& [name, value] : field_choices(f))
      if (text == name) return value;
  if (*f.choices && !*f.unit) {
    std::vector<std::string> names;
    for (const auto& [name, value] : field_choices(f)) {
      if (text == name) return value;
      names.push_back(name);
    }
    std::string list;
    for (std::size_t i = 0; i < names.size(); ++i)
      list += (i ? (i + 1 == names.size() ? " or " : ", ") : "") + names[i];
    const std::string near = did_you_mean(text, names);
    error(n, key,
          "expected " + list + ", found \"" + text + "\"" +
              (near.empty() ? "" : " (did you mean " + near + "?)"),
          f.meaning);
    return std::nullopt;
  }
  std::string problem;
  const auto v = parse_value_with_unit(text, problem);
  if (!v) {
    error(n, key,
          "expected a number" + std::string(*f.unit ? " with its unit" : "") + ", found \"" + text +
              "\"",
          f.meaning);
    return std::nullopt;
  }
  if (!*f.unit) {
    if (!v->unit.empty()) {
      error(n, key, "expected a number without a unit, found \"" + text + "\"", f.meaning);
      return std::nullopt;
    }
    return v->value;
  }
  const Unit* card_unit = find_unit(f.unit);
  const Unit* given = find_unit(v->unit);
  if (v->unit.empty() || !given || std::string(given->quantity) != card_unit->quantity) {
    error(n, key,
          std::string("expected ") +
              (std::string("aeiou").find(card_unit->quantity[0]) != std::string::npos ? "an "
                                                                                      : "a ") +
              card_unit->quantity + " in " + units_of_quantity(card_unit->quantity) + ", found \"" +
              text + "\"" + (v->unit.empty() ? " without a unit" : ""),
          f.meaning);
    return std::nullopt;
  }
  return convert_unit(v->value, *given, *card_unit);
}

std::optional<double> Reader::reference(const FieldSpec& f, const YAML::Node& n,
                                        const std::string& key) {
  if (!n.IsScalar()) {
    error(n, key, "expected a name, found a " + std::string(n.IsMap() ? "map" : "list"), f.meaning);
    return std::nullopt;
  }
  const bool contacts = std::string(f.refers_to) == "contacts";
  const auto& names = contacts ? contact_numbers_ : ellipsoid_numbers_;
  const std::string text = n.Scalar();
  if (auto it = names.find(text); it != names.end()) return it->second;
  if (int k = scenario::number_in_name(contacts ? "contact" : "ellipsoid", text)) return k;
  std::vector<std::string> all;
  for (const auto& [name, number] : names) all.push_back(name);
  const std::string near = did_you_mean(text, all);
  error(n, key,
        std::string("expected the name of one of the ") + f.refers_to + ", found \"" + text + "\"" +
            (near.empty() ? "" : " (did you mean " + near + "?)"),
        f.meaning);
  return std::nullopt;
}

Reader::Fields Reader::fields(const CardSpec& spec, const YAML::Node& object,
                              const std::string& path, const std::string& identity) {
  Fields out;
  auto& last = last_[identity];
  for (const FieldSpec& f : spec.fields) {
    if (!*f.key) continue;
    const int id = static_cast<int>(spec.kind) * 100 + f.number;
    const YAML::Node n = lookup(object, f.key);
    const std::string key = join_path(path, f.key);
    std::string text;
    if (present(n)) {
      out.any = true;
      out.where[f.number] = Place{key, at(n)};
      if (f.range == FieldRange::Text) {
        if (!n.IsScalar()) {
          error(n, key, "expected a text, found a list or map", f.meaning);
        } else {
          text = n.Scalar();
          if (static_cast<int>(text.size()) > width(spec.kind, f.number))
            error(n, key,
                  "a card field holds at most " + std::to_string(width(spec.kind, f.number)) +
                      " characters, found " + std::to_string(text.size()) + " (\"" + text + "\")",
                  f.meaning);
        }
      } else if (auto v = *f.refers_to ? reference(f, n, key) : number(f, n, key)) {
        if (f.range == FieldRange::Whole && !*f.choices && *v != std::floor(*v))
          error(n, key, "expected a whole number, found " + n.Scalar(), f.meaning);
        if (f.range == FieldRange::Probability && (*v < 0 || *v > 1))
          error(n, key, "a probability must be in the range 0 to 1, found " + n.Scalar(),
                f.meaning);
        text = field_text(spec.kind, f.number, *v);
      }
    } else if (auto it = last.find(id); it != last.end()) {
      text = it->second;
    } else if (f.range == FieldRange::Text) {
      text = "";
    } else {
      text = field_text(spec.kind, f.number, f.fallback);
    }
    last[id] = text;
    if (!text.empty()) out.text.emplace_back(f.number, text);
  }
  return out;
}

CardRecord Reader::make(CardKind kind, char letter, Fields f, const YAML::Node& node,
                        const std::string& path) {
  const std::string line = scenario::card_line(kind, letter, f.text);
  SourceLocation where = node ? at(node) : SourceLocation{name_, 0, 0, 0};
  CardRecord r = make_card_record(kind, letter, line, where);
  r.where.column_begin = r.where.column_end = where.column_begin;
  r.key = path;
  for (CardField& field : r.fields) {
    auto it = f.where.find(field.number);
    if (it == f.where.end()) continue;
    field.key = it->second.key;
    field.at = it->second.at;
  }
  return r;
}

int Reader::number_of(std::map<std::string, int>& names, const std::string& kind,
                      const std::string& key, const YAML::Node& object, const std::string& path,
                      int limit) {
  const YAML::Node n = lookup(object, "number");
  if (present(n)) {
    FieldSpec f;
    f.meaning = "";
    if (auto v = number(f, n, path + ".number")) {
      if (*v != std::floor(*v) || *v < 1) {
        error(n, path + ".number", "expected a whole number from 1, found " + n.Scalar());
        return 0;
      }
      names[key] = static_cast<int>(*v);
      return names[key];
    }
    return 0;
  }
  if (auto it = names.find(key); it != names.end()) return it->second;
  if (int k = scenario::number_in_name(kind, key)) return names[key] = k;
  // The lowest number no other name holds; past the 1971 model's limit the compiler says so.
  std::set<int> used;
  for (const auto& [name, number] : names) used.insert(number);
  int k = 1;
  while (used.count(k)) ++k;
  (void)limit;
  return names[key] = k;
}

void Reader::segments(const YAML::Node& d, const std::string& prefix, bool first) {
  const YAML::Node segs = d["segments"];
  if (!present(segs)) return;
  for (auto it = segs.begin(); it != segs.end(); ++it) {
    const std::string key = it->first.Scalar();
    const std::string path = join_path(prefix, "segments." + key);
    const int index =
        model_index(it->first, path, "torso|head|legs", "three segments, torso, head and legs");
    if (index == 0) continue;
    const YAML::Node seg = it->second;
    // The three-segment model joins the head (neck) and the legs (hip) to the torso.
    const YAML::Node parent = lookup(seg, "parent"), joint = lookup(seg, "joint");
    const std::string want_joint = index == 2 ? "neck" : "hip";
    if (present(parent) && (index == 1 || parent.Scalar() != "torso"))
      error(parent, path + ".parent",
            index == 1 ? "the 1971 model's torso is its root segment and has no parent"
                       : "the 1971 model joins the " + key + " to the torso, found \"" +
                             parent.Scalar() + "\"");
    if (present(joint) && (index == 1 || joint.Scalar() != want_joint))
      error(joint, path + ".joint",
            index == 1 ? "the 1971 model's torso is its root segment and has no joint"
                       : "the 1971 model joins the " + key + " to the torso by the " + want_joint +
                             ", found \"" + joint.Scalar() + "\"");
    const bool dims = present(lookup(seg, "dimensions"));
    const bool inertia = present(lookup(seg, "inertia"));
    if (dims && inertia)
      error(seg, path, "give the moments of inertia or the body dimensions of a segment, not both");
    std::string variant = dims ? "dimensions" : inertia ? "inertia" : "";
    if (variant.empty()) variant = a_variant_.count(key) ? a_variant_[key] : "inertia";
    a_variant_[key] = variant;
    const CardSpec& spec = *card_spec('A', CardKind::Standard, variant);
    Fields f = fields(spec, seg, path, "A" + key + variant);
    if (!f.any && !first && !present(parent) && !present(joint)) continue;
    f.text.emplace_back(
        1, field_text(CardKind::Standard, 1, variant == "dimensions" ? -index : index));
    cards_.push_back(make(CardKind::Standard, 'A', f, seg, path));
  }
}

void Reader::ellipsoids(const YAML::Node& d, const std::string& prefix) {
  const YAML::Node list = d["ellipsoids"];
  if (!present(list)) return;
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string key = it->first.Scalar();
    const std::string path = join_path(prefix, "ellipsoids." + key);
    const YAML::Node e = it->second;
    const int n = number_of(ellipsoid_numbers_, "ellipsoid", key, e, path, kMaxEllipsoids);
    if (n == 0) continue;
    const std::string identity = "B" + std::to_string(n);
    last_.erase(identity);  // an ellipsoid card is always given whole
    Fields f = fields(*card_spec('B', CardKind::Standard), e, path, identity);
    const YAML::Node restored = lookup(e, "restored");
    if (present(restored) && restored.Scalar() == "true") {
      f.text.erase(
          std::remove_if(f.text.begin(), f.text.end(), [](const auto& p) { return p.first >= 6; }),
          f.text.end());
    }
    f.text.emplace_back(1, field_text(CardKind::Standard, 1, n));
    CardRecord b = make(CardKind::Standard, 'B', f, e, path);
    Fields name = fields(*card_spec('B', CardKind::EllipsoidName), e, path, identity + "n");
    if (name.text.empty()) name.text.emplace_back(1, scenario::label_for_key(key));
    b.special.push_back(make(CardKind::EllipsoidName, 'B', name, e, path));
    cards_.push_back(std::move(b));
  }
}

void Reader::joints(const YAML::Node& d, const std::string& prefix) {
  const YAML::Node js = d["joints"];
  if (!present(js)) return;
  for (auto it = js.begin(); it != js.end(); ++it) {
    const std::string key = it->first.Scalar();
    const std::string path = join_path(prefix, "joints." + key);
    const int index = model_index(it->first, path, "neck|hip", "two joints, neck and hip");
    if (index == 0) continue;
    const YAML::Node j = it->second;
    const YAML::Node parent = lookup(j, "parent"), child = lookup(j, "child");
    const std::string want_child = index == 1 ? "head" : "legs";
    if (present(parent) && parent.Scalar() != "torso")
      error(parent, path + ".parent",
            "the 1971 model's " + key + " joins the torso to the " + want_child + ", found \"" +
                parent.Scalar() + "\"");
    if (present(child) && child.Scalar() != want_child)
      error(child, path + ".child",
            "the 1971 model's " + key + " joins the torso to the " + want_child + ", found \"" +
                child.Scalar() + "\"");
    for (char letter : {'C', 'D'}) {
      const std::string identity = std::string(1, letter) + key;
      Fields f = fields(*card_spec(letter, CardKind::Standard), j, path, identity);
      if (!f.any) continue;
      f.text.emplace_back(1, field_text(CardKind::Standard, 1, index));
      cards_.push_back(make(CardKind::Standard, letter, f, j, path));
    }
  }
}

// A card whose object is a fixed path (E-I, R, S, T, U, X, Y and the belts' L and M).
void Reader::simple(char letter, const std::string& variant, const YAML::Node& d,
                    const std::string& prefix, const std::string& name, int id) {
  const CardSpec& spec = *card_spec(letter, CardKind::Standard, variant);
  const std::string object = scenario::substitute(spec.object, name, 0);
  const YAML::Node node = object.empty() ? d : lookup(d, object);
  const std::string path = join_path(prefix, object);
  const std::string identity = std::string(1, letter) + variant + object;
  Fields f = fields(spec, node, path, identity);
  std::vector<CardRecord> specials;
  bool special_given = false;
  for (const CardSpec& s : card_specs()) {
    if (s.letter != letter || s.kind == CardKind::Standard) continue;
    Fields sf = fields(s, node, path, identity);
    special_given = special_given || sf.any;
    if (letter == 'L') {
      // The saturation card follows only when given (now or by an earlier run).
      if (sf.text.empty() || (!sf.any && !last_[identity].count(1000))) continue;
      last_[identity][1000] = "1";
      f.text.emplace_back(8, field_text(CardKind::Standard, 8, 1));
    }
    specials.push_back(make(s.kind, letter, sf, node, path));
  }
  if (!f.any && !special_given) return;
  if (id != 0) f.text.emplace_back(1, field_text(CardKind::Standard, 1, id));
  if (letter == 'X') f.text.emplace_back(1, field_text(CardKind::Standard, 1, variant[0] - '0'));
  CardRecord c = make(CardKind::Standard, letter, f, node ? node : d, path);
  c.special = std::move(specials);
  cards_.push_back(std::move(c));
}

void Reader::contacts(const YAML::Node& d, const std::string& prefix) {
  const YAML::Node list = d["contacts"];
  if (!present(list)) return;
  const CardSpec& point = *card_spec('J', CardKind::ContactTimePoint);
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string key = it->first.Scalar();
    const std::string path = join_path(prefix, "contacts." + key);
    const YAML::Node c = it->second;
    const int n = number_of(contact_numbers_, "contact", key, c, path, kMaxContacts);
    if (n == 0) continue;
    const std::string identity = "J" + std::to_string(n);
    last_.erase(identity);
    const bool removed = present(lookup(c, "removed")) && lookup(c, "removed").Scalar() == "true";
    const bool restored =
        present(lookup(c, "restored")) && lookup(c, "restored").Scalar() == "true";
    Fields f;
    Fields name;
    std::vector<CardRecord> points;
    if (!removed && !restored) {
      f = fields(*card_spec('J', CardKind::Standard), c, path, identity);
      name = fields(*card_spec('J', CardKind::ContactName), c, path, identity);
      const YAML::Node corners = lookup(c, "corners");
      if (present(corners) && corners.IsSequence()) {
        for (std::size_t i = 0; i < corners.size(); ++i) {
          const std::string p = path + ".corners[" + std::to_string(i) + "]";
          last_.erase(identity + "t");
          points.push_back(make(CardKind::ContactTimePoint, 'J',
                                fields(point, corners[i], p, identity + "t"), corners[i], p));
        }
      } else {
        error(present(corners) ? corners : it->first, path + ".corners",
              "expected a list of time points (time, middle, second, third corners)");
      }
    } else {
      // Removing (0 time points) or reinstating (elastic constants all zero) as it was.
      name.text.emplace_back(2, ".5");
      if (restored) points.push_back(make(CardKind::ContactTimePoint, 'J', Fields{}, c, path));
      f.text.emplace_back(3, "-1.");
    }
    if (name.text.empty() || name.text.front().first != 1)
      name.text.insert(name.text.begin(), {1, scenario::label_for_key(key)});
    f.text.emplace_back(1, field_text(CardKind::Standard, 1, n));
    f.text.emplace_back(2, field_text(CardKind::Standard, 2, static_cast<double>(points.size())));
    CardRecord j = make(CardKind::Standard, 'J', f, c, path);
    // The name card is read even when the contact is removed (0 time points).
    j.special.push_back(make(CardKind::ContactName, 'J', name, c, path));
    for (CardRecord& p : points) j.special.push_back(std::move(p));
    cards_.push_back(std::move(j));
  }
}

void Reader::designations(const YAML::Node& d, const std::string& prefix) {
  const YAML::Node k = lookup(d, "injury.designations");
  if (!present(k)) return;
  const bool full = present(lookup(k, "seat_back"));
  const CardSpec& spec = *card_spec('K', CardKind::Standard, full ? "full" : "forward");
  const std::string path = join_path(prefix, "injury.designations");
  last_.erase("K");
  Fields f = fields(spec, k, path, "K");
  if (!full)
    for (const char* other : {"seat_cushion", "chest", "knee"})
      if (present(lookup(k, other)))
        error(lookup(k, other), path + "." + other,
              "the K card gives the seat cushion, chest and knee only with the seat back "
              "(seat_back)");
  const YAML::Node forward = lookup(k, "forward_structure");
  const int most = full ? 4 : 7;
  if (present(forward) && forward.IsSequence() && static_cast<int>(forward.size()) > most)
    error(forward, path + ".forward_structure",
          "the K card holds at most " + std::to_string(most) + " forward structure contacts" +
              (full ? " with a seat back" : "") + ", found " + std::to_string(forward.size()));
  if (!full) f.text.emplace_back(1, "0.");
  cards_.push_back(make(CardKind::Standard, 'K', f, k, path));
}

void Reader::belts(const YAML::Node& d, const std::string& prefix) {
  const YAML::Node bs = d["belts"];
  if (!present(bs)) return;
  for (auto it = bs.begin(); it != bs.end(); ++it) {
    const std::string key = it->first.Scalar();
    const int index = model_index(it->first, join_path(prefix, "belts." + key),
                                  "left_shoulder|right_shoulder|left_lap|right_lap",
                                  "four belt segments, left_shoulder, right_shoulder, left_lap "
                                  "and right_lap");
    if (index == 0) continue;
    simple('L', "", d, prefix, key, index);
    simple('M', "", d, prefix, key, index);
  }
}

void Reader::pulses(const YAML::Node& d, const std::string& prefix) {
  const YAML::Node ps = lookup(d, "vehicle.pulses");
  if (!present(ps)) return;
  static const char* names[] = {"x", "y", "z", "yaw", "pitch", "roll"};
  const CardSpec& o = *card_spec('O', CardKind::Standard, "pulse");
  for (int n = 1; n <= 6; ++n) {
    const YAML::Node p = lookup(ps, names[n - 1]);
    if (!present(p)) continue;
    const std::string path = join_path(prefix, std::string("vehicle.pulses.") + names[n - 1]);
    const YAML::Node del = lookup(p, "delete");
    if (present(del) && del.IsSequence())
      for (std::size_t i = 0; i < del.size(); ++i) {
        const std::string key = path + ".delete[" + std::to_string(i) + "]";
        Fields f;
        for (int k = 0; k < 2; ++k) {
          const YAML::Node v = lookup(del[i], "[" + std::to_string(k) + "]");
          if (!present(v)) {
            error(del[i], key, "expected [lowest time, highest time]");
            continue;
          }
          if (auto t = number(*o.field(2 + k), v, key + "[" + std::to_string(k) + "]")) {
            f.text.emplace_back(2 + k, field_text(CardKind::Standard, 2 + k, *t));
            f.where[2 + k] = Place{key + "[" + std::to_string(k) + "]", at(v)};
          }
        }
        f.text.emplace_back(1, field_text(CardKind::Standard, 1, n));
        cards_.push_back(make(CardKind::Standard, 'O', f, del[i], key));
      }
    const CardSpec& spec = *card_spec('N', CardKind::Standard, n <= 3 ? "linear" : "angular");
    const YAML::Node points = lookup(p, "points");
    if (present(points) && points.IsSequence())
      for (std::size_t i = 0; i < points.size(); ++i) {
        const std::string key = path + ".points[" + std::to_string(i) + "]";
        if (!points[i].IsSequence() || points[i].size() != 2) {
          error(points[i], key, "expected a point [time, value]", spec.field(3)->meaning);
          continue;
        }
        Fields f;
        for (int k = 0; k < 2; ++k) {
          const std::string kk = key + "[" + std::to_string(k) + "]";
          if (auto v = number(*spec.field(2 + k), points[i][k], kk)) {
            f.text.emplace_back(2 + k, field_text(CardKind::Standard, 2 + k, *v));
            f.where[2 + k] = Place{kk, at(points[i][k])};
          }
        }
        f.text.emplace_back(1, field_text(CardKind::Standard, 1, n));
        cards_.push_back(make(CardKind::Standard, 'N', f, points[i], key));
      }
  }
  bool multiplier = false;
  for (const char* name : names)
    multiplier = multiplier || present(lookup(ps, std::string(name) + ".multiplier"));
  if (multiplier) simple('U', "", d, prefix);
}

void Reader::debug(const YAML::Node& d, const std::string& prefix) {
  const YAML::Node dbg = lookup(d, "output.debug");
  if (!present(dbg)) return;
  const std::string path = join_path(prefix, "output.debug");
  const YAML::Node del = lookup(dbg, "delete");
  const CardSpec& o = *card_spec('O', CardKind::Standard, "debug");
  if (present(del) && del.IsSequence())
    for (std::size_t i = 0; i < del.size(); ++i) {
      const std::string key = path + ".delete[" + std::to_string(i) + "]";
      Fields f;
      for (int k = 0; k < 2; ++k) {
        const YAML::Node v = lookup(del[i], "[" + std::to_string(k) + "]");
        if (present(v))
          if (auto t = number(*o.field(2 + k), v, key)) {
            f.text.emplace_back(2 + k, field_text(CardKind::Standard, 2 + k, *t));
            f.where[2 + k] = Place{key + "[" + std::to_string(k) + "]", at(v)};
          }
      }
      f.text.emplace_back(1, "7.");
      cards_.push_back(make(CardKind::Standard, 'O', f, del[i], key));
    }
  const YAML::Node words = lookup(dbg, "words");
  if (!present(words) || !words.IsSequence()) return;
  const CardSpec& spec = *card_spec('P', CardKind::DebugWord);
  CardRecord p = make(CardKind::Standard, 'P', Fields{}, words, path + ".words");
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string key = path + ".words[" + std::to_string(i) + "]";
    last_.erase("P");
    p.special.push_back(
        make(CardKind::DebugWord, 'P', fields(spec, words[i], key, "P"), words[i], key));
  }
  Fields end;
  end.text.emplace_back(2, "-1.");
  p.special.push_back(make(CardKind::DebugWord, 'P', end, words, path + ".words"));
  cards_.push_back(std::move(p));
}

void Reader::pairs(const YAML::Node& d, const std::string& prefix) {
  const YAML::Node list = d["contact_pairs"];
  if (!present(list) || !list.IsSequence()) return;
  const CardSpec& spec = *card_spec('W', CardKind::Standard);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = join_path(prefix, "contact_pairs[" + std::to_string(i) + "]");
    last_.erase("W");
    Fields f = fields(spec, list[i], path, "W");
    for (const char* need : {"ellipsoid", "contact"})
      if (!present(lookup(list[i], need)))
        error(list[i], path + "." + need, std::string("missing: the pair names its ") + need);
    cards_.push_back(make(CardKind::Standard, 'W', f, list[i], path));
  }
}

void Reader::deck(const YAML::Node& d, const std::string& prefix, bool first) {
  const std::size_t start = cards_.size();
  if (const YAML::Node title = d["title"]; present(title)) {
    const std::string path = join_path(prefix, "title");
    Fields t = fields(*card_spec('V', CardKind::Title), d, prefix, "V");
    CardRecord v = make(CardKind::Standard, 'V', Fields{}, title, path);
    if (!t.text.empty()) {
      v.special.push_back(make(CardKind::Title, 'V', t, title, path));
      cards_.push_back(std::move(v));
    }
  }
  segments(d, prefix, first);
  ellipsoids(d, prefix);
  joints(d, prefix);
  for (char letter : {'E', 'F', 'G', 'H', 'I'}) simple(letter, "", d, prefix);
  contacts(d, prefix);
  designations(d, prefix);
  belts(d, prefix);
  pulses(d, prefix);
  debug(d, prefix);
  for (char letter : {'R', 'S', 'T'}) simple(letter, "", d, prefix);
  pairs(d, prefix);
  for (const char* form : {"0", "1", "2"}) simple('X', form, d, prefix);
  simple('Y', "", d, prefix);
  (void)start;
  CardRecord z = make(CardKind::Standard, 'Z', Fields{}, d, prefix.empty() ? "(top)" : prefix);
  cards_.push_back(std::move(z));
}

std::vector<CardRecord> Reader::read(const YAML::Node& root) {
  if (!root.IsMap()) {
    error(root, "", "a scenario is a map of keys, starting with " + std::string(kScenarioKey));
    return {};
  }
  const YAML::Node version = root[kScenarioKey];
  if (!present(version) || version.Scalar() != std::to_string(kScenarioVersion))
    error(present(version) ? version : root, kScenarioKey,
          "expected the format version " + std::to_string(kScenarioVersion) + ", found " +
              (present(version) ? "\"" + version.Scalar() + "\"" : "nothing"));
  check_keys(root, "", {""});
  deck(root, "", true);
  const YAML::Node runs = root["runs"];
  if (present(runs)) {
    if (!runs.IsSequence()) {
      error(runs, "runs", "expected a list of runs, each with what it changes");
    } else {
      for (std::size_t i = 0; i < runs.size(); ++i) {
        const std::string path = "runs[" + std::to_string(i) + "]";
        if (!runs[i].IsMap()) {
          error(runs[i], path, "expected a map of what the run changes");
          continue;
        }
        deck(runs[i], path, false);
      }
    }
  }
  return std::move(cards_);
}

void Reader::check_keys(const YAML::Node& node, const std::string& path,
                        const std::vector<std::string>& patterns) {
  auto join = [](const std::string& p, const std::string& k) {
    return p.empty() ? k : p + "." + k;
  };
  if (node.IsSequence()) {
    std::vector<std::string> items;
    for (const std::string& p : patterns) {
      items.push_back(p + "[]");
      const auto length = scenario::fixed_length(p + "[]");
      if (length && node.size() != *length && items.size() == 1)
        error(node, path,
              "expected a list of " + std::to_string(*length) + " values, found " +
                  std::to_string(node.size()));
    }
    for (std::size_t i = 0; i < node.size(); ++i)
      check_keys(node[i], path + "[" + std::to_string(i) + "]", items);
    return;
  }
  if (!node.IsMap()) return;
  // A key may be one of the report's names and a name the scenario chooses at once
  // (vehicle.pulses.x: the U card's x.multiplier and the N cards' *.points).
  std::vector<std::vector<std::string>> allowed;
  std::vector<std::string> all;
  for (const std::string& p : patterns) {
    allowed.push_back(scenario::keys_under(p));
    for (const std::string& k : allowed.back())
      if (k != "*" && std::find(all.begin(), all.end(), k) == all.end()) all.push_back(k);
  }
  bool any_keys = false;
  for (const auto& a : allowed) any_keys = any_keys || !a.empty();
  if (!any_keys) {
    error(node, path, "expected a single value, found a map");
    return;
  }
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.Scalar();
    const std::string child = path.empty() ? key : path + "." + key;
    std::vector<std::string> next;
    for (std::size_t i = 0; i < patterns.size(); ++i) {
      const auto& a = allowed[i];
      if (std::find(a.begin(), a.end(), key) != a.end()) next.push_back(join(patterns[i], key));
      if (std::find(a.begin(), a.end(), "*") != a.end()) next.push_back(join(patterns[i], "*"));
    }
    if (next.empty()) {
      const std::string near = did_you_mean(key, all);
      error(it->first, child,
            "unknown key" + (near.empty() ? "" : " (did you mean " + near + "?)"));
      continue;
    }
    check_keys(it->second, child, next);
  }
}

}  // namespace

std::vector<CardRecord> cards_from_scenario(const std::string& text, const std::string& name,
                                            DiagnosticList& diagnostics) {
  YAML::Node root;
  try {
    root.reset(YAML::Load(text));
  } catch (const YAML::Exception& e) {
    DeckDiagnostic d;
    d.where = SourceLocation{name, e.mark.line + 1, e.mark.column + 1, e.mark.column + 1};
    d.key = "(yaml)";
    d.message = e.msg;
    diagnostics.add(std::move(d));
    return {};
  }
  Reader reader(name, diagnostics);
  return reader.read(root);
}

DeckSet read_scenario_text(const std::string& text, const std::string& name) {
  DiagnosticList read;
  std::vector<CardRecord> cards = cards_from_scenario(text, name, read);
  DiagnosticList compiled;
  DeckSet set;
  if (!cards.empty()) set = compile_card_records(std::move(cards), name, compiled);
  // The compiler's complaint about a value the reader already complained about is dropped.
  std::set<std::string> reported;
  DiagnosticList all;
  for (const DeckDiagnostic& d : read.items()) {
    reported.insert(d.key);
    all.add(d);
  }
  // Related keys: one is the other or holds it (segments.legs and segments.legs.inertia).
  auto under = [](const std::string& a, const std::string& b) {
    return a == b || (a.size() > b.size() && a.compare(0, b.size(), b) == 0 &&
                      (a[b.size()] == '.' || a[b.size()] == '['));
  };
  auto related = [&](const std::string& key) {
    for (const std::string& r : reported)
      if (under(key, r) || under(r, key)) return true;
    return false;
  };
  for (DeckDiagnostic d : compiled.items()) {
    if (!d.key.empty() && related(d.key)) continue;
    if (d.key.empty()) d.key = std::string("card ") + d.card;
    all.add(d);
  }
  // In the order of the file.
  std::vector<DeckDiagnostic> items = all.items();
  std::stable_sort(items.begin(), items.end(), [](const auto& a, const auto& b) {
    return std::make_pair(a.where.line, a.where.column_begin) <
           std::make_pair(b.where.line, b.where.column_begin);
  });
  if (all.error_count() > 0) throw DeckError(items);
  for (const auto& d : items)
    if (!d.is_error()) set.warnings.push_back(d);
  return set;
}

std::string deck_from_scenario(const std::string& text, const std::string& name) {
  DiagnosticList diagnostics;
  std::vector<CardRecord> cards = cards_from_scenario(text, name, diagnostics);
  if (diagnostics.error_count() > 0) throw DeckError(diagnostics.items());
  read_scenario_text(text, name);  // the deck written must compile: its errors now, not later
  return scenario::deck_text(cards);
}

}  // namespace hsri3d
