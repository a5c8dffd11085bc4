// The scenario reader's belts (L, M cards), vehicle pulses (N points, O deletions, U
// multipliers), debug words (P cards, O deletions of table 7) and the cards of a fixed place
// in a scenario (E-I initial conditions, R, S, T controls, X, Y injury input).

#include <string>

#include "hsri3d/scenario/reader.h"
#include "hsri3d/scenario/tree.h"

namespace hsri3d::scenario {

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

void Reader::belts(const YAML::Node& d, const std::string& prefix) {
  for (const Named& entry : named(d, prefix, "belts")) {
    const int index = model_index(entry, *card_spec('L', CardKind::Standard));
    if (index == 0) continue;
    simple('L', "", d, prefix, entry.name, index);
    simple('M', "", d, prefix, entry.name, index);
  }
}

void Reader::deletions(const YAML::Node& list, const std::string& path, const CardSpec& o,
                       int table) {
  if (!present(list) || !list.IsSequence()) return;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string key = path + ".delete[" + std::to_string(i) + "]";
    if (!list[i].IsSequence()) {
      error(list[i], key, "expected [lowest time, highest time], found " + found_text(list[i]));
      continue;
    }
    Fields f;
    for (int k = 0; k < 2; ++k) {
      const std::string kk = key + "[" + std::to_string(k) + "]";
      const YAML::Node v = lookup(list[i], "[" + std::to_string(k) + "]");
      if (!present(v)) continue;  // the length is the key check's (a list of 2 values)
      if (auto t = number(*o.field(2 + k), v, kk)) {
        f.text.emplace_back(2 + k, field_text(CardKind::Standard, 2 + k, *t));
        f.where[2 + k] = Place{kk, at(v)};
      }
    }
    f.text.emplace_back(1, field_text(CardKind::Standard, 1, table));
    cards_.push_back(make(CardKind::Standard, 'O', f, list[i], key));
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
    deletions(lookup(p, "delete"), path, o, n);
    const CardSpec& spec = *card_spec('N', CardKind::Standard, n <= 3 ? "linear" : "angular");
    const YAML::Node points = lookup(p, "points");
    if (present(points) && points.IsSequence())
      for (std::size_t i = 0; i < points.size(); ++i) {
        const std::string key = path + ".points[" + std::to_string(i) + "]";
        if (!points[i].IsSequence() || points[i].size() != 2) {
          error(points[i], key, "expected a point [time, value], found " + found_text(points[i]),
                spec.field(3)->meaning);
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
  deletions(lookup(dbg, "delete"), path, *card_spec('O', CardKind::Standard, "debug"), 7);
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

}  // namespace hsri3d::scenario
