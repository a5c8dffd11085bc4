// The report's sample run (test A-045, Tables 9-15) end to end: the deck as rebuilt in
// examples/a045.deck, the report's integrators, and the printed tables of
// data/reference/a045 (scan slips excluded, slips.csv).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "hsri3d/deck/deck.h"
#include "hsri3d/output/reference_comparison.h"
#include "hsri3d/output/reference_tables.h"
#include "hsri3d/simulation/simulate.h"

namespace hsri3d {
namespace {

const std::string kDeck = std::string(HSRI3D_SOURCE_DIR) + "/examples/a045.deck";

Model sample_model() { return read_deck_file(kDeck).decks.at(0); }

const RunResult& sample_run() {
  static const RunResult r = simulate(sample_model());
  return r;
}

double g_units(double in_per_s2) { return in_per_s2 / kStandardGravity; }
double deg(double rad) { return rad / kDegree; }

const InteractionState* interaction(const PrintPoint& p, int e, int c) {
  for (const auto& i : p.interactions)
    if (i.ellipsoid == e && i.contact == c) return &i;
  return nullptr;
}

TEST(SampleRun, CompletesTheWholeRun) {
  const RunResult& r = sample_run();
  EXPECT_TRUE(r.completed) << r.stop_reason;
  ASSERT_EQ(r.points.size(), 41u);
  EXPECT_NEAR(r.points.back().time, 0.2, 1e-12);
  EXPECT_GT(r.steps.size(), 400u);  // 0.2 s at 0.0005 s and finer
}

TEST(SampleRun, FirstRowOfTables9And11) {
  // Table 9: initial positions; Table 11: torso accelerations at t = 0, to the printed digits.
  const PrintPoint& p = sample_run().points.front();
  const auto& head = p.segments[1];
  const auto& legs = p.segments[2];
  EXPECT_NEAR(head.position_v.x(), 17.02, 0.005);
  EXPECT_NEAR(head.position_v.z(), 1.40, 0.005);
  EXPECT_NEAR(legs.position_v.x(), 33.93, 0.005);
  EXPECT_NEAR(legs.position_v.z(), 24.44, 0.005);
  EXPECT_NEAR(p.hip_position_v.x(), 22.26, 0.005);
  EXPECT_NEAR(p.hip_position_v.z(), 25.87, 0.005);
  const auto& t = p.segments[0];
  EXPECT_NEAR(g_units(t.acceleration.x()), -0.2154, 0.00005);
  EXPECT_NEAR(g_units(t.acceleration.y()), -0.3771e-3, 0.00005e-3);
  EXPECT_NEAR(g_units(t.acceleration.z()), 0.5063, 0.00005);
  EXPECT_NEAR(deg(t.angle_accelerations[1]), 86.88, 0.005);
  EXPECT_NEAR(deg(t.angle_accelerations[2]), 1.210, 0.0005);
}

TEST(SampleRun, FirstRowOfTable14) {
  // hip at seat cushion 38 lb at 0.15 in, impact (11.0, 14.8); knee at seat cushion 147 lb at
  // 1.02 in, (11.0, 26.6); knee at the left pan edge: 0.24 lb (prints 0.) at 18.00 in, (1.7, -2.0)
  const PrintPoint& p = sample_run().points.front();
  const InteractionState* hip = interaction(p, 2, 2);
  ASSERT_NE(hip, nullptr);
  EXPECT_NEAR(hip->force, 38.0, 0.5);
  EXPECT_NEAR(hip->deflection, 0.15, 0.005);
  EXPECT_NEAR(hip->impact_x, 11.0, 0.05);
  EXPECT_NEAR(hip->impact_y, 14.8, 0.05);
  const InteractionState* knee = interaction(p, 3, 2);
  ASSERT_NE(knee, nullptr);
  EXPECT_NEAR(knee->force, 147.0, 0.5);
  EXPECT_NEAR(knee->deflection, 1.02, 0.005);
  EXPECT_NEAR(knee->effectiveness, 0.565, 0.005);
  EXPECT_NEAR(knee->impact_y, 26.6, 0.05);
  const InteractionState* edge = interaction(p, 3, 3);
  ASSERT_NE(edge, nullptr);
  EXPECT_NEAR(edge->force, 0.24, 0.005);
  EXPECT_NEAR(edge->deflection, 18.00, 0.005);
  EXPECT_NEAR(edge->impact_x, 1.7, 0.05);
  EXPECT_NEAR(edge->impact_y, -2.0, 0.05);
}

TEST(SampleRun, KineticEnergiesOfTable15) {
  // 1/2 m v^2 at 536.1 in/s: torso 33626, head 5863, legs 18681 in lb (Table 15, page 1).
  const PrintPoint& p = sample_run().points.front();
  EXPECT_NEAR(p.energy.translational[0], 33626.0, 0.5);
  EXPECT_NEAR(p.energy.translational[1], 5863.0, 0.5);
  EXPECT_NEAR(p.energy.translational[2], 18681.0, 0.5);
  EXPECT_EQ(p.energy.rotational[0] + p.energy.rotational[1] + p.energy.rotational[2], 0.0);
}

TEST(SampleRun, PeaksOfThePrintedRun) {
  // NOTES.md: torso x acceleration -29.24 g at 0.085 s; torso pitch acceleration -45880 deg/s^2
  // and neck stop moment 12251 in lb at 0.065 s; lap belt 1307.5 lb at 0.065 s; hip at cushion
  // 835 lb at 0.085 s; knee at cushion 390 lb at 0.125 s.
  const auto& pts = sample_run().points;
  auto at = [&](double t) -> const PrintPoint& { return *point_at(sample_run(), t); };
  EXPECT_NEAR(g_units(at(0.085).segments[0].acceleration.x()), -29.24, 0.01);
  EXPECT_NEAR(deg(at(0.065).segments[0].angle_accelerations[1]), -45880.0, 50.0);
  EXPECT_NEAR(at(0.065).joints[0].stop_moment[1], 12251.1, 5.0);
  EXPECT_NEAR(at(0.065).belts[2].force, 1307.5, 0.5);
  EXPECT_NEAR(interaction(at(0.085), 2, 2)->force, 835.0, 1.0);
  EXPECT_NEAR(interaction(at(0.125), 3, 2)->force, 390.0, 1.0);
  EXPECT_EQ(pts.size(), 41u);
}

TEST(SampleRun, AgreementWithTheReportsTables) {
  // Every column of the reference CSVs (slips excluded). An independent model written from the
  // report reached 91% within one unit of the last printed digit and 98% within five.
  const Agreement a = compare_with_reference(sample_run(), HSRI3D_REFERENCE_DIR);
  const std::string table = agreement_markdown(a);
  std::printf("%s", table.c_str());
  // The agreement table the README shows is this one.
  std::ofstream(std::string(HSRI3D_BINARY_DIR) + "/a045_agreement.md") << table;
  // NOTES.md: 4140 printed values compared, the 124 values of slips.csv excluded.
  EXPECT_EQ(a.values, 4140);
  EXPECT_EQ(a.slips, 124);
  EXPECT_GE(a.share_within_one(), 0.85);
  EXPECT_GE(a.share_within_five(), 0.95);
}

// Today's agreement of every column with the report's table (build/hsri3d compare; December
// 2026): compared values, how many within one and within five units of the last printed digit,
// and the worst difference in those units. A whole wrong column cannot hide in the totals: each
// column must keep its counts (one value of margin) and its worst difference (25% + 1 unit).
// After an intended change, HSRI3D_PRINT_COLUMN_FLOORS=1 prints this table anew.
struct ColumnFloor {
  const char* table;
  const char* column;
  int values, within_one, within_five;
  double worst_units;
};
const ColumnFloor kColumnFloors[] = {
#include "a045_column_floors.inc"
};

TEST(SampleRun, EveryColumnKeepsItsAgreement) {
  const Agreement a = compare_with_reference(sample_run(), HSRI3D_REFERENCE_DIR);
  if (std::getenv("HSRI3D_PRINT_COLUMN_FLOORS"))
    for (const auto& c : a.columns)
      std::printf("    {\"%s\", \"%s\", %d, %d, %d, %.1f},\n", c.table.c_str(), c.column.c_str(),
                  c.values, c.within_one, c.within_five, c.worst_units);
  ASSERT_EQ(a.columns.size(), std::size(kColumnFloors));
  for (std::size_t i = 0; i < a.columns.size(); ++i) {
    const ColumnAgreement& c = a.columns[i];
    const ColumnFloor& f = kColumnFloors[i];
    const std::string name = c.table + " " + c.column;
    ASSERT_EQ(name, std::string(f.table) + " " + f.column);
    EXPECT_EQ(c.values, f.values) << name;
    EXPECT_GE(c.within_one, f.within_one - 1) << name;
    EXPECT_GE(c.within_five, f.within_five - 1) << name;
    EXPECT_LE(c.worst_units, 1.25 * f.worst_units + 1.0) << name;
  }
}

TEST(SampleRun, AllStarterAndPredictorCorrectorCombinationsAgree) {
  // R card fields 3 (starter 0, 1, 2) and 4 (Adams-Moulton 0, Milne-Hamming 1): each combination
  // runs the deck. The convergence parameter of the deck (0.005 on the weighted velocity
  // correction of each step) leaves each method its own local error at dt <= 0.0005 s; after
  // the neck-stop impacts these differences grow most in the head angles. Measured: positions
  // within 0.02 in, angles within 0.25 degrees of the Ralston / Milne-Hamming run (Adams-Moulton
  // the farthest); the bounds are twice that. Each combination still matches the report's
  // tables as required.
  const RunResult& ref = sample_run();
  for (int starter = 0; starter <= 2; ++starter) {
    for (int pc = 0; pc <= 1; ++pc) {
      Model m = sample_model();
      m.controls.starter = starter;
      m.controls.predictor_corrector = pc;
      const RunResult r = simulate(m);
      ASSERT_TRUE(r.completed) << starter << pc << r.stop_reason;
      ASSERT_EQ(r.points.size(), ref.points.size());
      double dx = 0.0, da = 0.0;
      for (size_t i = 0; i < r.points.size(); ++i)
        for (int s = 0; s < 3; ++s) {
          dx = std::max(dx,
                        (r.points[i].segments[s].position_v - ref.points[i].segments[s].position_v)
                            .cwiseAbs()
                            .maxCoeff());
          da = std::max(da, deg((r.points[i].segments[s].angles - ref.points[i].segments[s].angles)
                                    .cwiseAbs()
                                    .maxCoeff()));
        }
      EXPECT_LT(dx, 0.05) << "starter " << starter << " predictor-corrector " << pc;
      EXPECT_LT(da, 0.5) << "starter " << starter << " predictor-corrector " << pc;
      const Agreement a = compare_with_reference(r, HSRI3D_REFERENCE_DIR);
      EXPECT_GE(a.share_within_one(), 0.85) << starter << pc;
      EXPECT_GE(a.share_within_five(), 0.95) << starter << pc;
    }
  }
}

}  // namespace
}  // namespace hsri3d

namespace hsri3d {
namespace {

TEST(SampleRun, AFatalErrorKeepsWhatWasEstablished) {
  // Only one halving allowed and an extrapolation limit no step can meet once the crash pulse
  // bends the accelerations: the run stops with the report's message (Table 19) and keeps the
  // print points established before.
  Model m = sample_model();
  m.controls.max_subdivisions = 1;
  m.controls.extrapolation_change_limit = 1e-9;
  const RunResult r = simulate(m);
  EXPECT_FALSE(r.completed);
  EXPECT_NE(r.stop_reason.find("MAXIMUM NUMBER OF INTERVAL SUBDIVISION EXCEEDED"),
            std::string::npos)
      << r.stop_reason;
  ASSERT_FALSE(r.messages.empty());
  EXPECT_EQ(r.messages.back().kind, RunMessage::Kind::Fatal);
  ASSERT_FALSE(r.points.empty());
  EXPECT_LT(r.points.back().time, 0.2);
  EXPECT_LE(r.points.back().time, r.stop_time + 1e-12);
  // what was kept is the same as the complete run up to there
  const PrintPoint& same = *point_at(sample_run(), r.points.front().time);
  EXPECT_EQ(r.points.front().segments[0].position.x(), same.segments[0].position.x());
}

}  // namespace
}  // namespace hsri3d
