// The scenario reader's body segments (A cards) and joints (C, D cards). The format names each
// segment with its parent and joint and each joint with the segments it joins; the 1971 model
// has three segments joined to the torso by the neck and the hip, and says so at the key.

#include <string>

#include "hsri3d/scenario/reader.h"

namespace hsri3d::scenario {

void Reader::segments(const YAML::Node& d, const std::string& prefix, bool first) {
  for (const Named& entry : named(d, prefix, "segments")) {
    const std::string& key = entry.name;
    const std::string& path = entry.path;
    const int index = model_index(entry, *card_spec('A', CardKind::Standard, "inertia"));
    if (index == 0) continue;
    const YAML::Node seg = entry.value;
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

void Reader::joints(const YAML::Node& d, const std::string& prefix) {
  for (const Named& entry : named(d, prefix, "joints")) {
    const std::string& key = entry.name;
    const std::string& path = entry.path;
    const int index = model_index(entry, *card_spec('C', CardKind::Standard));
    if (index == 0) continue;
    const YAML::Node j = entry.value;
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

}  // namespace hsri3d::scenario
