// The exit codes of every subcommand (README, "Exit codes"; programs/hsri3d/exit_codes.h):
// 0 done, 2 bad input (usage errors and missing files too), 3 a run stopped by a fatal error,
// 4 an agreement below a requested gate. Each subcommand is run as a user would run it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "prerequisite.h"
#include "run_command.h"

namespace fs = std::filesystem;

namespace hsri3d {
namespace {

using test::run_program;

const std::string kSource = HSRI3D_SOURCE_DIR;
const std::string kDeck = kSource + "/examples/a045.deck";
const std::string kReference = kSource + "/data/reference/a045";

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

void write_lines(const fs::path& path, const std::vector<std::string>& lines) {
  std::ofstream out(path);
  for (const auto& l : lines) out << l << '\n';
}

// A working folder with the sample deck's outputs, a bad deck and a deck whose run stops.
class ExitCodes : public ::testing::Test {
 protected:
  static fs::path dir;
  static void SetUpTestSuite() {
    // One folder per test process: ctest runs the tests of this suite in parallel processes.
    dir = fs::path(testing::TempDir()) / ("hsri3d-exit-codes-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::vector<std::string> deck = read_lines(kDeck);
    // Bad input: field 2 of the first A card (the torso's mass) is not a number.
    std::vector<std::string> bad = deck;
    bad[0].replace(10, 10, "heavy     ");
    write_lines(dir / "bad.deck", bad);
    // A run that stops (Table 19): one halving allowed (S card field 3) and an extrapolation
    // limit no step can meet (R card field 8), as tests/regression's fatal-error test.
    std::vector<std::string> fatal = deck;
    for (auto& l : fatal) {
      if (l.rfind("R.0005", 0) == 0) l.replace(70, 10, ".000000001");
      if (l.rfind("S.005", 0) == 0) l.replace(20, 10, "1.        ");
    }
    write_lines(dir / "fatal.deck", fatal);
    std::string out;
    ASSERT_EQ(run_program("run " + kDeck + " -q --recording 3 --date X -o " + dir.string(), out), 0)
        << out;
  }
  static std::string path(const std::string& name) { return (dir / name).string(); }
  static int code(const std::string& args) {
    std::string out;
    return run_program(args, out);
  }
};
fs::path ExitCodes::dir;

const std::vector<std::string> kSubcommands = {"run",       "check",   "query",  "picture",
                                               "report",    "compare", "injury", "export mme",
                                               "correlate", "convert", "schema", "study"};

TEST_F(ExitCodes, HelpAndVersionAreDone) {
  EXPECT_EQ(code("--version"), 0);
  EXPECT_EQ(code("--help"), 0);
  for (const auto& s : kSubcommands) EXPECT_EQ(code(s + " --help"), 0) << s;
}

// Called with a subcommand's name the program adds that subcommand alone (main.cpp): its help is
// its own, and the program's help, with no subcommand named, still lists every one.
TEST_F(ExitCodes, ASubcommandNamedFirstIsTheOneAdded) {
  std::string all;
  ASSERT_EQ(run_program("--help", all), 0);
  for (const auto& s : kSubcommands) {
    const std::string name = s.substr(0, s.find(' '));
    EXPECT_NE(all.find("\n  " + name + " "), std::string::npos) << name << " in\n" << all;
    std::string own;
    ASSERT_EQ(run_program(name + " --help", own), 0) << name;
    EXPECT_NE(own.find("hsri3d " + name), std::string::npos) << own;
  }
}

TEST_F(ExitCodes, UsageErrorsAreBadInput) {
  EXPECT_EQ(code(""), 2);  // a subcommand is required
  EXPECT_EQ(code("frobnicate"), 2);
  for (const auto& s : kSubcommands) EXPECT_EQ(code(s + " --no-such-option 1"), 2) << s;
  EXPECT_EQ(code("run " + kDeck + " --recording 7"), 2);  // out of the option's range
}

TEST_F(ExitCodes, MissingFilesAreBadInput) {
  const std::string none = path("no-such-file");
  for (const auto& s : {"run", "check", "query", "picture", "report", "injury"})
    EXPECT_EQ(code(std::string(s) + " " + none), 2) << s;
  EXPECT_EQ(code("compare " + none + " --reference " + kReference), 2);
  EXPECT_EQ(code("export mme " + none + " -o " + path("mme-none")), 2);
  EXPECT_EQ(code("convert " + none + " -o " + path("none.yaml")), 2);
  EXPECT_EQ(code("correlate " + none + " " + kSource + "/examples/a045-test"), 2);
  EXPECT_EQ(code("correlate " + kDeck + " " + none), 2);
  EXPECT_EQ(code("compare " + kDeck + " --reference " + none), 2);
}

TEST_F(ExitCodes, BadFilesAreBadInput) {
  const std::string bad = path("bad.deck");
  EXPECT_EQ(code("run " + bad + " -o " + path("bad-out")), 2);
  EXPECT_FALSE(fs::exists(path("bad-out") + "/bad.txt"));  // nothing runs on a bad deck
  EXPECT_EQ(code("check " + bad), 2);
  EXPECT_EQ(code("convert " + bad + " -o " + path("bad.yaml")), 2);
  EXPECT_FALSE(fs::exists(path("bad.yaml")));
  EXPECT_EQ(code("report " + bad + " -o " + path("bad.html")), 2);
  EXPECT_EQ(code("injury " + bad), 2);
  EXPECT_EQ(code("compare " + bad + " --reference " + kReference), 2);
  // Results and movie files that are not what they claim to be.
  std::ofstream(path("garbage.json")) << "{\"format\": 7}\n";
  EXPECT_EQ(code("query " + path("garbage.json") + " --list"), 2);
  std::ofstream(path("garbage.movie")) << "not a movie file\n";
  EXPECT_EQ(code("picture " + path("garbage.movie") + " --svg " + path("svg")), 2);
}

TEST_F(ExitCodes, WorkDoneIsZero) {
  EXPECT_EQ(code("check " + kDeck), 0);
  EXPECT_EQ(code("convert " + kDeck + " -o " + path("a045.yaml")), 0);
  EXPECT_EQ(code("check " + path("a045.yaml")), 0);
  EXPECT_EQ(code("query " + path("a045.json") + " --list"), 0);
  EXPECT_EQ(code("picture " + path("a045.movie") + " --begin 0 --final 0.01 --svg " + path("svg")),
            0);
  EXPECT_EQ(code("injury " + kDeck), 0);
  EXPECT_EQ(code("compare " + kDeck + " --reference " + kReference), 0);
  EXPECT_EQ(code("export mme " + path("a045.json") + " -o " + path("mme")), 0);
  EXPECT_EQ(code("correlate " + path("a045.json") + " " + kSource + "/examples/a045-test"), 0);
}

TEST_F(ExitCodes, TheReportIsDone) {
  HSRI3D_REQUIRE(fs::exists(kSource + "/web/dist/report.bundle.js"),
                 "web bundle not built: cd web && npm ci && npm run build");
  EXPECT_EQ(code("report " + kDeck + " -o " + path("a045.html")), 0);
  EXPECT_EQ(code("report " + path("fatal.deck") + " -o " + path("fatal.html")), 3);
  EXPECT_TRUE(fs::exists(path("fatal.html")));  // what the run established is reported
}

TEST_F(ExitCodes, ARunStoppedByAFatalErrorIsThree) {
  std::string out;
  EXPECT_EQ(run_program("run " + path("fatal.deck") + " --date X -o " + path("fatal"), out), 3)
      << out;
  EXPECT_NE(out.find("MAXIMUM NUMBER OF INTERVAL SUBDIVISION EXCEEDED"), std::string::npos) << out;
  // What was established is kept, and the pages say where the run stopped.
  std::ifstream pages(path("fatal") + "/fatal.txt");
  std::stringstream text;
  text << pages.rdbuf();
  EXPECT_NE(text.str().find("RUN STOPPED AT TIME"), std::string::npos);
  EXPECT_TRUE(fs::exists(path("fatal") + "/fatal.json"));
  EXPECT_EQ(code("injury " + path("fatal.deck")), 3);
  EXPECT_EQ(code("compare " + path("fatal.deck") + " --reference " + kReference), 3);
  EXPECT_EQ(code("export mme " + path("fatal.deck") + " -o " + path("fatal-mme")), 3);
}

TEST_F(ExitCodes, AnAgreementBelowTheGateIsFour) {
  // The sample run: 95.3% within one printed digit, 98.0% within five.
  EXPECT_EQ(code("compare " + kDeck + " --reference " + kReference + " --min-within-one 0.95"), 0);
  EXPECT_EQ(code("compare " + kDeck + " --reference " + kReference + " --min-within-one 0.96"), 4);
  EXPECT_EQ(code("compare " + kDeck + " --reference " + kReference + " --min-within-five 0.99"), 4);
  // Rated against the data set made from the report's tables: every pair above 0.8.
  const std::string test = kSource + "/examples/a045-test";
  EXPECT_EQ(code("correlate " + path("a045.json") + " " + test + " --min-rating 0.8"), 0);
  EXPECT_EQ(code("correlate " + path("a045.json") + " " + test + " --min-rating 0.999"), 4);
}

}  // namespace
}  // namespace hsri3d
