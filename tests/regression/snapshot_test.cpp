// The run's State as a value (simulation/state.h, run.h): a Run copied at an established point
// and continued gives the same results as the run it was copied from, bit for bit, whether the
// copy is taken at a print time (0.1 s), between print times, or while the starter's points are
// still being handed out; and copies do not share what changes.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hsri3d/deck/deck.h"
#include "hsri3d/simulation/run.h"
#include "hsri3d/simulation/simulate.h"

namespace hsri3d {
namespace {

Model deck(const std::string& path) {
  return read_deck_file(std::string(HSRI3D_SOURCE_DIR) + "/" + path).decks.at(0);
}

void expect_same_vector(const Vec3& a, const Vec3& b, const std::string& what) {
  for (int i = 0; i < 3; ++i) EXPECT_EQ(a[i], b[i]) << what << "[" << i << "]";
}

// Bit-identical: every recorded number compared with ==.
void expect_same(const RunResult& a, const RunResult& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (size_t i = 0; i < a.points.size(); ++i) {
    const PrintPoint &p = a.points[i], &q = b.points[i];
    const std::string at = "print point " + std::to_string(p.time);
    EXPECT_EQ(p.time, q.time) << at;
    for (int s = 0; s < kSegments; ++s) {
      expect_same_vector(p.segments[s].position, q.segments[s].position, at + " position");
      expect_same_vector(p.segments[s].acceleration, q.segments[s].acceleration,
                         at + " acceleration");
      expect_same_vector(p.segments[s].angles, q.segments[s].angles, at + " angles");
    }
    for (int n = 0; n < kBeltSegments; ++n) EXPECT_EQ(p.belts[n].force, q.belts[n].force) << at;
    for (int j = 0; j < 2; ++j)
      expect_same_vector(p.joints[j].stop_moment, q.joints[j].stop_moment, at + " stop moment");
    ASSERT_EQ(p.interactions.size(), q.interactions.size()) << at;
    for (size_t k = 0; k < p.interactions.size(); ++k) {
      EXPECT_EQ(p.interactions[k].force, q.interactions[k].force) << at;
      EXPECT_EQ(p.interactions[k].deflection, q.interactions[k].deflection) << at;
    }
  }
  for (size_t i = 0; i < a.steps.size(); ++i) {
    const StepSample &s = a.steps[i], &t = b.steps[i];
    EXPECT_EQ(s.time, t.time) << "step " << i;
    expect_same_vector(s.head_acceleration, t.head_acceleration, "step head acceleration");
    EXPECT_EQ(s.chest_force, t.chest_force) << "step " << i;
    for (int n = 0; n < kBeltSegments; ++n) EXPECT_EQ(s.belt_force[n], t.belt_force[n]);
  }
  ASSERT_EQ(a.messages.size(), b.messages.size());
  for (size_t i = 0; i < a.messages.size(); ++i) EXPECT_EQ(a.messages[i].text, b.messages[i].text);
  EXPECT_EQ(a.completed, b.completed);
  EXPECT_EQ(a.stop_time, b.stop_time);
  EXPECT_EQ(a.stop_reason, b.stop_reason);
  EXPECT_EQ(a.statistics.steps, b.statistics.steps);
  EXPECT_EQ(a.statistics.evaluations, b.statistics.evaluations);
  EXPECT_EQ(a.statistics.halvings, b.statistics.halvings);
  EXPECT_EQ(a.statistics.doublings, b.statistics.doublings);
  EXPECT_EQ(a.statistics.steps_at_level, b.statistics.steps_at_level);
}

class Snapshot : public ::testing::TestWithParam<double> {};

TEST_P(Snapshot, ResumedFromACopyGivesTheSameResultsAsOneRun) {
  const Model m = deck("examples/a045.deck");
  const RunResult whole = simulate(m);
  ASSERT_TRUE(whole.completed);
  ASSERT_GT(whole.points.size(), 40u);

  hsri3d::Run run(m);
  ASSERT_TRUE(run.advance(GetParam()));
  EXPECT_NEAR(run.time(), GetParam(), 6e-4);  // within one step of dt_max
  const hsri3d::Run snapshot = run;           // the State and what was recorded so far
  hsri3d::Run resumed = snapshot;
  EXPECT_FALSE(resumed.finish());
  EXPECT_TRUE(resumed.ended());
  expect_same(whole, resumed.result());
  // The original goes on as if no copy had been taken, and the snapshot is unchanged by both.
  run.finish();
  expect_same(whole, run.result());
  EXPECT_EQ(snapshot.time(), snapshot.result().stop_time);
  EXPECT_FALSE(snapshot.ended());
  EXPECT_LT(snapshot.result().points.size(), whole.points.size());
}

// 0.1 s: a print time in the middle of the crash (head against the neck stop, belts loaded);
// 0.0123 s: between print times; 0.0003 s: the starter's points not yet all handed out.
INSTANTIATE_TEST_SUITE_P(At, Snapshot, ::testing::Values(0.1, 0.0123, 0.0003));

TEST(Snapshot, TheStateAtTheCopyHoldsTheLoadDeflectionMemory) {
  // At 0.1 s the sample run's belts and contacts have permanent set: a State without it would
  // not resume the same (the test above); here the memory is shown to be there.
  const Model m = deck("examples/a045.deck");
  hsri3d::Run run(m);
  run.advance(0.1);
  const State& s = run.state();
  bool any_set = false;
  for (const auto& b : s.occupant.memory.belts) any_set = any_set || b.permanent_set > 0.0;
  for (const auto& i : s.occupant.memory.interactions)
    any_set = any_set || i.law.permanent_set > 0.0;
  EXPECT_TRUE(any_set);
  EXPECT_GE(s.integration.history.size(), 4);
  EXPECT_NEAR(s.integration.history[0].t, 0.1, 1e-12);
  EXPECT_EQ(s.integration.pending, 0);
}

TEST(Snapshot, AdvancingInManySmallPiecesGivesTheSameResults) {
  const Model m = deck("examples/a045.deck");
  const RunResult whole = simulate(m);
  hsri3d::Run run(m);
  for (double t = 0.0; run.advance(t); t += 0.0071) {
  }
  expect_same(whole, run.result());
}

TEST(Snapshot, ARunStoppedByAFatalErrorStaysStopped) {
  Model m = deck("examples/a045.deck");
  m.controls.max_subdivisions = 0;
  m.controls.velocity_convergence = 1e-12;  // no step can converge without halving
  hsri3d::Run run(m);
  EXPECT_FALSE(run.finish());
  EXPECT_TRUE(run.ended());
  EXPECT_FALSE(run.result().completed);
  EXPECT_NE(run.result().stop_reason.find("MAXIMUM NUMBER OF INTERVAL SUBDIVISION"),
            std::string::npos)
      << run.result().stop_reason;
  const size_t messages = run.result().messages.size();
  hsri3d::Run copy = run;
  EXPECT_FALSE(copy.advance(0.2));
  EXPECT_EQ(copy.result().messages.size(), messages);
}

}  // namespace
}  // namespace hsri3d
