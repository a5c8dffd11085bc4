// The scenario reader's contact ellipsoids (B cards), contact surfaces (J cards and their
// name and time-point cards), injury designations (K) and ellipsoid-contact pairs (W). Both
// ellipsoids and contacts are maps by name; their card numbers are taken as the names come
// (or from their `number` key), and the 1971 model's limits are the compiler's checks.

#include <algorithm>
#include <string>

#include "hsri3d/scenario/naming.h"
#include "hsri3d/scenario/reader.h"

namespace hsri3d::scenario {

void Reader::ellipsoids(const YAML::Node& d, const std::string& prefix) {
  for (const Named& entry : named(d, prefix, "ellipsoids")) {
    const std::string& key = entry.name;
    const std::string& path = entry.path;
    const YAML::Node e = entry.value;
    const int n = number_of(ellipsoid_numbers_, "ellipsoid", entry);
    if (n == 0) continue;
    const std::string identity = "B" + std::to_string(n);
    last_.erase(identity);  // an ellipsoid card is always given whole
    Fields f = fields(*card_spec('B', CardKind::Standard), e, path, identity);
    const YAML::Node restored = lookup(e, "restored"), segment = lookup(e, "segment");
    if (present(restored) && restored.Scalar() == "true") {
      f.text.erase(
          std::remove_if(f.text.begin(), f.text.end(), [](const auto& p) { return p.first >= 6; }),
          f.text.end());
      f.missing.clear();  // restored as it was (Table 8)
    }
    if (present(segment) && segment.Scalar() == "removed") f.missing.clear();
    f.text.emplace_back(1, field_text(CardKind::Standard, 1, n));
    CardRecord b = make(CardKind::Standard, 'B', f, e, path);
    Fields name = fields(*card_spec('B', CardKind::EllipsoidName), e, path, identity + "n");
    if (name.text.empty()) name.text.emplace_back(1, scenario::label_for_key(key));
    b.special.push_back(make(CardKind::EllipsoidName, 'B', name, e, path));
    cards_.push_back(std::move(b));
  }
}

void Reader::contacts(const YAML::Node& d, const std::string& prefix) {
  const CardSpec& point = *card_spec('J', CardKind::ContactTimePoint);
  for (const Named& entry : named(d, prefix, "contacts")) {
    const std::string& key = entry.name;
    const std::string& path = entry.path;
    const YAML::Node c = entry.value;
    const int n = number_of(contact_numbers_, "contact", entry);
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
        error(present(corners) ? corners : entry.key, path + ".corners",
              "expected a list of time points (time, middle, second, third corners), found " +
                  found_text(corners));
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

}  // namespace hsri3d::scenario
