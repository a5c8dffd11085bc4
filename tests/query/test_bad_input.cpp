// Bad input to the query program, each class with its message: results files that are missing,
// empty, foreign, corrupt, cut short, edited, of another format version or of different runs;
// requests with unknown variables or intervals outside the run. Never a crash.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "hsri3d/output/results_csv.h"
#include "hsri3d/output/results_json.h"
#include "hsri3d/output/summary_file.h"
#include "hsri3d/query/requests.h"
#include "prerequisite.h"
#include "run_command.h"
#include "sample_run.h"

namespace hsri3d {
namespace {

namespace fs = std::filesystem;
using testing::slurp;
using testing::spit;

std::string read_error(const fs::path& p) {
  try {
    read_results(p.string());
  } catch (const ResultsError& e) {
    return e.what();
  }
  return "";
}

struct Files {
  fs::path dir;
  fs::path csv, json, summary;
  explicit Files(const std::string& name) : dir(testing::scratch_dir(name)) {
    csv = dir / "run.csv";
    json = dir / "run.json";
    summary = dir / "run.summary";
    write_results((dir / "run").string(), testing::sample_run());
    write_summary_file(summary.string(), testing::sample_run());
  }
};

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(BadResults, MissingEmptyFolderForeignAndBinary) {
  Files f("bad_files");
  EXPECT_EQ(read_error(f.dir / "nothing"), "no results file '" + (f.dir / "nothing").string() +
                                               "' (nor '" + (f.dir / "nothing").string() +
                                               ".json', '" + (f.dir / "nothing").string() +
                                               ".csv')");
  EXPECT_EQ(read_error(f.dir), "'" + f.dir.string() + "' is a folder, not a results file");
  spit(f.dir / "empty.csv", "");
  EXPECT_EQ(read_error(f.dir / "empty.csv"),
            "'" + (f.dir / "empty.csv").string() + "' is empty: not a results file");
  spit(f.dir / "deck.txt", "V\nTEST DECK\nZ\n");
  EXPECT_TRUE(contains(read_error(f.dir / "deck.txt"),
                       "is not an hsri3d results file: expected the CSV or JSON that `hsri3d "
                       "run` writes, or a summary file (R card field 6 = 2 or 3); it begins 'V'"));
  spit(f.dir / "other.json", "{\"name\": \"package\"}\n");
  EXPECT_TRUE(
      contains(read_error(f.dir / "other.json"), "is JSON but not an hsri3d results summary"));
  spit(f.dir / "binary.bin", std::string("\x7f"
                                         "ELF\x02\x01\x01\0\0\0",
                                         10));
  EXPECT_TRUE(contains(read_error(f.dir / "binary.bin"), "it begins '?ELF"));
}

// The fingerprint is the standard FNV-1a; files of earlier builds, hashed from the standard's
// offset basis without its last digit, are still read (CSV and JSON alike), and an edited one is
// refused whichever basis its fingerprint has.
TEST(BadResults, FingerprintsOfTheStandardAndOfEarlierBuildsAreAccepted) {
  Files f("fingerprint_basis");
  const ResultsFile t = read_results(f.csv.string());
  const std::string rows = csv_rows(t);
  Fnv1a standard, earlier(Fnv1a::kEarlierBasis);
  standard.add(rows);
  earlier.add(rows);
  const std::string now = fmt::format("{:016x}", standard.value());
  const std::string before = fmt::format("{:016x}", earlier.value());
  ASSERT_NE(now, before);
  const std::string csv = slurp(f.csv), json = slurp(f.json);
  ASSERT_TRUE(contains(csv, "\"fingerprint\":\"" + now + "\""));  // what a run writes now
  auto with = [](std::string text, const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  spit(f.csv, with(csv, now, before));
  spit(f.json, with(json, now, before));
  EXPECT_EQ(read_error(f.csv), "");
  EXPECT_EQ(read_error(f.json), "");
  EXPECT_EQ(read_results(f.json.string()).rows, t.rows);
  std::string edited = with(csv, now, before);
  edited.replace(edited.find(",19.4,"), 6, ",19.5,");
  spit(f.csv, edited);
  EXPECT_TRUE(contains(read_error(f.csv), "its rows do not match the fingerprint on line 1"));
}

TEST(BadResults, CsvCutShortEditedOrMislabelled) {
  Files f("bad_csv");
  std::string text = slurp(f.csv);
  fs::remove(f.json);  // the CSV alone
  // Cut after its fourth line.
  size_t cut = 0;
  for (int i = 0; i < 4; ++i) cut = text.find('\n', cut) + 1;
  spit(f.csv, text.substr(0, cut));
  EXPECT_TRUE(contains(read_error(f.csv), "line 1 announces 5 rows but 2 follow"));
  // A row cut in the middle.
  spit(f.csv, text.substr(0, cut + 30));
  EXPECT_TRUE(contains(read_error(f.csv), "line 5 has "));
  // One value edited: 19.4 -> 19.5.
  std::string edited = text;
  edited.replace(edited.find(",19.4,"), 6, ",19.5,");
  spit(f.csv, edited);
  EXPECT_TRUE(contains(read_error(f.csv),
                       "its rows do not match the fingerprint on line 1 (the file was edited or "
                       "damaged)"));
  // A value that is not a number.
  std::string nan_text = text;
  nan_text.replace(nan_text.find(",19.4,"), 6, ",19.4x,");
  spit(f.csv, nan_text);
  EXPECT_TRUE(
      contains(read_error(f.csv), "line 3, column 4 (torso_x_disp [in]): '19.4x' is not a number"));
  // A column whose unit is wrong.
  std::string unit = text;
  unit.replace(unit.find("torso_x_accel [g]"), 17, "torso_x_accel [in/s^2]");
  spit(f.csv, unit);
  EXPECT_TRUE(
      contains(read_error(f.csv),
               "column 12 'torso_x_accel [in/s^2]' should be labelled 'torso_x_accel [g]'"));
  std::string unknown = text;
  unknown.replace(unknown.find("torso_x_accel [g]"), 17, "torso_jerk [g/s]");
  spit(f.csv, unknown);
  EXPECT_TRUE(contains(read_error(f.csv),
                       "column 12 'torso_jerk [g/s]' is not a channel of results format 1"));
  // The first line damaged.
  spit(f.csv, "# hsri3d-results-csv {\"format_version\":\n" + text.substr(text.find('\n') + 1));
  EXPECT_TRUE(contains(read_error(f.csv), "line 1 is corrupt"));
}

TEST(BadResults, WrongFormatVersionOfEachFile) {
  Files f("bad_version");
  std::string csv = slurp(f.csv);
  csv.replace(csv.find("\"format_version\":1"), 18, "\"format_version\":2");
  fs::path csv2 = f.dir / "v2.csv";
  spit(csv2, csv);
  EXPECT_EQ(read_error(csv2), "'" + csv2.string() +
                                  "' is results format version 2; this hsri3d (" HSRI3D_VERSION
                                  ") reads format version 1 only");
  auto j = nlohmann::json::parse(slurp(f.json));
  j["format_version"] = 7;
  spit(f.json, j.dump());
  EXPECT_TRUE(contains(read_error(f.json), "is results format version 7"));
  std::string s = slurp(f.summary);
  s.replace(s.find("\"format_version\":1"), 18, "\"format_version\":3");
  spit(f.summary, s);
  EXPECT_TRUE(contains(read_error(f.summary), "is summary format version 3"));
}

TEST(BadResults, APairFromDifferentRuns) {
  Files f("bad_pair");
  RunResult other = testing::sample_run();
  other.points.pop_back();
  write_results_csv(f.csv.string(), other);  // the JSON is the first run's
  const std::string e = read_error(f.json);
  EXPECT_TRUE(contains(e, "belong to different runs (their fingerprints differ)")) << e;
  EXPECT_EQ(read_error(f.csv), e);  // through the CSV as well: its JSON names it
  fs::remove(f.csv);
  EXPECT_TRUE(contains(read_error(f.json),
                       "names its time histories '" + f.csv.string() + "', which does not exist"));
}

TEST(BadResults, CorruptSummaryFile) {
  Files f("bad_summary");
  std::string s = slurp(f.summary);
  // A record in the middle broken (not the last line: not a run cut short).
  size_t second = s.find('\n') + 1;
  std::string broken =
      s.substr(0, second) + "{\"t\":0.0,\"v\":[1,2" + "\n" + s.substr(s.find('\n', second) + 1);
  spit(f.summary, broken);
  EXPECT_TRUE(contains(read_error(f.summary), "line 2 is not a JSON record"));
  // A record with too few values.
  std::string few = s.substr(0, second) + "{\"t\":0.0,\"v\":[1,2],\"c\":[]}\n";
  spit(f.summary, few);
  EXPECT_TRUE(contains(read_error(f.summary), "line 2 has 2 values; the header lists 122 columns"));
  // Something after the end record.
  spit(f.summary, s + "{\"t\":1.0}\n");
  EXPECT_TRUE(contains(read_error(f.summary), "follows the end record"));
}

std::string query_error(const std::function<void(const ResultsFile&)>& ask) {
  Files f("bad_requests");
  ResultsFile r = read_results(f.json.string());
  try {
    ask(r);
  } catch (const query::QueryError& e) {
    return e.what();
  }
  return "";
}

TEST(BadRequests, UnknownVariablesAndContacts) {
  using namespace query;
  EXPECT_EQ(query_error([](const ResultsFile& r) {
              general(r, {{3, 110}});
            }),
            "unknown variable: 110 is not a variable number: use 1-109 (report Tables 21-22), a "
            "contact code 1CCEEQ (e.g. 105043), injury channels 201-213 or kinetic energies "
            "301-306");
  EXPECT_EQ(query_error([](const ResultsFile& r) { general(r, {{301}}); }),
            "variable 301 (kinetic_translational_torso [in-lb]) is not in these results (kinetic "
            "energies are recorded only when the T card's field 6 asks for them)");
  EXPECT_EQ(query_error([](const ResultsFile& r) { general(r, {{107043}}); }),
            "variable 107043: contact 7 is not a contact surface of this run (it has 1, 2, 5; the "
            "list request shows them)");
  EXPECT_EQ(query_error([](const ResultsFile& r) { general(r, {{}}); }),
            "a general request lists one to five variables, not 0 (report 4.5.2)");
  EXPECT_EQ(query_error([](const ResultsFile& r) {
              general(r, {{1, 2, 3, 4, 5, 6}});
            }),
            "a general request lists one to five variables, not 6 (report 4.5.2)");
  EXPECT_EQ(query_error([](const ResultsFile& r) {
              ComplexRequest q;
              q.decision = 100043;
              complex(r, q);
            }),
            "unknown decision variable: contact code 100043 has contact number 00: digits 2-3 "
            "must name one contact (01-25); zero is not allowed in a code");
  EXPECT_EQ(query_error([](const ResultsFile& r) {
              ComplexRequest q;
              q.decision = 3;
              q.variables = {1, 2, 3, 4, 5};
              complex(r, q);
            }),
            "a complex request prints at most four variables, not 5 (report 4.5.4)");
  EXPECT_EQ(query_error([](const ResultsFile& r) { contact(r, {}); }),
            "the contact number and the ellipsoid number cannot both be 0 (report 4.5.3): give "
            "one of them");
  EXPECT_EQ(query_error([](const ResultsFile& r) {
              ContactRequest q;
              q.ellipsoid = 11;
              contact(r, q);
            }),
            "ellipsoid number 11 is outside 0-10 (0 means every ellipsoid)");
}

TEST(BadRequests, IntervalsOutsideTheRun) {
  using namespace query;
  EXPECT_EQ(query_error([](const ResultsFile& r) {
              general(r, {{3}, 0.1, 0.2});
            }),
            "the time interval 0.1 to 0.2 s lies outside the run, whose print times run from 0 to "
            "0.02 s");
  EXPECT_EQ(query_error([](const ResultsFile& r) {
              general(r, {{3}, 0.015, 0.005});
            }),
            "the time interval 0.015 to 0.005 s ends before it begins");
  EXPECT_EQ(query_error([](const ResultsFile& r) {
              general(r, {{3}, 500, 1000});
            }),
            "the time interval 500 to 1000 s lies outside the run, whose print times run from 0 "
            "to 0.02 s (times are read as seconds, never with the report's implied decimal "
            "point: type 0.1, not 10000)");
  EXPECT_EQ(query_error([](const ResultsFile& r) {
              general(r, {{3}, -1, -0.5});
            }),
            "the time interval -1 to -0.5 s lies outside the run, whose print times run from 0 to "
            "0.02 s");
  // Between two print times: not an error, no lines, a note.
  Files f("between");
  GeneralAnswer a = general(read_results(f.json.string()), {{3}, 0.006, 0.009});
  EXPECT_TRUE(a.times.empty());
  ASSERT_EQ(a.notes.size(), 1u);
  EXPECT_EQ(a.notes[0], "no print time lies in 0.006 to 0.009 s");
}

// The program itself: exit code 2 and the message on stderr. Runs when the hsri3d program has
// been built (the query test program links the query part only).
using test::run_program;

TEST(QueryProgram, AnswersAndRefusesWithExitCode2) {
  HSRI3D_REQUIRE(fs::exists(HSRI3D_BINARY), "the hsri3d program is not built");
  Files f("program");
  std::string out;
  EXPECT_EQ(run_program("query " + f.csv.string() + " --complex 105043 --gt 0 --show 3,11", out), 0)
      << out;
  EXPECT_TRUE(contains(out, "CROSSING AT 0.00833333 S")) << out;
  EXPECT_EQ(run_program("query " + f.csv.string() + " --general 3,11 --from 0 --to 0.01", out), 0);
  EXPECT_TRUE(contains(out, "       0.01            19.6                -2\n")) << out;
  EXPECT_EQ(
      run_program("query " + f.summary.string() + " --contact 2 --ellipsoid 0 --max-lines 1", out),
      0);
  EXPECT_TRUE(contains(out, " CONTACT 2 SEAT CUSHION - ELLIPSOID 3 KNEE\n")) << out;
  EXPECT_EQ(run_program("query " + f.csv.string() + " --general 110", out), 2);
  EXPECT_TRUE(contains(out, "hsri3d: unknown variable: 110 is not a variable number")) << out;
  EXPECT_EQ(run_program("query " + f.csv.string() + " --general 3 --from 1 --to 2", out), 2);
  EXPECT_TRUE(contains(out, "lies outside the run")) << out;
  EXPECT_EQ(run_program("query " + f.csv.string() + " --contact two", out), 2);
  EXPECT_TRUE(contains(out, "--contact two: expected a whole number")) << out;
  EXPECT_EQ(run_program("query " + (f.dir / "missing.csv").string() + " --list", out), 2);
  EXPECT_TRUE(contains(out, "no results file")) << out;
  spit(f.dir / "insts", "1\n1\n3\n0 0.005\n5\n");
  EXPECT_EQ(run_program(
                "query " + f.json.string() + " --instructions " + (f.dir / "insts").string(), out),
            0);
  EXPECT_TRUE(contains(out, "      0.005            19.5\n")) << out;
  spit(f.dir / "conversation", "6\n1\n1\n3\n0 0.005\n5\n");
  EXPECT_EQ(
      run_program("query " + f.json.string() + " < " + (f.dir / "conversation").string(), out), 0);
  EXPECT_TRUE(contains(out, "HOW MANY VARIABLES\n")) << out;
  EXPECT_TRUE(contains(out, "      0.005            19.5\n")) << out;
}

}  // namespace
}  // namespace hsri3d
