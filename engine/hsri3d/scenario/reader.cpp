// Scenario -> card records (YAML -> cards): values, fields and card records, one deck (a run)
// and the whole file, the check of every key (reader.h lists the parts).

#include "hsri3d/scenario/reader.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "hsri3d/scenario/naming.h"
#include "hsri3d/scenario/scenario.h"
#include "hsri3d/scenario/schema_keys.h"
#include "hsri3d/scenario/units.h"

namespace hsri3d::scenario {

namespace {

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

}  // namespace

std::string join_path(const std::string& a, const std::string& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return b[0] == '[' ? a + b : a + "." + b;
}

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

std::string found_text(const YAML::Node& n) {
  if (!present(n)) return "nothing";
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a list";
  return "\"" + n.Scalar() + "\"";
}

void Reader::error(const YAML::Node& n, const std::string& key, const std::string& message,
                   const std::string& meaning) {
  DeckDiagnostic d;
  d.where = n ? at(n) : SourceLocation{name_, 0, 0, 0};
  d.key = key.empty() ? "(top)" : key;
  d.field_meaning = meaning;
  d.message = message;
  diagnostics_.add(std::move(d));
}

std::vector<Reader::Named> Reader::named(const YAML::Node& d, const std::string& prefix,
                                         const std::string& key) const {
  std::vector<Named> out;
  const YAML::Node map = d[key];
  if (!present(map) || !map.IsMap()) return out;  // not a map: check_keys says so
  for (auto it = map.begin(); it != map.end(); ++it)
    out.push_back(Named{it->first.Scalar(), it->first, it->second,
                        join_path(prefix, key + "." + it->first.Scalar())});
  return out;
}

int Reader::model_index(const Named& entry, const CardSpec& spec) {
  std::vector<std::string> all;
  std::string list;
  for (int i = 1; !spec_name(spec.names, i).empty(); ++i) {
    all.push_back(spec_name(spec.names, i));
    if (all.back() == entry.name) return i;
    list += (list.empty() ? "" : ", ") + all.back();
  }
  // The format names objects freely; the 1971 model has these, and says so at the key.
  const std::string near = did_you_mean(entry.name, all);
  error(entry.key, entry.path,
        std::string(spec.field(1)->note) + " (" + list + "); found \"" + entry.name + "\"" +
            (near.empty() ? "" : " (did you mean " + near + "?)"));
  return 0;
}

std::optional<double> field_value(const FieldSpec& f, const std::string& text,
                                  std::string& problem) {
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
    problem = "expected " + list + ", found \"" + text + "\"" +
              (near.empty() ? "" : " (did you mean " + near + "?)");
    return std::nullopt;
  }
  std::string unparsed;
  const auto v = parse_value_with_unit(text, unparsed);
  if (!v) {
    problem = "expected a number" + std::string(*f.unit ? " with its unit" : "") + ", found \"" +
              text + "\"";
    return std::nullopt;
  }
  if (!*f.unit) {
    if (!v->unit.empty()) {
      problem = "expected a number without a unit, found \"" + text + "\"";
      return std::nullopt;
    }
    return v->value;
  }
  const Unit* card_unit = find_unit(f.unit);
  const Unit* given = find_unit(v->unit);
  if (v->unit.empty() || !given || std::string(given->quantity) != card_unit->quantity) {
    problem =
        std::string("expected ") +
        (std::string("aeiou").find(card_unit->quantity[0]) != std::string::npos ? "an " : "a ") +
        card_unit->quantity + " in " + units_of_quantity(card_unit->quantity) + ", found \"" +
        text + "\"" + (v->unit.empty() ? " without a unit" : "");
    return std::nullopt;
  }
  return convert_unit(v->value, *given, *card_unit);
}

int field_width(CardKind kind, int field) {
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
  std::string problem;
  const auto v = field_value(f, n.Scalar(), problem);
  if (!v) error(n, key, problem, f.meaning);
  return v;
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
          if (static_cast<int>(text.size()) > field_width(spec.kind, f.number))
            error(n, key,
                  "a card field holds at most " + std::to_string(field_width(spec.kind, f.number)) +
                      " characters, found " + std::to_string(text.size()) + " (\"" + text + "\")",
                  f.meaning);
        }
      } else if (auto v = *f.refers_to ? reference(f, n, key) : number(f, n, key)) {
        // The range is the deck compiler's check (deck/fields.h), made at this key.
        text = field_text(spec.kind, f.number, *v);
      }
    } else if (auto it = last.find(id); it != last.end()) {
      text = it->second;
    } else if (f.range == FieldRange::Text) {
      text = "";
    } else {
      text = field_text(spec.kind, f.number, f.fallback);
      if (!in_range(f, f.fallback)) out.missing.push_back(Missing{&f, key});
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
  // Keys left out that the card needs: one message a key (a vector once, by its own key);
  // the compiler's complaint about the field then goes to the same key and is dropped.
  std::map<int, std::string> missing;
  for (const Missing& m : f.missing) {
    std::string key = m.key;
    if (key.back() == ']') key = key.substr(0, key.rfind('['));
    missing[m.spec->number] = key;
    bool reported = false;
    for (const DeckDiagnostic& d : diagnostics_.items()) reported = reported || d.key == key;
    if (!reported)
      error(node, key, "missing: a value " + range_symbols(*m.spec) + " is needed",
            m.spec->meaning);
  }
  for (CardField& field : r.fields) {
    if (auto m = missing.find(field.number); m != missing.end()) field.key = m->second;
    auto it = f.where.find(field.number);
    if (it == f.where.end()) continue;
    field.key = it->second.key;
    field.at = it->second.at;
  }
  return r;
}

int Reader::number_of(std::map<std::string, int>& names, const std::string& kind,
                      const Named& entry) {
  const YAML::Node n = lookup(entry.value, "number");
  if (present(n)) {
    FieldSpec f;
    if (auto v = number(f, n, entry.path + ".number")) {
      if (*v != std::floor(*v) || *v < 1) {
        error(n, entry.path + ".number", "expected a whole number from 1, found " + n.Scalar());
        return 0;
      }
      if (*v > std::numeric_limits<int>::max()) {  // beyond an int (found by the fuzzer)
        error(n, entry.path + ".number",
              "expected a whole number from 1 to 2147483647, found " + n.Scalar());
        return 0;
      }
      return names[entry.name] = static_cast<int>(*v);
    }
    return 0;
  }
  if (auto it = names.find(entry.name); it != names.end()) return it->second;
  if (int k = scenario::number_in_name(kind, entry.name)) return names[entry.name] = k;
  // The lowest number no other name holds; past the 1971 model's limit the compiler says so
  // (the format has no limit of its own).
  std::set<int> used;
  for (const auto& [name, number] : names) used.insert(number);
  int k = 1;
  while (used.count(k)) ++k;
  return names[entry.name] = k;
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
    error(root, "",
          "a scenario is a map of keys, starting with " + std::string(kScenarioKey) + ", found " +
              found_text(root));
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
      error(runs, "runs",
            "expected a list of runs, each with what it changes, found " + found_text(runs));
    } else {
      for (std::size_t i = 0; i < runs.size(); ++i) {
        const std::string path = "runs[" + std::to_string(i) + "]";
        if (!runs[i].IsMap()) {
          error(runs[i], path,
                "expected a map of what the run changes, found " + found_text(runs[i]));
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
  std::vector<const std::vector<std::string>*> allowed;
  for (const std::string& p : patterns) allowed.push_back(&keys_under_(p));
  bool any_keys = false;
  for (const auto* a : allowed) any_keys = any_keys || !a->empty();
  if (!any_keys) {
    error(node, path, "expected a single value, found a map");
    return;
  }
  std::map<std::string, int> lines;  // key -> the line it was first given on
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.Scalar();
    const std::string child = path.empty() ? key : path + "." + key;
    // YAML allows a key once a map; yaml-cpp would keep one of the values without a word.
    if (auto [first, fresh] = lines.emplace(key, it->first.Mark().line + 1); !fresh) {
      error(it->first, child,
            "duplicate key: given on line " + std::to_string(first->second) +
                " already; a map holds each key once");
      continue;
    }
    std::vector<std::string> next;
    for (std::size_t i = 0; i < patterns.size(); ++i) {
      const auto& a = *allowed[i];
      if (std::find(a.begin(), a.end(), key) != a.end()) next.push_back(join(patterns[i], key));
      if (std::find(a.begin(), a.end(), "*") != a.end()) next.push_back(join(patterns[i], "*"));
    }
    if (next.empty()) {
      // Every key the patterns allow, for "did you mean" (only for an unknown key).
      std::vector<std::string> all;
      for (const auto* a : allowed)
        for (const std::string& k : *a)
          if (k != "*" && std::find(all.begin(), all.end(), k) == all.end()) all.push_back(k);
      const std::string near = did_you_mean(key, all);
      error(it->first, child,
            "unknown key" + (near.empty() ? "" : " (did you mean " + near + "?)"));
      continue;
    }
    check_keys(it->second, child, next);
  }
}

}  // namespace hsri3d::scenario

namespace hsri3d {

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
  scenario::Reader reader(name, diagnostics);
  return reader.read(root);
}

namespace {

// The decks of the card records a scenario gave, with the reader's problems (`read`) and the
// compiler's merged in the order of the file; throws DeckError when there is an error.
DeckSet compile_scenario_cards(std::vector<CardRecord> cards, const DiagnosticList& read,
                               const std::string& name) {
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

}  // namespace

DeckSet read_scenario_text(const std::string& text, const std::string& name) {
  DiagnosticList read;
  std::vector<CardRecord> cards = cards_from_scenario(text, name, read);
  return compile_scenario_cards(std::move(cards), read, name);
}

DeckSet read_scenario_node(const YAML::Node& root, const std::string& name) {
  DiagnosticList read;
  scenario::Reader reader(name, read);
  std::vector<CardRecord> cards = reader.read(root);
  return compile_scenario_cards(std::move(cards), read, name);
}

std::optional<std::string> card_field_columns(CardKind kind, const FieldSpec& field,
                                              const std::string& text, std::string& problem) {
  const auto v = scenario::field_value(field, text, problem);
  if (!v) return std::nullopt;
  return scenario::format_field(*v, scenario::field_width(kind, field.number));
}

std::string deck_from_scenario(const std::string& text, const std::string& name) {
  DiagnosticList diagnostics;
  std::vector<CardRecord> cards = cards_from_scenario(text, name, diagnostics);
  if (diagnostics.error_count() > 0) throw DeckError(diagnostics.items());
  read_scenario_text(text, name);  // the deck written must compile: its errors now, not later
  return scenario::deck_text(cards);
}

}  // namespace hsri3d
