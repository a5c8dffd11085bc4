// A run killed at any moment leaves only whole files, and the same input gives the same bytes.
// hsri3d run of a file of 50 data decks (later decks change only the title) is killed
// (SIGKILL) at ten moments spread over its length: every file left under its real name is byte
// for byte the file of the complete run (so every CSV and JSON parses and has the rows it
// declares), and the pages of the decks that finished are there.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "hsri3d/output/results_json.h"
#include "prerequisite.h"
#include "run_command.h"

extern char** environ;

namespace fs = std::filesystem;

namespace hsri3d {
namespace {

const std::string kSource = HSRI3D_SOURCE_DIR;
constexpr int kDecks = 50;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The sample deck, then 49 decks that each change only the title (V card).
fs::path fifty_decks(const fs::path& dir) {
  const fs::path deck = dir / "fifty.deck";
  std::ofstream out(deck);
  out << slurp(kSource + "/examples/a045.deck");
  for (int i = 2; i <= kDecks; ++i) out << "V\n    SAMPLE RUN, DECK " << i << "\nZ\n";
  return deck;
}

std::vector<std::string> run_args(const fs::path& deck, const fs::path& out) {
  return {HSRI3D_BINARY, "run", deck.string(), "-o",           out.string(),
          "--recording", "3",   "--date",      "FEB 23, 1971", "-q"};
}

pid_t spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

// Files being written that are not results yet: "<name>.partial" (movie and summary files as
// the run goes) and "<name>.tmp<pid>" (a whole file before its rename).
bool in_progress(const fs::path& p) {
  static const std::regex pattern(R"(.*\.(partial|tmp[0-9]+)$)");
  return std::regex_match(p.filename().string(), pattern);
}

std::map<std::string, std::string> whole_files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (!in_progress(e.path())) files[e.path().filename().string()] = slurp(e.path());
  return files;
}

TEST(KillSafety, AKilledRunLeavesOnlyWholeFiles) {
  HSRI3D_REQUIRE(fs::exists(HSRI3D_BINARY), "the hsri3d program is not built");
  const fs::path dir = fs::path(testing::TempDir()) / "hsri3d-kill";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path deck = fifty_decks(dir);

  // The complete run: what every kept file must equal. Its length sets the kill times.
  const auto start = std::chrono::steady_clock::now();
  const pid_t full = spawn(run_args(deck, dir / "full"));
  ASSERT_GT(full, 0);
  int status = 0;
  ASSERT_EQ(waitpid(full, &status, 0), full);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const double length =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto complete = whole_files(dir / "full");
  // Per deck: NAME-N.txt pages, .csv, .json, .movie, .summary; and the whole printout.
  ASSERT_EQ(complete.size(), 5u * kDecks + 1) << "files of the complete run";

  int with_finished_decks = 0, cut_short = 0;
  for (int k = 0; k < 10; ++k) {
    const fs::path out = dir / ("killed-" + std::to_string(k));
    const pid_t pid = spawn(run_args(deck, out));
    ASSERT_GT(pid, 0);
    // Moments from 3% to 93% of the run's length, not on a regular grid.
    const double at = length * (0.03 + 0.1 * k + 0.013 * ((k * 7) % 5));
    std::this_thread::sleep_for(std::chrono::duration<double>(at));
    kill(pid, SIGKILL);
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    if (!fs::exists(out)) continue;  // killed before it made its folder
    const auto kept = whole_files(out);
    int decks_done = 0;
    for (const auto& [name, bytes] : kept) {
      ASSERT_TRUE(complete.count(name)) << name << " is not a file of the complete run";
      EXPECT_EQ(bytes, complete.at(name)) << name << " differs from the complete run's";
      if (name.size() > 4 && name.substr(name.size() - 5) == ".json") {
        // It parses, and the CSV it names has the rows it declares (fingerprint).
        EXPECT_NO_THROW(read_results_json((out / name).string())) << name;
        ++decks_done;
      }
    }
    // A deck's pages are kept once its results are.
    for (int d = 1; d <= kDecks; ++d) {
      const std::string stem = "fifty-" + std::to_string(d);
      if (kept.count(stem + ".json")) {
        EXPECT_TRUE(kept.count(stem + ".txt")) << stem;
      }
    }
    if (decks_done > 0) ++with_finished_decks;
    if (decks_done < kDecks) ++cut_short;
  }
  // The kills landed both after some decks were done and before the last one.
  EXPECT_GE(with_finished_decks, 3);
  EXPECT_GE(cut_short, 3);
}

TEST(Determinism, TheSameInputGivesTheSameBytes) {
  HSRI3D_REQUIRE(fs::exists(HSRI3D_BINARY), "the hsri3d program is not built");
  const fs::path dir = fs::path(testing::TempDir()) / "hsri3d-determinism";
  fs::remove_all(dir);
  std::map<std::string, std::string> first;
  for (int i = 0; i < 2; ++i) {
    const fs::path out = dir / std::to_string(i);
    std::string log;
    ASSERT_EQ(test::run_program("run " + kSource + "/examples/a045.deck -o " + out.string() +
                                    " --recording 3 --date \"FEB 23, 1971\" -q",
                                log),
              0)
        << log;
    const std::string report = (out / "a045.html").string();
    if (fs::exists(kSource + "/web/dist/report.bundle.js")) {
      ASSERT_EQ(test::run_program("report " + kSource + "/examples/a045.deck -o " + report, log), 0)
          << log;
    }
    const auto files = whole_files(out);
    if (i == 0) {
      first = files;
      // printed pages, CSV, JSON, movie and summary files (and the report when it is built)
      EXPECT_GE(first.size(), 5u);
      continue;
    }
    ASSERT_EQ(files.size(), first.size());
    for (const auto& [name, bytes] : files) {
      ASSERT_TRUE(first.count(name)) << name;
      EXPECT_TRUE(bytes == first.at(name)) << name << " differs between two runs";
    }
  }
}

}  // namespace
}  // namespace hsri3d
