// The HTML report: one self-contained file with the data, the bundle and no network fetch; and
// (when Chromium is installed) a headless browser that opens it, finds no console errors, sees
// the charts and the 3D view drawn, and saves a screenshot.
#include "hsri3d/report/report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>

#include "picture/test_runs.h"
#include "prerequisite.h"
#include "run_command.h"

namespace hsri3d::report {
namespace {

namespace fs = std::filesystem;

nlohmann::json sample_injury() {
  return {{"severity_index", {{"value", 412.5}, {"unit", "g^2.5 s"}}},
          {"checks",
           {{{"quantity", "HEAD RESULTANT ACCELERATION"}, {"peak", 38.25}, {"unit", "G"}},
            {{"quantity", "CHEST FORCE"}, {"peak", 1234.5}, {"unit", "LB"}}}}};
}

bool bundle_built() { return fs::exists(default_bundle_path()); }

TEST(Report, MissingBundleNamesTheBuildCommand) {
  ReportOptions o;
  o.bundle_path = testing::TempDir() + "/no-such-bundle.js";
  try {
    report_html(test::hand_run(), nullptr, o);
    FAIL() << "no error";
  } catch (const ReportError& e) {
    EXPECT_NE(std::string(e.what()).find("cd web && npm ci && npm run build"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("no-such-bundle.js"), std::string::npos);
  }
}

TEST(Report, DataOfTheMotionAndCharts) {
  const RunResult run = test::hand_run();
  const auto data = report_data(run, {});
  const auto& m = data["motion"];
  ASSERT_EQ(m["times"].size(), 11u);
  ASSERT_EQ(m["guy"][0].size(), 30u);
  EXPECT_EQ(m["lines"].size(), 20u);
  // GUY point 6 (hip) of frame 2 = torso c.g. + rho3 k1 (2.3.9).
  const auto& torso = run.points[2].segments[0];
  const Vec3 hip = torso.position + 8.375 * Vec3(euler_matrix(torso.angles).row(2));
  EXPECT_NEAR(m["guy"][2][5][0].get<double>(), hip.x(), 1e-9);
  EXPECT_NEAR(m["guy"][2][5][2].get<double>(), hip.z(), 1e-9);
  EXPECT_EQ(m["ellipsoids"].size(), 4u);
  EXPECT_EQ(m["surfaces"].size(), 2u);
  EXPECT_EQ(m["belts"].size(), 3u);
  EXPECT_EQ(m["belts"][0]["frames"].size(), 11u);
  bool torso_chart = false;
  for (const auto& c : data["charts"])
    if (c["id"] == "torso-in") {
      torso_chart = true;
      EXPECT_EQ(c["unit"], "in");
      EXPECT_NEAR(c["series"][0]["v"][2].get<double>(), torso.position_v.x(), 1e-9);
    }
  EXPECT_TRUE(torso_chart);
}

TEST(Report, SelfContainedHtml) {
  HSRI3D_REQUIRE(bundle_built(), "web bundle not built: cd web && npm ci && npm run build");
  const RunResult run = test::hand_run();
  ReportOptions o;
  o.reference_dir = HSRI3D_REFERENCE_DIR;
  const std::string html = report_html(run, sample_injury(), o);
  // The data and the bundle are in the page.
  EXPECT_NE(html.find("<script type=\"application/json\" id=\"hsri3d-data\">"), std::string::npos);
  EXPECT_NE(html.find("\"torso-in\""), std::string::npos);
  EXPECT_NE(html.find("HAND-BUILT TEST RUN A-045 GEOMETRY"), std::string::npos);
  EXPECT_NE(html.find("reference-torso-linear-x-disp"), std::string::npos);
  const std::string bundle = load_web_bundle();
  EXPECT_NE(html.find(bundle.substr(0, 200)), std::string::npos);
  EXPECT_GT(html.size(), bundle.size());
  // The injury tables.
  EXPECT_NE(html.find("HEAD RESULTANT ACCELERATION"), std::string::npos);
  EXPECT_NE(html.find("1234.5"), std::string::npos);
  // Nothing that fetches: no external src/href, no CSS url(http...), no script with src.
  EXPECT_FALSE(std::regex_search(
      html, std::regex(R"((src|href)\s*=\s*["']?\s*(https?:)?//)", std::regex::icase)));
  EXPECT_FALSE(std::regex_search(html, std::regex(R"(url\(\s*["']?https?:)", std::regex::icase)));
  EXPECT_FALSE(std::regex_search(html, std::regex(R"(<script[^>]*\bsrc=)", std::regex::icase)));
  EXPECT_FALSE(std::regex_search(html, std::regex(R"(fetch\(\s*["'`]https?:)")));
  EXPECT_NE(html.find("default-src 'none'"), std::string::npos);  // and the browser enforces it
  // The only http(s):// text is the XHTML namespace name inside three.js (not a fetch).
  std::string rest = html;
  for (size_t i = rest.find("http://www.w3.org/1999/xhtml"); i != std::string::npos;
       i = rest.find("http://www.w3.org/1999/xhtml"))
    rest.erase(i, 28);
  EXPECT_EQ(rest.find("http://"), std::string::npos);
  EXPECT_EQ(rest.find("https://"), std::string::npos);
}

// Ratings of two pairs as correlation_to_json(..., curves = true) writes them
// (correlation/correlate.h; tests/correlation checks that layout).
nlohmann::json sample_correlation() {
  nlohmann::json channels = nlohmann::json::array();
  for (int k = 0; k < 2; ++k) {
    nlohmann::json t = nlohmann::json::array(), ours = nlohmann::json::array(),
                   test = nlohmann::json::array();
    for (int i = 0; i <= 100; ++i) {
      t.push_back(0.001 * i);
      ours.push_back(std::sin(0.03 * i) * (k + 1));
      test.push_back(std::sin(0.03 * i - 0.05) * (k + 1) * 1.1);
    }
    channels.push_back(
        {{"ours",
          {{"code", k ? "11CHST000000ACX0" : "11HEAD000000ACX0"},
           {"name", k ? "Chest X" : "Head X"}}},
         {"test", {{"code", k ? "11CHST000000ACXC" : "11HEAD000000ACXA"}, {"name", "sled test"}}},
         {"unit", "m/(s*s)"},
         {"corridor", 0.9},
         {"phase", 0.95},
         {"magnitude", 0.85},
         {"slope", 0.8},
         {"rating", 0.88},
         {"grade", "good"},
         {"time_shift_s", 0.0017},
         {"curves", {{"ours", {{"t", t}, {"x", ours}}}, {"test", {{"t", t}, {"x", test}}}}}});
  }
  return {{"standard", "ISO/TS 18571"}, {"test", "sled-test-12"}, {"channels", channels},
          {"mean_rating", 0.88},        {"min_rating", 0.88},     {"mean_grade", "good"}};
}

TEST(Report, TestOverlaysAndTheRatingsTable) {
  ReportOptions o;
  o.correlation = sample_correlation();
  const nlohmann::json data = report_data(test::hand_run(), o);
  int overlays = 0;
  for (const auto& c : data["charts"])
    if (c["group"] == "Test comparison (ISO/TS 18571)") {
      ++overlays;
      ASSERT_EQ(c["series"].size(), 2u);
      EXPECT_FALSE(c["series"][0]["reference"].get<bool>());
      EXPECT_TRUE(c["series"][1]["reference"].get<bool>());  // the test: dashed
      EXPECT_EQ(c["series"][1]["v"].size(), 101u);
      EXPECT_EQ(c["unit"], "m/(s*s)");
    }
  EXPECT_EQ(overlays, 2);
  HSRI3D_REQUIRE(bundle_built(), "web bundle not built: cd web && npm ci && npm run build");
  const std::string html = report_html(test::hand_run(), sample_injury(), o);
  EXPECT_NE(html.find("<table id=\"ratings\">"), std::string::npos);
  EXPECT_NE(html.find("<td>0.880</td><td>good</td><td>1.7</td>"), std::string::npos);
  EXPECT_NE(html.find("Mean rating 0.880 (good)"), std::string::npos);
}

TEST(Report, HeadlessChromiumDrawsChartsAndTheMotion) {
  HSRI3D_REQUIRE(fs::exists("/usr/bin/chromium"),
                 "Chromium is not installed (/usr/bin/chromium; Debian: apt-get install "
                 "chromium): the browser test is skipped");
  const fs::path web = fs::path(HSRI3D_SOURCE_DIR) / "web";
  HSRI3D_REQUIRE(fs::exists(web / "node_modules" / "playwright-core"),
                 "playwright-core is not installed: cd web && npm ci");
  HSRI3D_REQUIRE(bundle_built(), "web bundle not built: cd web && npm ci && npm run build");
  const fs::path dir = fs::path(testing::TempDir()) / "chromium-report";
  fs::remove_all(dir);
  fs::create_directories(dir / "profile");
  const fs::path html = dir / "report.html";
  ReportOptions o;
  o.reference_dir = HSRI3D_REFERENCE_DIR;
  o.correlation = sample_correlation();
  write_report(html.string(), test::hand_run(), sample_injury(), o);
  const fs::path shot = fs::current_path() / "report_screenshot.png";
  const std::string cmd = "node '" + std::string(HSRI3D_SOURCE_DIR) +
                          "/tests/report/chromium_check.mjs' '" + HSRI3D_SOURCE_DIR + "' '" +
                          html.string() + "' '" + shot.string() + "' '" +
                          (dir / "profile").string() + "' 2>&1";
  std::string out;
  test::run_command(cmd, out);
  const auto line = out.substr(out.rfind('{', out.find("\"consoleErrors\"")));
  nlohmann::json r;
  ASSERT_NO_THROW(r = nlohmann::json::parse(line)) << out;
  ASSERT_TRUE(r["error"].is_null()) << r["error"];
  EXPECT_TRUE(r["consoleErrors"].empty()) << r["consoleErrors"].dump(1);
  EXPECT_TRUE(r["pageErrors"].empty()) << r["pageErrors"].dump(1);
  EXPECT_TRUE(r["requests"].empty()) << "network requests: " << r["requests"].dump(1);
  const auto& c = r["check"];
  ASSERT_TRUE(c.is_object()) << out;
  const int charts = c["charts"];
  EXPECT_GT(charts, 20);  // every channel group, the reference comparison, the test overlays
  EXPECT_EQ(c["chartsDrawn"], charts);
  EXPECT_EQ(c["testCharts"], 2);   // one chart per rated pair, drawn (chartsDrawn above)
  EXPECT_EQ(c["ratingsRows"], 2);  // and one row of the ratings table per pair
  EXPECT_GT(c["viewPixels"].get<int>(), 500);  // the 3D view is not blank
  EXPECT_EQ(c["frames"], 11);
  EXPECT_TRUE(fs::exists(shot));
  EXPECT_GT(fs::file_size(shot), 10000u);
  std::printf("screenshot: %s\n", shot.string().c_str());
}

}  // namespace
}  // namespace hsri3d::report
