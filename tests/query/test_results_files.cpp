// The results files (output/results_csv.h, results_json.h, summary_file.h): written from a run
// built by hand, read back to exactly the same table, with the metadata the query program needs.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "hsri3d/output/results_csv.h"
#include "hsri3d/output/results_json.h"
#include "hsri3d/output/summary_file.h"
#include "sample_run.h"

namespace hsri3d {
namespace {

namespace fs = std::filesystem;
using testing::sample_run;
using testing::scratch_dir;
using testing::slurp;

void expect_same_table(const ResultsFile& a, const ResultsFile& b) {
  ASSERT_EQ(a.channels.size(), b.channels.size());
  for (size_t j = 0; j < a.channels.size(); ++j)
    EXPECT_EQ(a.channels[j].column(), b.channels[j].column()) << "column " << j;
  EXPECT_EQ(a.times, b.times);
  EXPECT_EQ(a.rows, b.rows);
}

TEST(ResultsCsv, HeaderNamesEachColumnWithItsUnit) {
  auto dir = scratch_dir("csv_header");
  write_results_csv((dir / "run.csv").string(), sample_run());
  std::string text = slurp(dir / "run.csv");
  std::istringstream in(text);
  std::string l1, l2, l3;
  std::getline(in, l1);
  std::getline(in, l2);
  std::getline(in, l3);
  EXPECT_EQ(l1.rfind("# hsri3d-results-csv {", 0), 0u);
  auto head = nlohmann::json::parse(l1.substr(21));
  EXPECT_EQ(head["format_version"], 1);
  EXPECT_EQ(head["rows"], 5);
  EXPECT_EQ(head["columns"], 1 + 109 + 13 + 15);
  EXPECT_EQ(head["title"], "SAMPLE RUN FOR TALK3, \"QUOTED\"");
  EXPECT_EQ(l2.rfind("time [s],vehicle_x_disp [in],head_x_disp [in],torso_x_disp [in],", 0), 0u);
  EXPECT_NE(l2.find(",torso_x_accel [g],"), std::string::npos);
  EXPECT_NE(l2.find(",contact_5_ellipsoid_4_deflection_rate [in/s],"), std::string::npos);
  // Row of t = 0: time, vehicle x 0, head x 0, torso x 19.4, legs x 0, vehicle x velocity 536.1.
  EXPECT_EQ(l3.rfind("0,0,0,19.4,0,536.1,", 0), 0u);
  EXPECT_FALSE(fs::exists(dir / ("run.csv.tmp" + std::to_string(::getpid()))));
}

TEST(ResultsCsv, ReadsBackTheSameTable) {
  auto dir = scratch_dir("csv_roundtrip");
  RunResult run = sample_run();
  write_results_csv((dir / "run.csv").string(), run);
  ResultsFile back = read_results_csv((dir / "run.csv").string());
  ResultsFile t = tabulate(run);
  expect_same_table(t, back);
  EXPECT_EQ(back.title, run.model.title);
  EXPECT_FALSE(back.model_known);  // a CSV alone does not name the contacts
  EXPECT_EQ(back.rows[4][back.column(11)], -4.0);
  EXPECT_EQ(back.rows[2][back.column(105043)], 2.0);
}

TEST(ResultsJson, CarriesRunMetadataPeaksAndInjury) {
  auto dir = scratch_dir("json");
  RunResult run = sample_run();
  nlohmann::json injury = {{"severity_index", 123.5}, {"hic", nullptr}};
  write_results((dir / "run").string(), run, injury);
  ASSERT_TRUE(fs::exists(dir / "run.csv"));
  ASSERT_TRUE(fs::exists(dir / "run.json"));
  auto j = nlohmann::json::parse(slurp(dir / "run.json"));
  EXPECT_EQ(j["format"], "hsri3d-results-json");
  EXPECT_EQ(j["format_version"], 1);
  EXPECT_EQ(j["hsri3d_version"], HSRI3D_VERSION);
  EXPECT_EQ(j["deck"]["source"], "sample.deck");
  EXPECT_EQ(j["time_history"]["file"], "run.csv");
  EXPECT_EQ(j["run"]["completed"], false);
  EXPECT_EQ(j["run"]["stop_time_s"], 0.02);
  EXPECT_EQ(j["messages"].size(), 2u);
  EXPECT_EQ(j["messages"][1]["kind"], "fatal");
  EXPECT_EQ(j["injury"]["severity_index"], 123.5);
  EXPECT_EQ(j["controls"]["dt_print_s"], 0.005);
  // Peaks: torso x acceleration runs 0, -1, ..., -4 g; the peak is -4 g at 0.02 s.
  const auto& ch = j["channels"][10];
  EXPECT_EQ(ch["column"], "torso_x_accel [g]");
  EXPECT_EQ(ch["number"], 11);
  EXPECT_EQ(ch["unit"], "g");
  EXPECT_EQ(ch["peak"], -4.0);
  EXPECT_EQ(ch["peak_time_s"], 0.02);
  EXPECT_EQ(ch["max"], 0.0);
  EXPECT_EQ(ch["max_time_s"], 0.0);
  // The report's example channel: rate of 5 against 4, max 6 in/s at 0.015 s.
  bool seen = false;
  for (const auto& c : j["channels"])
    if (c["number"] == 105043) {
      seen = true;
      EXPECT_EQ(c["max"], 6.0);
      EXPECT_EQ(c["max_time_s"], 0.015);
      EXPECT_EQ(c["min"], -4.0);
      EXPECT_EQ(c["min_time_s"], 0.005);
    }
  EXPECT_TRUE(seen);
}

TEST(ResultsJson, ReadResultsFromEitherFileOfThePair) {
  auto dir = scratch_dir("pair");
  RunResult run = sample_run();
  write_results((dir / "run.csv").string(), run, {{"severity_index", 1.0}});
  for (const char* name : {"run.csv", "run.json", "run"}) {
    ResultsFile r = read_results((dir / name).string());
    expect_same_table(tabulate(run), r);
    EXPECT_TRUE(r.model_known) << name;
    ASSERT_EQ(r.contacts.size(), 3u);
    EXPECT_EQ(r.contacts[2].number, 5);
    EXPECT_EQ(r.contacts[2].name, "DOOR");
    ASSERT_EQ(r.ellipsoids.size(), 3u);
    EXPECT_EQ(r.ellipsoids[1].name, "KNEE");
    EXPECT_EQ(r.ellipsoids[1].segment, "LEGS");
    EXPECT_FALSE(r.completed);
    EXPECT_EQ(r.stop_reason, "FATAL ERROR, MAXIMUM NUMBER OF INTERVAL SUBDIVISION EXCEEDED.");
    EXPECT_EQ(r.injury["severity_index"], 1.0);
    ASSERT_EQ(r.messages.size(), 2u);
    EXPECT_EQ(r.messages[0].text, "TABLE NO. 1 LAST TIME SEGMENT EXTENDED TO TMAX.");
  }
}

TEST(SummaryFile, WholeFileReadsBackTheSameTable) {
  auto dir = scratch_dir("summary");
  RunResult run = sample_run();
  write_summary_file((dir / "run.summary").string(), run, {{"severity_index", 2.0}});
  ResultsFile r = read_results((dir / "run.summary").string());
  expect_same_table(tabulate(run), r);
  EXPECT_TRUE(r.model_known);
  EXPECT_EQ(r.contacts.size(), 3u);
  EXPECT_EQ(r.stop_time, 0.02);
  EXPECT_FALSE(r.completed);
  EXPECT_EQ(r.injury["severity_index"], 2.0);
  EXPECT_EQ(r.messages.size(), 2u);
}

TEST(SummaryFile, WrittenAsTheRunGoesAndRenamedAtTheEnd) {
  auto dir = scratch_dir("summary_stream");
  RunResult run = sample_run();
  std::string path = (dir / "run.summary").string();
  {
    SummaryFileWriter w(path, run.model);
    for (const auto& p : run.points) w.record(p);
    EXPECT_TRUE(fs::exists(w.partial_path()));
    EXPECT_FALSE(fs::exists(path));
    w.finish(run);
  }
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".partial"));
  expect_same_table(tabulate(run), read_summary_file(path));
}

TEST(SummaryFile, ARunThatDiesKeepsWhatItHad) {
  auto dir = scratch_dir("summary_cut");
  RunResult run = sample_run();
  std::string path = (dir / "run.summary").string();
  {
    SummaryFileWriter w(path, run.model);
    for (int i = 0; i < 3; ++i) w.record(run.points[i]);
  }  // no finish(): the run died
  EXPECT_FALSE(fs::exists(path));
  ResultsFile r = read_results(path + ".partial");
  ASSERT_EQ(r.times.size(), 3u);
  EXPECT_EQ(r.times.back(), 0.01);
  EXPECT_FALSE(r.completed);
  EXPECT_NE(r.stop_reason.find("no end record"), std::string::npos);
  EXPECT_NE(r.stop_reason.find("0.01 s"), std::string::npos);
  // Only the interactions seen so far: knee-cushion and 5-4.
  EXPECT_EQ(r.channels.size(), 109u + 13u + 10u);

  // A last record cut in the middle of its line is dropped, and said so.
  std::string text = slurp(path + ".partial");
  testing::spit(path + ".partial", text.substr(0, text.size() - 20));
  ResultsFile c = read_results(path + ".partial");
  EXPECT_EQ(c.times.size(), 2u);
  EXPECT_NE(c.stop_reason.find("cut short"), std::string::npos);
}

// A number where an integer is due (a deck, contact or ellipsoid number) that is a float, or an
// integer beyond int's range, makes the file corrupt, named with its line; it is never converted
// unchecked (1e300 to int is undefined behaviour: the summary-file fuzzer's finding).
TEST(ResultsFiles, AnIntegerFieldOutsideIntsRangeIsCorrupt) {
  auto dir = scratch_dir("integer_fields");
  const std::string summary =
      slurp(std::string(HSRI3D_SOURCE_DIR) + "/tests/fixtures/results/a045_short.summary");
  auto replaced = [](std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  };
  auto expect_corrupt = [&](const std::string& name, const std::string& text,
                            const std::string& where) {
    testing::spit(dir / name, text);
    try {
      read_results((dir / name).string());
      ADD_FAILURE() << name << " was read";
    } catch (const ResultsError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(where), std::string::npos) << what;
      EXPECT_NE(what.find("an integer"), std::string::npos) << what;
    }
  };
  expect_corrupt("key.summary", replaced(summary, "\"c\":[[3,1,", "\"c\":[[1e300,1,"),
                 "line 2 is corrupt");
  expect_corrupt("big.summary", replaced(summary, "\"c\":[[3,1,", "\"c\":[[3,4294967297,"),
                 "line 2 is corrupt");
  expect_corrupt("deck.summary", replaced(summary, "\"number\":1}", "\"number\":-1e300}"),
                 "not a readable hsri3d summary file");
  // The same field of the JSON summary of a results pair.
  const RunResult run = sample_run();
  write_results((dir / "run").string(), run);
  std::string json = slurp(dir / "run.json");
  const auto deck = json.find("\"number\": 1");
  ASSERT_NE(deck, std::string::npos);
  testing::spit(dir / "run.json", json.replace(deck, 11, "\"number\": 1e300"));
  try {
    read_results((dir / "run.json").string());
    ADD_FAILURE() << "run.json was read";
  } catch (const ResultsError& e) {
    EXPECT_NE(std::string(e.what()).find("an integer"), std::string::npos) << e.what();
  }
}

TEST(ResultsFiles, ValuesOfARunThatRanAwayRoundTrip) {
  // NaN and infinities (a run that ran away) are nan/inf in the CSV, strings in JSON lines.
  auto dir = scratch_dir("nonfinite");
  RunResult run = sample_run();
  run.points[4].segments[0].position_v.x() = std::numeric_limits<double>::quiet_NaN();
  run.points[4].belts[0].force = std::numeric_limits<double>::infinity();
  write_results((dir / "run").string(), run);
  write_summary_file((dir / "run.summary").string(), run);
  for (const char* name : {"run.json", "run.summary"}) {
    ResultsFile r = read_results((dir / name).string());
    EXPECT_TRUE(std::isnan(r.rows[4][r.column(3)])) << name;
    EXPECT_EQ(r.rows[4][r.column(73)], std::numeric_limits<double>::infinity()) << name;
    EXPECT_EQ(r.rows[3][r.column(3)], 19.7);
  }
  // Peaks skip what is not a number: torso x displacement peaks at 19.7 in at 0.015 s.
  auto j = nlohmann::json::parse(slurp(dir / "run.json"));
  EXPECT_EQ(j["channels"][2]["max"], 19.7);
  EXPECT_EQ(j["channels"][2]["max_time_s"], 0.015);
}

TEST(ResultsFiles, AFailedWriteLeavesTheOldFile) {
  auto dir = scratch_dir("atomic");
  std::string path = (dir / "run.csv").string();
  write_results_csv(path, sample_run());
  std::string before = slurp(path);
  // The temporary file cannot be created where a folder of its name stands.
  fs::create_directory(path + ".tmp" + std::to_string(::getpid()));
  RunResult other = sample_run();
  other.points.pop_back();
  EXPECT_THROW(write_results_csv(path, other), ResultsError);
  EXPECT_EQ(slurp(path), before);
}

}  // namespace
}  // namespace hsri3d
