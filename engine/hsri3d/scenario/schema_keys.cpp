#include "hsri3d/scenario/schema_keys.h"

#include <algorithm>
#include <map>
#include <string_view>

#include "hsri3d/deck/fields.h"

namespace hsri3d::scenario {

namespace {

// "[2]" -> "[]", "{}" -> "*", "[#]" -> "[]".
std::string generalize(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.compare(i, 2, "{}") == 0) {
      out += '*';
      ++i;
    } else if (s[i] == '[') {
      const auto end = s.find(']', i);
      out += "[]";
      i = end;
    } else {
      out += s[i];
    }
  }
  return out;
}

std::vector<KeyPattern> make_patterns() {
  std::vector<KeyPattern> out;
  std::map<std::string, std::size_t> seen;  // each pattern's place in `out`
  // A pattern met again (a pulse point's time and value, linear and angular pulses) keeps
  // every unit it may have: "s|g|deg/s^2".
  auto add = [&](KeyPattern p) {
    const auto [it, is_new] = seen.emplace(p.pattern, out.size());
    if (is_new) {
      out.push_back(std::move(p));
      return;
    }
    KeyPattern& q = out[it->second];
    if (!p.unit.empty() && ("|" + q.unit + "|").find("|" + p.unit + "|") == std::string::npos) {
      q.unit += "|" + p.unit;
      q.meaning += "; " + p.meaning;
    }
    // Values of different ranges under one pattern (a point's time >= 0 and its value): the
    // pattern states no range; the compiler checks each at its key.
    if (q.spec && p.spec && q.spec->range != p.spec->range) q.spec = nullptr;
  };
  add({"title", "run title (V card)", "", "", "text", 'V', 1});
  add({"segments.*.parent", "the segment the joint joins it to (head and legs: torso)", "", "",
       "name", ' ', 0});
  add({"segments.*.joint", "the joint to its parent (head: neck, legs: hip)", "", "", "name", ' ',
       0});
  add({"joints.*.parent", "the segment above the joint (torso)", "", "", "name", ' ', 0});
  add({"joints.*.child", "the segment below the joint (neck: head, hip: legs)", "", "", "name", ' ',
       0});
  add({"ellipsoids.*.number", "the ellipsoid's number on the cards (B field 1)", "", "", "integer",
       'B', 1});
  add({"ellipsoids.*.restored", "true: a removed ellipsoid comes back as it was", "", "", "flag",
       'B', 0});
  add({"contacts.*.number", "the contact's number on the cards (J field 1)", "", "", "integer", 'J',
       1});
  add({"contacts.*.removed", "true: the contact is removed (J field 2 = 0)", "", "", "flag", 'J',
       2});
  add({"contacts.*.restored", "true: a removed contact comes back as it was", "", "", "flag", 'J',
       0});
  for (const CardSpec& c : card_specs()) {
    for (const FieldSpec& f : c.fields) {
      if (!*f.key) continue;
      const std::string object = generalize(c.object);
      KeyPattern p;
      p.pattern = object.empty() ? generalize(f.key) : object + "." + generalize(f.key);
      p.meaning = f.meaning;
      p.unit = f.unit;
      for (const auto& [name, value] : field_choices(f))
        p.choices += (p.choices.empty() ? "" : "|") + name;
      p.kind = f.range == FieldRange::Text      ? "text"
               : *f.refers_to                   ? "name"
               : !p.choices.empty() && !*f.unit ? "choice"
               : f.range == FieldRange::Whole   ? "integer"
                                                : "number";
      p.card = c.letter;
      p.field = f.number;
      p.spec = &f;
      add(p);
    }
  }
  return out;
}

// The step of `full` after `prefix` ("" when `full` is not under it), a view into `full`.
std::string_view next_step(std::string_view full, std::string_view prefix) {
  std::size_t start = 0;
  if (!prefix.empty()) {
    if (full.size() <= prefix.size() || full.compare(0, prefix.size(), prefix) != 0) return {};
    if (full[prefix.size()] != '.') return {};  // "[": an index, not a key
    start = prefix.size() + 1;
  }
  const auto end = full.find_first_of(".[", start);
  return full.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start);
}

}  // namespace

std::vector<std::string> pattern_steps(const std::string& pattern) {
  std::vector<std::string> out;
  std::string cur;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] == '.' || pattern[i] == '[') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
      if (pattern[i] == '[') {
        out.push_back("[]");
        ++i;
      }
    } else {
      cur += pattern[i];
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

const std::vector<KeyPattern>& deck_key_patterns() {
  static const std::vector<KeyPattern> patterns = make_patterns();
  return patterns;
}

std::vector<std::string> keys_under(const std::string& pattern) {
  std::vector<std::string> out;
  // Consecutive patterns mostly share their step (a card's fields): compared with the last one
  // added first, the list searched only for a new one.
  auto add = [&](std::string_view k) {
    if (k.empty() || (!out.empty() && out.back() == k)) return;
    if (std::find(out.begin(), out.end(), k) == out.end()) out.emplace_back(k);
  };
  std::string_view deck_pattern = pattern;
  if (pattern.empty()) {
    add("hsri3d_scenario");
    add("units");
    add("runs");
  } else if (pattern.rfind("runs[]", 0) == 0) {
    deck_pattern = pattern.size() > 7 ? deck_pattern.substr(7) : std::string_view{};
  }
  for (const KeyPattern& p : deck_key_patterns()) add(next_step(p.pattern, deck_pattern));
  return out;
}

const std::vector<std::string>& KeysUnder::operator()(const std::string& pattern) {
  auto it = known_.find(pattern);
  if (it == known_.end()) it = known_.emplace(pattern, keys_under(pattern)).first;
  return it->second;
}

std::optional<std::size_t> fixed_length(const std::string& pattern) {
  std::string p =
      pattern.rfind("runs[]", 0) == 0 ? pattern.substr(pattern.size() > 7 ? 7 : 6) : pattern;
  if (p == "runs[]" || p.empty()) return std::nullopt;
  // Vectors ([x, y, z]), points ([time, value]) and the twelve weights have a fixed length;
  // the lists of things (corners, points, words, pairs, forward contacts, events) do not.
  static const std::map<std::string, std::size_t> lengths = [] {
    std::map<std::string, std::size_t> m;
    for (const CardSpec& c : card_specs())
      for (const FieldSpec& f : c.fields) {
        if (!*f.key) continue;
        const std::string full =
            std::string(c.object).empty() ? f.key : std::string(c.object) + "." + f.key;
        // the last index of the key, when it is a number
        const auto open = full.rfind('[');
        if (open == std::string::npos || full.back() != ']' || full[open + 1] == '#') continue;
        const std::string list = generalize(full.substr(0, open)) + "[]";
        const std::size_t index = std::stoul(full.substr(open + 1));
        if (list.find("forward_structure") != std::string::npos) continue;
        m[list] = std::max(m[list], index + 1);
      }
    return m;
  }();
  if (auto it = lengths.find(p); it != lengths.end()) return it->second;
  return std::nullopt;
}

}  // namespace hsri3d::scenario
