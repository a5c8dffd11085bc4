#pragma once
// Names of things in a scenario: keys made from a deck's labels ("SEAT CUSHION" ->
// seat_cushion), numbered names for what has no label (contact_7), and the near misses that a
// "did you mean" suggests.

#include <string>
#include <vector>

namespace hsri3d::scenario {

std::string numbered_name(const std::string& kind, int number);        // "contact_7"
int number_in_name(const std::string& kind, const std::string& name);  // 7, or 0
std::string key_for_label(const std::string& label, const std::string& kind, int number);
std::string label_for_key(const std::string& key);  // seat_cushion -> "SEAT CUSHION"
// The closest of `candidates` to `word` when it is a near miss, else "".
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace hsri3d::scenario
