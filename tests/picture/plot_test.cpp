// Time-history charts (report Figures 20-39): every channel group of a hand-built run, files of
// the right size, the reference CSV reader and overlay.
#include "hsri3d/picture/plot.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "picture/test_runs.h"

namespace hsri3d::picture {
namespace {

const Chart* find(const std::vector<Chart>& charts, const std::string& id) {
  for (const auto& c : charts)
    if (c.id == id) return &c;
  return nullptr;
}

TEST(Plots, EveryChannelGroupHasACharts) {
  const RunResult run = test::hand_run();
  const auto charts = run_charts(run);
  std::set<std::string> groups;
  for (const auto& c : charts) groups.insert(c.group);
  for (const char* g :
       {"Vehicle", "Torso", "Head", "Legs", "Belt Load", "Belt Angles", "Joint Elast.",
        "Joint Stop", "Euler Angle", "Hip Position", "Contact", "Injury"})
    EXPECT_TRUE(groups.count(g)) << g;
  // Torso displacement (in): X, Y, Z relative to the vehicle, as Table 11 prints them.
  const Chart* torso = find(charts, "torso-in");
  ASSERT_NE(torso, nullptr);
  ASSERT_EQ(torso->series.size(), 3u);
  EXPECT_EQ(torso->run_title, run.model.title);
  EXPECT_NEAR(torso->series[0].v[2], run.points[2].segments[0].position_v.x(), 1e-9);
  // Belt loads in lb: the hand run's left lap belt carries 20000 t (b + 1) = 600 lb at 0.01 s.
  const Chart* belts = find(charts, "belt-load-lb");
  ASSERT_NE(belts, nullptr);
  ASSERT_EQ(belts->series.size(), 4u);
  EXPECT_NEAR(belts->series[2].v[2], 600.0, 1e-9);
  // The contact force chart carries the one interaction (ellipsoid 2 on contact 2).
  const Chart* force = find(charts, "contact-lb-force");
  ASSERT_NE(force, nullptr);
  ASSERT_EQ(force->series.size(), 1u);
  EXPECT_NEAR(force->series[0].v[10], 400.0 + 8000.0 * 0.05, 1e-6);
}

unsigned be32(const std::string& b, int o) {
  auto u = [&](int i) { return static_cast<unsigned>(static_cast<unsigned char>(b[o + i])); };
  return (u(0) << 24) | (u(1) << 16) | (u(2) << 8) | u(3);
}

TEST(Plots, FilesAreWrittenAtTheirSize) {
  const RunResult run = test::hand_run();
  const auto charts = run_charts(run);
  const std::string dir = testing::TempDir() + "/plots";
  std::filesystem::create_directories(dir);
  for (const auto& c : charts) {
    write_chart_png(dir + "/" + c.id + ".png", c, 640, 360);
    write_chart_svg(dir + "/" + c.id + ".svg", c, 640, 360);
  }
  std::ifstream png(dir + "/torso-in.png", std::ios::binary);
  std::string b((std::istreambuf_iterator<char>(png)), {});
  ASSERT_GT(b.size(), 2000u);  // axes, ticks, three curves and a legend
  EXPECT_EQ(b.substr(1, 3), "PNG");
  EXPECT_EQ(be32(b, 16), 640u);
  EXPECT_EQ(be32(b, 20), 360u);
  std::ifstream svg(dir + "/torso-in.svg");
  std::string s((std::istreambuf_iterator<char>(svg)), {});
  EXPECT_NE(s.find("width=\"640\""), std::string::npos);
  EXPECT_NE(s.find("height=\"360\""), std::string::npos);
  EXPECT_THROW(write_chart_png(dir + "/no/such/dir/x.png", charts[0]), PlotError);
}

TEST(Plots, NiceTicks) {
  EXPECT_EQ(nice_ticks(0.0, 0.2, 6), (std::vector<double>{0, 0.05, 0.1, 0.15, 0.2}));
  // 51 / 5 = 10.2 per interval rounds up to 20.
  EXPECT_EQ(nice_ticks(-13.0, 38.0, 6), (std::vector<double>{-20, 0, 20, 40}));
  // 51 / 10 = 5.1 rounds up to 10.
  EXPECT_EQ(nice_ticks(-13.0, 38.0, 11), (std::vector<double>{-20, -10, 0, 10, 20, 30, 40}));
  const auto flat = nice_ticks(5.0, 5.0, 6);  // a constant channel still gets an axis
  EXPECT_LT(flat.front(), 5.0);
  EXPECT_GT(flat.back(), 5.0);
}

TEST(Plots, ReferenceCsvOfTheReport) {
  const std::string dir = HSRI3D_REFERENCE_DIR;
  const CsvTable t = read_reference_csv(dir + "/torso_linear.csv");
  ASSERT_EQ(t.header.front(), "time");
  ASSERT_EQ(t.rows.size(), 41u);  // 0 to 0.2 s by 0.005 s
  EXPECT_DOUBLE_EQ(t.rows[0][t.column("x_accel_g")], -0.2154);
  EXPECT_DOUBLE_EQ(t.rows[0][t.column("x_vel")], 536.10);
  const CsvTable c = read_reference_csv(dir + "/contacts.csv");
  EXPECT_DOUBLE_EQ(c.rows[0][c.column("hip_cushion_force")], 38.0);  // "38."
  const auto charts = reference_charts(test::hand_run(), dir);
  const Chart* x = find(charts, "reference-torso-linear-x-disp");
  ASSERT_NE(x, nullptr);
  ASSERT_EQ(x->series.size(), 2u);
  EXPECT_TRUE(x->series[1].reference);
  EXPECT_DOUBLE_EQ(x->series[1].v[0], 19.40);
  EXPECT_EQ(x->unit, "in");  // the column's printed unit labels the axis
  const Chart* lap = find(charts, "reference-belt-loads-left-lap");
  ASSERT_NE(lap, nullptr);
  EXPECT_EQ(lap->unit, "lb");

  const std::string bad = testing::TempDir() + "/bad.csv";
  std::ofstream(bad) << "time,x\n0.0,1.0\n0.005,abc\n";
  try {
    read_reference_csv(bad);
    FAIL() << "no error";
  } catch (const PlotError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3, column 2 (x): 'abc' is not a number"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace hsri3d::picture
