// The study report: its data (Sobol indices of a Saltelli design, correlations, links to the
// runs' own reports) and the page in headless Chromium (drawn, sortable, nothing fetched).
#include "hsri3d/study/study_report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "hsri3d/report/report.h"
#include "hsri3d/study/runner.h"
#include "hsri3d/study/study_file.h"
#include "prerequisite.h"
#include "run_command.h"
#include "study_files.h"

namespace fs = std::filesystem;
using namespace hsri3d;
using namespace hsri3d::study;

namespace {

// A Saltelli study of two parameters, 8 base points: 32 runs, made once for the tests.
const fs::path& saltelli_db() {
  static const fs::path db = [] {
    // One folder per test program: ctest runs the tests of this file in parallel processes.
    const fs::path dir = test::fresh_folder("study_report_" + std::to_string(getpid()));
    test::write_study(
        dir, test::sample_study("  k1: {path: contacts.seat_cushion.k1, range: [150, 350]}\n"
                                "  amp: {pulse_scale: amplitude, range: [0.8, 1.2]}\n",
                                "{type: saltelli, base_runs: 8}",
                                "  hic15: {criterion: HIC15}\n"
                                "  head_x: {channel: head_x_disp, of: max}\n",
                                "name: saltelli\n"));
    const PreparedStudy p = prepare_study(read_study_file((dir / "s.yaml").string()));
    RunnerOptions o;
    o.jobs = 2;
    run_study(p, (dir / "s.sqlite").string(), o);
    return dir / "s.sqlite";
  }();
  return db;
}

}  // namespace

TEST(StudyReport, DataHoldsRunsCorrelationsAndSobolIndices) {
  const Database db = Database::open(saltelli_db().string());
  const auto data = study_report_data(db, {3}, "s.runs");
  EXPECT_EQ(data["kind"], "study");
  ASSERT_EQ(data["runs"].size(), 32u);
  EXPECT_EQ(data["runs"][2]["report"], "s.runs/run-3.html");
  EXPECT_TRUE(data["runs"][0]["report"].is_null());
  ASSERT_EQ(data["pearson"].size(), 2u);     // responses
  ASSERT_EQ(data["pearson"][0].size(), 2u);  // parameters
  // The head goes further the larger the pulse: a strong positive correlation of head_x with amp.
  EXPECT_GT(data["spearman"][1][1].get<double>(), 0.8);
  ASSERT_TRUE(data["sobol"].is_array());
  const auto& s = data["sobol"][1];
  // Base points with a run stopped by a fatal error are left out.
  std::set<std::int64_t> broken;
  for (const auto& row : db.rows())
    if (!row.responses[1]) broken.insert(row.design_row);
  EXPECT_EQ(s["base_points"].get<std::size_t>(), 8 - broken.size());
  EXPECT_GE(s["base_points"].get<int>(), 5);
  // The pulse amplitude dominates the head's excursion (total index near 1, cushion small).
  EXPECT_GT(s["total"][1].get<double>(), 0.5);
  EXPECT_LT(s["total"][0].get<double>(), s["total"][1].get<double>());
}

TEST(StudyReport, ExtremeRunsAreTheLowestAndHighestOfEachResponse) {
  const Database db = Database::open(saltelli_db().string());
  const auto rows = db.rows();
  const auto runs = extreme_runs(db);
  for (std::size_t r = 0; r < 2; ++r) {
    std::int64_t lo = 0, hi = 0;
    double vlo = 1e300, vhi = -1e300;
    for (const auto& row : rows) {
      if (!row.responses[r]) continue;
      if (*row.responses[r] < vlo) vlo = *row.responses[r], lo = row.run;
      if (*row.responses[r] > vhi) vhi = *row.responses[r], hi = row.run;
    }
    EXPECT_NE(std::find(runs.begin(), runs.end(), lo), runs.end());
    EXPECT_NE(std::find(runs.begin(), runs.end(), hi), runs.end());
  }
  EXPECT_LE(runs.size(), 4u);
}

TEST(StudyReport, HeadlessChromiumDrawsASortableReport) {
  HSRI3D_REQUIRE(fs::exists("/usr/bin/chromium"), "Chromium is not installed (/usr/bin/chromium)");
  const fs::path web = fs::path(HSRI3D_SOURCE_DIR) / "web";
  HSRI3D_REQUIRE(fs::exists(web / "node_modules" / "playwright-core"),
                 "playwright-core is not installed: cd web && npm ci");
  HSRI3D_REQUIRE(fs::exists(report::default_bundle_path()),
                 "web bundle not built: cd web && npm ci && npm run build");
  const fs::path dir = fs::temp_directory_path() / "hsri3d_study_report_page";
  fs::remove_all(dir);
  fs::create_directories(dir / "profile");
  const fs::path html = dir / "study.html";
  StudyReportOptions o;
  o.run_reports = {2, 7};
  const auto written = write_study_report(Database::open(saltelli_db().string()), html.string(), o);
  EXPECT_EQ(written.run_reports, (std::vector<std::int64_t>{2, 7}));
  EXPECT_TRUE(written.note.empty());
  EXPECT_TRUE(fs::exists(dir / "study.runs" / "run-7.html"));
  EXPECT_GT(fs::file_size(dir / "study.runs" / "run-7.html"), 100000u);  // a whole run report
  EXPECT_FALSE(fs::exists(dir / "study.html.partial"));
  // Sort by column 4: hic15 (run, status, k1, amp, hic15, head_x).
  const fs::path shot = fs::current_path() / "study_report_screenshot.png";
  std::string out;
  test::run_command("node '" + std::string(HSRI3D_SOURCE_DIR) +
                        "/tests/report/chromium_check.mjs' '" + HSRI3D_SOURCE_DIR + "' '" +
                        html.string() + "' '" + shot.string() + "' '" + (dir / "profile").string() +
                        "' 4 2>&1",
                    out);
  const auto at = out.find("{\"consoleErrors\"");
  ASSERT_NE(at, std::string::npos) << out;
  nlohmann::json r;
  ASSERT_NO_THROW(r = nlohmann::json::parse(out.substr(at))) << out;
  ASSERT_TRUE(r["error"].is_null()) << r["error"];
  EXPECT_TRUE(r["consoleErrors"].empty()) << r["consoleErrors"].dump(1);
  EXPECT_TRUE(r["pageErrors"].empty()) << r["pageErrors"].dump(1);
  EXPECT_TRUE(r["requests"].empty()) << "network requests: " << r["requests"].dump(1);
  const auto& c = r["check"];
  std::size_t with_values = 0;  // points of the scatter charts: runs with a response, each
  for (const auto& row : Database::open(saltelli_db().string()).rows())
    for (const auto& v : row.responses) with_values += v ? 2 : 0;  // 2 parameters
  EXPECT_EQ(c["rows"], 32);
  EXPECT_EQ(c["scatters"], 4);  // 2 responses x 2 parameters
  EXPECT_EQ(c["svgCircles"].get<std::size_t>(), with_values);
  EXPECT_EQ(c["histograms"], 4);  // 2 responses and 2 parameters
  EXPECT_EQ(c["tornadoBars"], 4);
  EXPECT_EQ(c["correlationCells"], 8);
  EXPECT_EQ(c["sobolRows"], 4);  // S and ST of each response
  EXPECT_EQ(c["links"], 2);
  // The column sorted ascending, then descending.
  std::vector<double> up, down;
  // Empty cells (a stopped run) go last both ways.
  for (const auto& v : r["ascending"])
    if (!v.get<std::string>().empty()) up.push_back(std::stod(v.get<std::string>()));
  for (const auto& v : r["descending"])
    if (!v.get<std::string>().empty()) down.push_back(std::stod(v.get<std::string>()));
  ASSERT_GE(up.size(), 25u);
  ASSERT_EQ(up.size(), down.size());
  EXPECT_TRUE(std::is_sorted(up.begin(), up.end()));
  EXPECT_TRUE(std::is_sorted(down.rbegin(), down.rend()));
  EXPECT_LT(up.front(), up.back());
  EXPECT_GT(fs::file_size(shot), 10000u);
}

TEST(StudyReport, ABaseChangedSinceTheStudyLeavesTheRunReportsOut) {
  HSRI3D_REQUIRE(fs::exists(report::default_bundle_path()),
                 "web bundle not built: cd web && npm ci && npm run build");
  const fs::path dir = test::fresh_folder("study_report_base_" + std::to_string(getpid()));
  fs::copy_file(fs::path(HSRI3D_SOURCE_DIR) / "examples/a045.yaml", dir / "base.yaml");
  // The first anchor coordinate of a belt, a list item of the scenario.
  test::write_study(dir,
                    "hsri3d_study: 1\nbase: base.yaml\nparameters:\n"
                    "  x:\n    path: belts.left_shoulder.anchor[0]\n"
                    "design: {type: cases, cases: [{x: 0}, {x: 1}]}\n"
                    "responses:\n  hic15: {criterion: HIC15}\n");
  const PreparedStudy p = prepare_study(read_study_file((dir / "s.yaml").string()));
  EXPECT_DOUBLE_EQ(p.base->model_for({1.0}).belts[0].anchor_v.x(), 1.0);
  run_study(p, (dir / "s.sqlite").string(), {});
  std::ofstream(dir / "base.yaml", std::ios::app) << "# changed\n";
  const Database db = Database::open((dir / "s.sqlite").string());
  const auto written = write_study_report(db, (dir / "s.html").string(), {});
  EXPECT_TRUE(written.run_reports.empty());
  EXPECT_NE(written.note.find("the base has changed since the study ran"), std::string::npos)
      << written.note;
  EXPECT_TRUE(fs::exists(dir / "s.html"));
  StudyReportOptions asked;
  asked.run_reports = {1};
  EXPECT_THROW(write_study_report(db, (dir / "t.html").string(), asked), StudyError);
  EXPECT_FALSE(fs::exists(dir / "t.html"));
}
