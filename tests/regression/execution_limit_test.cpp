// The S card's execution time limit (field 4, minutes of processor time; Table 19's "RUN TIME
// LIMIT EXCEED"): the run stops at the first step past it and keeps what it had. The processor
// clock is read only once the wall clock says the limit may have been reached (run.cpp), so a
// limit below the run's own cost must still stop it, and one above must not.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "hsri3d/deck/deck.h"
#include "hsri3d/simulation/run.h"
#include "hsri3d/simulation/simulate.h"

namespace hsri3d {
namespace {

Model sample(double limit_min) {
  Model m = read_deck_file(std::string(HSRI3D_SOURCE_DIR) + "/examples/a045.deck").decks.at(0);
  m.controls.execution_time_limit_min = limit_min;
  return m;
}

TEST(ExecutionLimit, ALimitBelowTheRunsCostStopsItWithTable19sMessage) {
  const double limit_ms = 1.0;  // the sample run needs several ms of processor time
  const RunResult r = simulate(sample(limit_ms / 60000.0));
  ASSERT_FALSE(r.completed);
  ASSERT_FALSE(r.messages.empty());
  const RunMessage& last = r.messages.back();
  EXPECT_EQ(last.kind, RunMessage::Kind::Fatal);
  EXPECT_EQ(r.stop_reason, last.text);
  // "AT TIME = t RUN TIME LIMIT EXCEED used limit", the times in ms
  double t = 0, used = 0, limit = 0;
  ASSERT_EQ(std::sscanf(last.text.c_str(), "AT TIME = %lf RUN TIME LIMIT EXCEED %lf %lf", &t, &used,
                        &limit),
            3)
      << last.text;
  EXPECT_NEAR(t, last.time, 5.1e-5);  // printed to 4 decimals: half a unit, and its rounding
  EXPECT_EQ(limit, 1.0);
  EXPECT_GE(used, limit);
  EXPECT_GT(last.time, 0.0);
  EXPECT_LT(last.time, 0.2);
  // what it established before is kept (in the starter's phase, the points the starter has
  // established ahead of the integrator's time too)
  EXPECT_FALSE(r.steps.empty());
  EXPECT_FALSE(r.points.empty());
}

TEST(ExecutionLimit, ALimitAboveTheRunsCostLetsItFinish) {
  const RunResult r = simulate(sample(10.0));  // the sample deck's own: 10 min
  EXPECT_TRUE(r.completed);
  EXPECT_TRUE(r.stop_reason.empty()) << r.stop_reason;
}

TEST(ExecutionLimit, TheTimeOfEarlierAdvancesCounts) {
  // Advanced in pieces, the run's processor time adds up across the pieces: with a limit below
  // the whole run's cost, the run stops in a later piece if not in the first.
  hsri3d::Run run(sample(0.5 / 60000.0));
  bool going = true;
  for (double until = 0.01; going && until <= 0.2 + 1e-9; until += 0.01) going = run.advance(until);
  EXPECT_FALSE(going);
  EXPECT_FALSE(run.result().completed);
  EXPECT_NE(run.result().stop_reason.find("RUN TIME LIMIT EXCEED"), std::string::npos);
}

}  // namespace
}  // namespace hsri3d
