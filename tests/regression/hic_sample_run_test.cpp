// HIC15 and HIC36 of the sample run's head resultant (every established step, and the print
// points): the pruned search of injury::hic against the exhaustive one it replaced
// (tests/injury/hic_reference.h), the same maximum to 1e-12 relative at the same window.
#include <gtest/gtest.h>

#include "hsri3d/deck/deck.h"
#include "hsri3d/injury/criteria.h"
#include "hsri3d/simulation/simulate.h"
#include "injury/hic_reference.h"

namespace hsri3d {
namespace {

TEST(HicOfTheSampleRun, AgreesWithTheExhaustiveSearch) {
  const Model m =
      read_deck_file(std::string(HSRI3D_SOURCE_DIR) + "/examples/a045.deck").decks.at(0);
  const RunResult run = simulate(m);
  injury::Series steps, points;
  for (const StepSample& s : run.steps) {
    steps.t.push_back(s.time);
    steps.x.push_back(s.head_acceleration_b.norm() / kStandardGravity);
  }
  for (const PrintPoint& p : run.points) {
    points.t.push_back(p.time);
    points.x.push_back(p.segments[1].acceleration.norm() / kStandardGravity);
  }
  ASSERT_GT(steps.size(), 400u);
  for (const injury::Series* s : {&steps, &points}) {
    for (double L : {0.015, 0.036}) {
      const injury::HicResult now = injury::hic(*s, L);
      const injury::HicResult ref = injury::reference::hic(*s, L);
      EXPECT_GT(ref.value, 10.0);
      EXPECT_NEAR(now.value, ref.value, 1e-12 * ref.value) << "L " << L;
      EXPECT_NEAR(now.t1, ref.t1, 1e-12);
      EXPECT_NEAR(now.t2, ref.t2, 1e-12);
    }
  }
}

}  // namespace
}  // namespace hsri3d
