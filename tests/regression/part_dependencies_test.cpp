// The part dependencies of CMakeLists.txt (set(HSRI3D_DEPS_<part> "...")) match the includes: a
// part's files (engine/hsri3d/<part>/) include only headers of their own part, of model/, and of
// the parts the part lists. The includes that break the intended layering today are listed below
// with the reason; the test fails on any other, and on a listed one that has gone (so the list
// only shrinks).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace {

const fs::path kSource = HSRI3D_SOURCE_DIR;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::map<std::string, std::set<std::string>> listed_dependencies() {
  std::map<std::string, std::set<std::string>> deps;
  const std::string cmake = read_text(kSource / "CMakeLists.txt");
  const std::regex set_deps(R"re(set\(HSRI3D_DEPS_(\w+) "([^"]*)"\))re");
  for (std::sregex_iterator it(cmake.begin(), cmake.end(), set_deps), end; it != end; ++it) {
    std::set<std::string>& d = deps[(*it)[1].str()];
    std::stringstream list((*it)[2].str());
    for (std::string part; std::getline(list, part, ';');)
      if (!part.empty()) d.insert(part);
  }
  return deps;
}

// (part, included part) -> the file that does it, for every include of another part's header.
std::map<std::pair<std::string, std::string>, std::string> includes_of_other_parts() {
  std::map<std::pair<std::string, std::string>, std::string> found;
  const std::regex include(R"re(#include "hsri3d/(\w+)/)re");
  for (const auto& dir : fs::directory_iterator(kSource / "engine/hsri3d")) {
    if (!dir.is_directory()) continue;
    const std::string part = dir.path().filename().string();
    for (const auto& f : fs::directory_iterator(dir.path())) {
      const std::string text = read_text(f.path());
      for (std::sregex_iterator it(text.begin(), text.end(), include), end; it != end; ++it) {
        const std::string other = (*it)[1].str();
        if (other != part && other != "model")
          found.emplace(std::make_pair(part, other), f.path().filename().string());
      }
    }
  }
  return found;
}

// Includes against the intended layering, kept until they are mended (docs/performance.md).
// None are left: the mechanics know only the Model, their own outcomes and the DebugSink
// interface; the run (simulation/) puts them behind the integrators' contract.
const std::set<std::pair<std::string, std::string>> kKnownExceptions = {};

TEST(PartDependencies, EveryIncludeOfAnotherPartIsListedInCMakeLists) {
  const auto deps = listed_dependencies();
  ASSERT_GE(deps.size(), 8u) << "no HSRI3D_DEPS_ lists found in CMakeLists.txt";
  for (const auto& [edge, file] : includes_of_other_parts()) {
    const auto& [part, other] = edge;
    if (kKnownExceptions.count(edge)) continue;
    const auto it = deps.find(part);
    ASSERT_NE(it, deps.end()) << part << " has no HSRI3D_DEPS_" << part << " in CMakeLists.txt";
    EXPECT_TRUE(it->second.count(other))
        << "engine/hsri3d/" << part << "/" << file << " includes a header of " << other
        << ", which HSRI3D_DEPS_" << part << " does not list";
  }
}

TEST(PartDependencies, TheKnownExceptionsAreStillThere) {
  const auto found = includes_of_other_parts();
  for (const auto& edge : kKnownExceptions)
    EXPECT_TRUE(found.count(edge)) << edge.first << " no longer includes " << edge.second
                                   << ": remove it from kKnownExceptions";
}

TEST(PartDependencies, TheListsNameOnlyParts) {
  for (const auto& [part, deps] : listed_dependencies())
    for (const auto& d : deps)
      EXPECT_TRUE(fs::is_directory(kSource / "engine/hsri3d" / d)) << part << " lists " << d;
}

}  // namespace
