#include "hsri3d/scenario/naming.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>

namespace hsri3d::scenario {

std::string numbered_name(const std::string& kind, int number) {
  return kind + "_" + std::to_string(number);
}

int number_in_name(const std::string& kind, const std::string& name) {
  const std::string prefix = kind + "_";
  if (name.rfind(prefix, 0) != 0 || name.size() == prefix.size()) return 0;
  for (std::size_t i = prefix.size(); i < name.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(name[i]))) return 0;
  return std::atoi(name.c_str() + prefix.size());
}

std::string key_for_label(const std::string& label, const std::string& kind, int number) {
  std::string key;
  for (char c : label) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u))
      key += static_cast<char>(std::tolower(u));
    else if (!key.empty() && key.back() != '_')
      key += '_';
  }
  while (!key.empty() && key.back() == '_') key.pop_back();
  if (key.empty() || std::isdigit(static_cast<unsigned char>(key[0])))
    return numbered_name(kind, number);
  return key;
}

std::string label_for_key(const std::string& key) {
  std::string label;
  for (char c : key)
    label += c == '_' ? ' ' : static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return label;
}

namespace {
std::size_t distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}
}  // namespace

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = 0;
  for (const std::string& c : candidates) {
    const std::size_t d = distance(word, c);
    if (best.empty() || d < best_d) {
      best = c;
      best_d = d;
    }
  }
  // A near miss: a few edits, fewer than half the word.
  if (best.empty() || best_d > std::max<std::size_t>(2, word.size() / 3) ||
      best_d * 2 >= std::max(word.size(), best.size()))
    return "";
  return best;
}

}  // namespace hsri3d::scenario
