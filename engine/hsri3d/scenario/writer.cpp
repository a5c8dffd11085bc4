// Card records -> scenario (deck -> YAML). Each card's fields go to the keys the table of card
// fields gives them; the first deck is written whole, a later deck only with what it changes.

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "hsri3d/deck/fields.h"
#include "hsri3d/deck/number.h"
#include "hsri3d/scenario/deck_format.h"
#include "hsri3d/scenario/naming.h"
#include "hsri3d/scenario/scenario.h"
#include "hsri3d/scenario/schema_keys.h"
#include "hsri3d/scenario/tree.h"
#include "hsri3d/scenario/units.h"

namespace hsri3d {

using scenario::Tree;

namespace {

struct Value {
  std::string path;  // full key path in the deck's tree
  std::string text;
  bool quoted = false;
};

bool near(double a, double b) {
  return std::fabs(a - b) <= 1e-12 * std::max({1.0, std::fabs(a), std::fabs(b)});
}

class Writer {
 public:
  explicit Writer(ScenarioUnits units) : units_(units) {}

  void deck(const std::vector<const CardRecord*>& cards, Tree& out, bool first);

 private:
  std::string number_text(const FieldSpec& f, double v) const;
  std::string choice_text(const FieldSpec& f, double v) const;
  std::string ref_text(const FieldSpec& f, double v) const;
  // The values of the fields of `c` that have scenario keys, under `object`.
  void render(const CardRecord& c, const CardSpec& spec, const std::string& object,
              std::vector<Value>& out) const;
  std::string object_of(const CardSpec& spec, const CardRecord& c, int index) const;
  void put(Tree& t, const std::vector<Value>& values) {
    for (const Value& v : values) scenario::set_path(t, v.path, v.text, v.quoted);
  }
  // Writes only what differs from the last card of the same identity (later decks).
  void put_changes(Tree& t, const std::string& identity, std::vector<Value> values, bool first);

  void card_b(const CardRecord& c, Tree& t);
  void card_j(const CardRecord& c, Tree& t);
  void card_k(const CardRecord& c, Tree& t);

  ScenarioUnits units_;
  std::map<int, std::string> ellipsoid_names_, contact_names_;
  std::map<std::string, std::map<std::string, std::string>> last_;
  // Table points (1-6 pulses, 7 debug words) as the decks so far left them.
  std::array<std::vector<double>, 7> times_;
};

std::string Writer::number_text(const FieldSpec& f, double v) const {
  const std::string unit = f.unit;
  if (unit.empty()) return scenario::shortest(v);
  if (units_ == ScenarioUnits::Report) return scenario::shortest(v) + " " + unit;
  const std::string si = si_unit_for(unit);
  const double x = convert_unit(v, *find_unit(unit), *find_unit(si));
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return std::string(buf) + " " + si;
}

std::string Writer::choice_text(const FieldSpec& f, double v) const {
  const auto choices = field_choices(f);
  for (const auto& [name, value] : choices)
    if (value == v) return name;
  // Table 7 reads many switches by sign only: the choice of the same sign.
  for (const auto& [name, value] : choices)
    if ((v < 0 && value < 0) || (v > 0 && value > 0)) return name;
  return scenario::shortest(v);
}

std::string Writer::ref_text(const FieldSpec& f, double v) const {
  const int n = static_cast<int>(v);
  const bool contacts = std::string(f.refers_to) == "contacts";
  const auto& names = contacts ? contact_names_ : ellipsoid_names_;
  if (auto it = names.find(n); it != names.end()) return it->second;
  return scenario::numbered_name(contacts ? "contact" : "ellipsoid", n);
}

void Writer::render(const CardRecord& c, const CardSpec& spec, const std::string& object,
                    std::vector<Value>& out) const {
  for (const FieldSpec& f : spec.fields) {
    if (!*f.key) continue;
    const CardField* field = c.field(f.number);
    if (!field) continue;
    Value v;
    v.path = object.empty() ? f.key : object + "." + f.key;
    if (f.range == FieldRange::Text) {
      v.text = field->trimmed();
      v.quoted = true;
    } else if (*f.refers_to) {
      if (field->value == 0.0) continue;
      v.text = ref_text(f, field->value);
    } else if (*f.choices && *f.unit) {
      v.text = field->value < 0 ? field_choices(f).front().first : number_text(f, field->value);
    } else if (*f.choices) {
      v.text = choice_text(f, field->value);
    } else {
      v.text = number_text(f, field->value);
    }
    out.push_back(v);
  }
}

std::string Writer::object_of(const CardSpec& spec, const CardRecord& c, int index) const {
  std::string name;
  if (*spec.names) {
    const CardField* f1 = c.field(1);
    name = spec_name(spec.names, static_cast<int>(std::fabs(f1 ? f1->value : 0.0)));
  }
  return scenario::substitute(spec.object, name, index);
}

void Writer::put_changes(Tree& t, const std::string& identity, std::vector<Value> values,
                         bool first) {
  auto& last = last_[identity];
  // A vector ([x, y, z]) is written whole when any of its values changed.
  auto vector_of = [](const std::string& path) {
    const auto open = path.rfind('[');
    return open != std::string::npos && path.back() == ']' ? path.substr(0, open) : path;
  };
  std::set<std::string> changed_vectors;
  for (const Value& v : values) {
    auto it = last.find(v.path);
    if (first || it == last.end() || it->second != v.text)
      changed_vectors.insert(vector_of(v.path));
  }
  std::vector<Value> changed;
  for (const Value& v : values)
    if (changed_vectors.count(vector_of(v.path))) changed.push_back(v);
  // A card repeated unchanged still says that it is there (its first value).
  if (changed.empty() && !values.empty()) changed.push_back(values.front());
  for (const Value& v : values) last[v.path] = v.text;
  put(t, changed);
}

void Writer::card_b(const CardRecord& c, Tree& t) {
  const int n = static_cast<int>(c.field(1)->value);
  const std::string label = c.special.empty() ? "" : c.special[0].field(1)->trimmed();
  std::string key = scenario::key_for_label(label, "ellipsoid", n);
  if (c.field(2)->value == 0.0 && ellipsoid_names_.count(n)) key = ellipsoid_names_[n];
  for (const auto& [other, name] : ellipsoid_names_)
    if (other != n && name == key) key = scenario::numbered_name("ellipsoid", n);
  ellipsoid_names_[n] = key;
  const std::string object = "ellipsoids." + key;
  scenario::set_path(t, object + ".number", std::to_string(n));
  if (scenario::label_for_key(key) != label) scenario::set_path(t, object + ".label", label, true);
  std::vector<Value> values;
  render(c, *card_spec('B', CardKind::Standard), object, values);
  const double seg = c.field(2)->value;
  const bool restore = seg != 0.0 && c.field(6)->value == 0.0 && c.field(7)->value == 0.0 &&
                       c.field(8)->value == 0.0;
  for (const Value& v : values) {
    if (seg == 0.0 && v.path != object + ".segment") continue;
    if (restore && v.path != object + ".segment") continue;
    scenario::set_path(t, v.path, v.text, v.quoted);
  }
  if (restore) scenario::set_path(t, object + ".restored", "true");
}

void Writer::card_j(const CardRecord& c, Tree& t) {
  const int n = static_cast<int>(c.field(1)->value);
  const CardRecord* name_card = c.special.empty() ? nullptr : &c.special[0];
  const std::string label = name_card ? name_card->field(1)->trimmed() : "";
  std::string key = scenario::key_for_label(label, "contact", n);
  // A contact removed keeps the name it has (its name card is read but not used).
  if (c.field(2)->value == 0.0 && contact_names_.count(n)) key = contact_names_[n];
  for (const auto& [other, name] : contact_names_)
    if (other != n && name == key) key = scenario::numbered_name("contact", n);
  contact_names_[n] = key;
  const std::string object = "contacts." + key;
  scenario::set_path(t, object + ".number", std::to_string(n));
  if (c.field(2)->value == 0.0) {
    scenario::set_path(t, object + ".removed", "true");
    return;
  }
  if (c.field(4)->value == 0.0 && c.field(5)->value == 0.0 && c.field(6)->value == 0.0) {
    scenario::set_path(t, object + ".restored", "true");
    return;
  }
  if (scenario::label_for_key(key) != label) scenario::set_path(t, object + ".label", label, true);
  std::vector<Value> values;
  render(c, *card_spec('J', CardKind::Standard), object, values);
  if (name_card) {
    std::vector<Value> named;
    render(*name_card, *card_spec('J', CardKind::ContactName), object, named);
    for (const Value& v : named)
      if (v.path != object + ".label") values.push_back(v);
  }
  const CardSpec& point = *card_spec('J', CardKind::ContactTimePoint);
  for (std::size_t i = 1; i < c.special.size(); ++i)
    render(c.special[i], point, scenario::substitute(point.object, key, static_cast<int>(i - 1)),
           values);
  put(t, values);
}

void Writer::card_k(const CardRecord& c, Tree& t) {
  const CardSpec& spec = *card_spec('K', CardKind::Standard, card_variant(c));
  std::vector<Value> values;
  // "The first zero or blank field encountered from left to right terminates the card."
  for (const FieldSpec& f : spec.fields) {
    if (!*f.key) continue;
    const double v = c.field(f.number)->value;
    const bool forward = std::string(f.key).rfind("forward", 0) == 0;
    if (v == 0.0 && forward) break;
    if (v == 0.0) continue;
    values.push_back({std::string(spec.object) + "." + f.key, ref_text(f, v), false});
  }
  if (values.empty()) values.push_back({std::string(spec.object) + ".forward_structure", "[]"});
  put(t, values);
}

void Writer::deck(const std::vector<const CardRecord*>& cards, Tree& out, bool first) {
  // Points and deletions of the tables of this deck, in card order (N, O, P).
  std::array<std::vector<std::pair<double, std::string>>, 7> added;  // time, rendered point
  std::array<std::vector<std::pair<double, double>>, 7> deleted;
  std::vector<std::pair<double, std::string>> words;  // debug words (table 7) added
  int pairs = 0;
  for (const CardRecord* cp : cards) {
    const CardRecord& c = *cp;
    if (c.kind != CardKind::Standard) continue;
    const std::string variant = card_variant(c);
    const CardSpec* spec = card_spec(c.letter, c.kind, variant);
    switch (c.letter) {
      case 'V':
        if (!c.special.empty())
          put_changes(out, "V", {{"title", c.special[0].field(1)->trimmed(), true}}, true);
        break;
      case 'A': {
        std::vector<Value> values;
        const std::string object = object_of(*spec, c, 0);
        if (first && c.field(1)->value != 1 && c.field(1)->value != -1) {
          values.push_back({object + ".parent", "torso"});
          values.push_back({object + ".joint", std::fabs(c.field(1)->value) == 2 ? "neck" : "hip"});
        }
        render(c, *spec, object, values);
        put(out, values);
        break;
      }
      case 'B':
        card_b(c, out);
        break;
      case 'J':
        card_j(c, out);
        break;
      case 'K':
        card_k(c, out);
        break;
      case 'N': {
        const int n = static_cast<int>(std::fabs(c.field(1)->value));
        const double time = c.field(2)->value;
        auto& list = added[n - 1];
        std::erase_if(list, [&](const auto& p) { return near(p.first, time); });
        const FieldSpec& ft = *spec->field(2);
        const FieldSpec& fv = *spec->field(3);
        list.emplace_back(
            time, "[" + number_text(ft, time) + ", " + number_text(fv, c.field(3)->value) + "]");
        break;
      }
      case 'O': {
        const int n = static_cast<int>(c.field(1)->value);
        const double lo = c.field(2)->value, hi = c.field(3)->value;
        auto inside = [&](double t) { return (t > lo || near(t, lo)) && (t < hi || near(t, hi)); };
        auto& list = n == 7 ? words : added[n - 1];
        std::erase_if(list, [&](const auto& p) { return inside(p.first); });
        // A deletion that takes nothing of the earlier decks' points is folded away.
        if (std::any_of(times_[n - 1].begin(), times_[n - 1].end(), inside))
          deleted[n - 1].emplace_back(lo, hi);
        std::erase_if(times_[n - 1], inside);
        break;
      }
      case 'P':
        for (const CardRecord& s : c.special) {
          const double t = s.field(2)->value;
          if (t < 0) break;
          std::erase_if(words, [&](const auto& p) { return near(p.first, t); });
          const ParsedHexWord w = parse_hex_word(s.field(3)->raw);
          char hex[16];
          std::snprintf(hex, sizeof hex, "%08X", w.value);
          words.emplace_back(
              t, number_text(*card_spec('P', CardKind::DebugWord)->field(2), t) + "|" + hex);
        }
        break;
      case 'W': {
        std::vector<Value> values;
        render(c, *spec, scenario::substitute(spec->object, "", pairs++), values);
        put(out, values);
        break;
      }
      case 'C':
      case 'D':
      case 'E':
      case 'F':
      case 'G':
      case 'H':
      case 'I':
      case 'L':
      case 'M':
      case 'R':
      case 'S':
      case 'T':
      case 'U':
      case 'X':
      case 'Y': {
        if (!spec) break;
        std::vector<Value> values;
        const std::string object = object_of(*spec, c, 0);
        if (first && (c.letter == 'C' || c.letter == 'D')) {
          const bool neck = c.field(1)->value == 1;
          values.push_back({object + ".parent", "torso"});
          values.push_back({object + ".child", neck ? "head" : "legs"});
        }
        render(c, *spec, object, values);
        std::string identity = std::string(1, c.letter) + variant + object;
        if (c.letter == 'L') {
          const bool saturation = c.field(8)->value != 0.0 && !c.special.empty();
          const CardSpec& s = *card_spec('L', CardKind::BeltSaturation);
          const auto& last = last_[identity];
          if (saturation) {
            render(c.special[0], s, object, values);
          } else if (last.count(object + ".saturation_force")) {
            values.push_back({object + ".saturation_force", number_text(*s.field(1), 0.0)});
            values.push_back({object + ".unloading_slope", number_text(*s.field(2), 0.0)});
          }
        } else {
          for (const CardRecord& s : c.special)
            if (const CardSpec* ss = card_spec(c.letter, s.kind)) render(s, *ss, object, values);
        }
        put_changes(out, identity, values, first);
        break;
      }
      default:
        break;
    }
  }
  static const char* pulses[] = {"x", "y", "z", "yaw", "pitch", "roll"};
  for (int n = 0; n < 7; ++n) {
    const std::string object = n < 6 ? std::string("vehicle.pulses.") + pulses[n] : "output.debug";
    const CardSpec* o = card_spec('O', CardKind::Standard, n < 6 ? "pulse" : "debug");
    for (std::size_t i = 0; i < deleted[n].size(); ++i) {
      const std::string p = object + ".delete[" + std::to_string(i) + "]";
      scenario::set_path(out, p + "[0]", number_text(*o->field(2), deleted[n][i].first));
      scenario::set_path(out, p + "[1]", number_text(*o->field(3), deleted[n][i].second));
    }
    auto& list = n < 6 ? added[n] : words;
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (n < 6) {
        Tree& item = out.child("vehicle").child("pulses").child(pulses[n]).child("points").item(i);
        item.kind = Tree::Kind::Scalar;
        item.scalar = list[i].second;
      } else {
        const auto bar = list[i].second.find('|');
        const std::string p = "output.debug.words[" + std::to_string(i) + "]";
        scenario::set_path(out, p + ".time", list[i].second.substr(0, bar));
        scenario::set_path(out, p + ".word", list[i].second.substr(bar + 1), true);
      }
      times_[n].push_back(list[i].first);
    }
  }
}

// Puts the keys of every map in the order of the key patterns (the table's order), whatever the
// order of the deck's cards: a deck and the deck written from its scenario give one scenario.
void canonical_order(Tree& t, const std::string& pattern, scenario::KeysUnder& keys_under) {
  if (t.kind == Tree::Kind::List) {
    const std::string item = pattern + "[]";
    for (Tree& i : t.list) canonical_order(i, item, keys_under);
    return;
  }
  if (t.kind != Tree::Kind::Map) return;
  const std::vector<std::string>& order = keys_under(pattern);
  // Each key's place in the order (a name the scenario chooses takes the place of "*"), found
  // once; a stable sort by it.
  const auto star = std::find(order.begin(), order.end(), "*") - order.begin();
  std::vector<std::pair<std::ptrdiff_t, std::size_t>> ranked;  // (place, index in the map)
  std::vector<bool> named(t.map.size());
  for (std::size_t i = 0; i < t.map.size(); ++i) {
    const auto place = std::find(order.begin(), order.end(), t.map[i].first) - order.begin();
    named[i] = place < static_cast<std::ptrdiff_t>(order.size());
    ranked.emplace_back(named[i] ? place : star, i);
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::pair<std::string, Tree>> sorted;
  sorted.reserve(t.map.size());
  for (const auto& [place, i] : ranked) sorted.push_back(std::move(t.map[i]));
  t.map = std::move(sorted);
  const std::string prefix = pattern.empty() ? "" : pattern + ".";
  for (std::size_t j = 0; j < t.map.size(); ++j)
    canonical_order(t.map[j].second, prefix + (named[ranked[j].second] ? t.map[j].first : "*"),
                    keys_under);
}

}  // namespace

bool looks_like_scenario(const std::string& text) {
  // The first line that is neither blank nor a comment starts with the format key.
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    if (line.compare(first, 3, "---") == 0) continue;
    return line.compare(first, std::string(kScenarioKey).size(), kScenarioKey) == 0;
  }
  return false;
}

std::string scenario_from_cards(const std::vector<CardRecord>& cards, ScenarioUnits units) {
  Writer writer(units);
  scenario::KeysUnder keys_under;
  Tree root;
  scenario::set_path(root, kScenarioKey, std::to_string(kScenarioVersion));
  scenario::set_path(root, "units", units == ScenarioUnits::SI ? "si" : "report");
  std::vector<const CardRecord*> deck;
  int decks = 0;
  for (const CardRecord& c : cards) {
    if (c.kind == CardKind::Standard && c.letter == 'Z') {
      Tree t;
      writer.deck(deck, t, decks == 0);
      canonical_order(t, decks == 0 ? "" : "runs[]", keys_under);
      if (decks == 0) {
        for (auto& kv : t.map) root.map.push_back(std::move(kv));
      } else {
        Tree& run = root.child("runs").item(static_cast<std::size_t>(decks - 1));
        run = std::move(t);
        if (run.kind == Tree::Kind::None) run.kind = Tree::Kind::Map;
      }
      ++decks;
      deck.clear();
    } else if (c.kind == CardKind::Standard && c.letter != 'Q') {
      deck.push_back(&c);
    }
  }
  return scenario::emit_yaml(root);
}

}  // namespace hsri3d
