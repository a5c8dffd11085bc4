#pragma once
// Every card deck of examples/ and tests/fixtures/ (found on disk, so that a deck added later
// is converted and compared too), with the logical units its Q cards read: a file named
// NAME_unitN.deck is unit N of NAME.deck, not a deck of its own.

#include <algorithm>
#include <filesystem>
#include <map>
#include <ostream>
#include <regex>
#include <string>
#include <vector>

namespace hsri3d::test {

struct DeckCase {
  std::string path;  // relative to the source folder
  std::map<int, std::string> units;
};

// How GoogleTest prints a case (its path, not its bytes).
inline void PrintTo(const DeckCase& c, std::ostream* os) { *os << c.path; }

inline std::vector<DeckCase> every_deck() {
  namespace fs = std::filesystem;
  const fs::path root = HSRI3D_SOURCE_DIR;
  const std::regex unit_file("(.*)_unit([0-9]+)\\.deck");
  std::vector<DeckCase> out;
  std::map<std::string, std::map<int, std::string>> units;
  for (const char* dir : {"examples", "tests/fixtures"})
    for (const auto& e : fs::recursive_directory_iterator(root / dir)) {
      if (!e.is_regular_file() || e.path().extension() != ".deck") continue;
      const std::string rel = fs::relative(e.path(), root).generic_string();
      std::smatch m;
      if (std::regex_match(rel, m, unit_file))
        units[m[1].str() + ".deck"][std::stoi(m[2].str())] = e.path().string();
      else
        out.push_back({rel, {}});
    }
  for (DeckCase& c : out) c.units = units[c.path];
  std::sort(out.begin(), out.end(),
            [](const DeckCase& a, const DeckCase& b) { return a.path < b.path; });
  return out;
}

// A test name for a deck ("fixtures_decks_all_cards").
inline std::string deck_case_name(const DeckCase& c) {
  std::string n = c.path.substr(0, c.path.rfind('.'));
  if (n.rfind("tests/", 0) == 0) n = n.substr(6);
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

}  // namespace hsri3d::test
