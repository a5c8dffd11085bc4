// The programs: hsri3d export mme (a data set read back equal to the run to the digits written)
// and hsri3d correlate (the sample run against examples/a045-test, made from the report's Tables
// 11-14; exit codes 2 and 4).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hsri3d/deck/deck.h"
#include "hsri3d/output/results_csv.h"
#include "hsri3d/output/results_json.h"
#include "hsri3d/simulation/simulate.h"
#include "hsri3d/testdata/export_channels.h"
#include "hsri3d/testdata/test_data.h"
#include "prerequisite.h"
#include "run_command.h"

using namespace hsri3d;
namespace fs = std::filesystem;

namespace {

const std::string kDeck = std::string(HSRI3D_SOURCE_DIR) + "/examples/a045.deck";
const std::string kTest = std::string(HSRI3D_SOURCE_DIR) + "/examples/a045-test";

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("hsri3d_correlate_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

}  // namespace

TEST(ExportProgram, DataSetReadsBackEqualToTheRunToTheDigitsWritten) {
  const fs::path dir = scratch("export") / "a045";
  std::string out;
  ASSERT_EQ(test::run_program("export mme '" + kDeck + "' -o '" + dir.string() + "'", out), 0)
      << out;
  EXPECT_NE(out.find("channels at 10000 Hz (2001 samples each), unfiltered"), std::string::npos)
      << out;
  const testdata::TestData back = testdata::read_mme(dir.string());
  EXPECT_EQ(back.info.at("Test number"), "a045");
  // The same channels computed here from the run.
  const RunResult run = simulate(read_deck_file(kDeck).decks.at(0));
  const auto ours = testdata::export_channels(tabulate(run), &run, {});
  ASSERT_EQ(back.channels.size(), ours.size());
  for (std::size_t i = 0; i < ours.size(); ++i) {
    const auto& a = ours[i];
    const auto& b = back.channels[i];
    ASSERT_EQ(b.code, a.code);
    ASSERT_EQ(b.series.size(), a.series.size()) << a.code;
    double worst = 0.0;
    for (std::size_t k = 0; k < a.series.size(); ++k)
      worst = std::max(worst, std::abs(b.series.x[k] - a.series.x[k]) /
                                  std::max(std::abs(a.series.x[k]), 1e-300));
    EXPECT_LE(worst, 5e-9) << a.code;  // 9 significant digits
  }
  // Filtered: the codes carry the filter class.
  ASSERT_EQ(test::run_program(
                "export mme '" + kDeck + "' -o '" + dir.string() + "' --filter --rate 20000", out),
            0)
      << out;
  const testdata::TestData f = testdata::read_mme(dir.string());
  EXPECT_NE(f.find_code("11HEAD000000ACXA"), nullptr);
  EXPECT_NE(f.find_code("11SEBELE00B6FO0D"), nullptr);
  EXPECT_EQ(f.find_code("11HEAD000000ACXA")->series.size(), 4001u);
  EXPECT_EQ(f.find_code("11HEAD000000ACXA")->cfc, 1000);
}

TEST(ExportProgram, BadArgumentsExitTwo) {
  std::string out;
  EXPECT_EQ(test::run_program("export mme '" + kDeck + "' -o /tmp/x --position 12", out), 2);
  EXPECT_NE(out.find("--position 12"), std::string::npos) << out;
  const fs::path dir = scratch("notaset");
  std::ofstream(dir / "keep.txt") << "mine";
  EXPECT_EQ(test::run_program("export mme '" + kDeck + "' -o '" + dir.string() + "'", out), 2);
  EXPECT_NE(out.find("not an ISO-MME data set"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(dir / "keep.txt"));
}

TEST(CorrelateProgram, SampleRunAgainstTheReportsTables) {
  const fs::path dir = scratch("sample");
  const std::string json = (dir / "ratings.json").string();
  std::string out;
  ASSERT_EQ(
      test::run_program("correlate '" + kDeck + "' '" + kTest + "' --json '" + json + "'", out), 0)
      << out;
  EXPECT_NE(out.find("9 channel(s)"), std::string::npos) << out;
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["standard"], "ISO/TS 18571");
  ASSERT_EQ(j["channels"].size(), 9u);
  // The run agrees with the printed tables (95 % of values within a printed digit): every pair
  // rates good or better, most excellent. Figures of this build: mean 0.977, lowest 0.881 (torso
  // Z acceleration, whose printed values are small and noisy).
  EXPECT_NEAR(j["mean_rating"].get<double>(), 0.977, 0.01);
  EXPECT_GT(j["min_rating"].get<double>(), 0.8);
  for (const auto& c : j["channels"]) {
    EXPECT_GT(c["rating"].get<double>(), 0.8) << c["ours"]["code"];
    const double r = 0.4 * c["corridor"].get<double>() + 0.2 * c["phase"].get<double>() +
                     0.2 * c["magnitude"].get<double>() + 0.2 * c["slope"].get<double>();
    EXPECT_NEAR(c["rating"].get<double>(), r, 1e-12);
  }
  // A gate above the lowest rating: exit 4.
  EXPECT_EQ(test::run_program("correlate '" + kDeck + "' '" + kTest + "' --min-rating 0.95", out),
            4)
      << out;
  EXPECT_NE(out.find("below --min-rating 0.950"), std::string::npos) << out;
  EXPECT_EQ(test::run_program("correlate '" + kDeck + "' '" + kTest + "' --min-rating 0.8", out), 0)
      << out;
}

TEST(CorrelateProgram, ResultsFileAndMappingFile) {
  const fs::path dir = scratch("results");
  std::string out;
  ASSERT_EQ(test::run_program("run '" + kDeck + "' -o '" + dir.string() + "'", out), 0) << out;
  std::ofstream(dir / "pairs.map") << "# ours = test\n11FEMRUP0000MOY0 = Hip pitch moment (elastic "
                                      "+ stop), Table 13\n\nKnee contact force (K-card knee "
                                      "ellipsoid) = 11KNEE000000FO00\n";
  ASSERT_EQ(test::run_program("correlate '" + (dir / "a045.json").string() + "' '" + kTest +
                                  "' --map '" + (dir / "pairs.map").string() + "'",
                              out),
            0)
      << out;
  EXPECT_NE(out.find("2 channel(s)"), std::string::npos) << out;
  // From the print step only the results file has: still excellent for the hip moment.
  EXPECT_NE(out.find("11FEMRUP0000MOY0"), std::string::npos) << out;
  // --summary: the ratings go into the JSON summary, which still reads back with its CSV.
  ASSERT_EQ(test::run_program(
                "correlate '" + (dir / "a045.json").string() + "' '" + kTest + "' --summary", out),
            0)
      << out;
  const ResultsFile back = read_results((dir / "a045.json").string());
  ASSERT_TRUE(back.correlation.is_object());
  EXPECT_EQ(back.correlation["channels"].size(), 9u);
  EXPECT_TRUE(back.injury.contains("checks"));  // the rest of the summary kept
  EXPECT_EQ(test::run_program("correlate '" + kDeck + "' '" + kTest + "' --summary", out), 2);
  std::ofstream(dir / "bad.map") << "11FEMRUP0000MOY0 = 11FEMRUP0000MOY0\nno equals sign here\n";
  EXPECT_EQ(test::run_program("correlate '" + (dir / "a045.json").string() + "' '" + kTest +
                                  "' --map '" + (dir / "bad.map").string() + "'",
                              out),
            2);
  EXPECT_NE(out.find("bad.map:2:"), std::string::npos) << out;
  std::ofstream(dir / "unknown.map") << "11FEMRUP0000MOY0 = 99XXXX000000MOY0\n";
  EXPECT_EQ(test::run_program("correlate '" + (dir / "a045.json").string() + "' '" + kTest +
                                  "' --map '" + (dir / "unknown.map").string() + "'",
                              out),
            2);
  EXPECT_NE(out.find("mapping line 1: test channel \"99XXXX000000MOY0\""), std::string::npos)
      << out;
}

TEST(CorrelateProgram, TheRunAgainstItsOwnExport) {
  // Every channel of the export pairs with itself by code; the quiet ones (lateral accelerations
  // of this frontal run, zero throughout) cannot be rated and are skipped, the others rate 1.
  const fs::path dir = scratch("self") / "a045";
  std::string out;
  ASSERT_EQ(test::run_program("export mme '" + kDeck + "' -o '" + dir.string() + "'", out), 0)
      << out;
  const std::string json = (dir.parent_path() / "self.json").string();
  ASSERT_EQ(test::run_program("correlate '" + kDeck + "' '" + dir.string() + "' --json '" + json +
                                  "' --min-rating 0.999",
                              out),
            0)
      << out;
  EXPECT_NE(out.find("not rated: default mapping (\"Vehicle acceleration Y\""), std::string::npos)
      << out;
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  EXPECT_GT(j["channels"].size(), 15u);
  EXPECT_EQ(j["channels"].size() + j["skipped"].size(), 36u);
  EXPECT_NEAR(j["min_rating"].get<double>(), 1.0, 1e-6);  // 9 digits written
}

TEST(CorrelateProgram, BadDataSetExitsTwoNamingTheFile) {
  const fs::path dir = scratch("badset") / "a045-test";
  fs::copy(kTest, dir, fs::copy_options::recursive);
  fs::remove(dir / "Channel" / "a045-test.005");
  std::string out;
  EXPECT_EQ(test::run_program("correlate '" + kDeck + "' '" + dir.string() + "'", out), 2);
  EXPECT_NE(out.find("a045-test.chn:7: channel 5 is listed but its file"), std::string::npos)
      << out;
  EXPECT_EQ(test::run_program("correlate '" + kDeck + "' /no/such/set", out), 2);
}

TEST(ReportProgram, TestCurvesOverlaidWithTheirRatings) {
  HSRI3D_REQUIRE(fs::exists(std::string(HSRI3D_SOURCE_DIR) + "/web/dist/report.bundle.js"),
                 "web bundle not built: cd web && npm ci && npm run build");
  const fs::path dir = scratch("report");
  const std::string html = (dir / "a045.html").string();
  std::string out;
  ASSERT_EQ(
      test::run_program("report '" + kDeck + "' -o '" + html + "' --test '" + kTest + "'", out), 0)
      << out;
  std::ifstream in(html);
  std::stringstream s;
  s << in.rdbuf();
  const std::string page = s.str();
  EXPECT_NE(page.find("<table id=\"ratings\">"), std::string::npos);
  EXPECT_NE(page.find("Mean rating 0.97"), std::string::npos);
  EXPECT_NE(page.find("\"group\":\"Test comparison (ISO/TS 18571)\""), std::string::npos);
  // correlate -o writes the same page.
  const std::string html2 = (dir / "b.html").string();
  ASSERT_EQ(test::run_program("correlate '" + kDeck + "' '" + kTest + "' -o '" + html2 + "'", out),
            0)
      << out;
  EXPECT_TRUE(fs::exists(html2));
  EXPECT_EQ(test::run_program("report '" + kDeck + "' -o '" + html + "' --test /no/such", out), 2);
}
