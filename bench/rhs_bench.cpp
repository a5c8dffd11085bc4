// One right-hand side (the accelerations, ACCEL) of the sample deck at a mid-crash state:
// t = 0.065 s, reached by the run's own integration (so the load-deflection memories are those
// of the run), the head against the neck stop and every ellipsoid-contact pair tested.
#include <benchmark/benchmark.h>

#include "hsri3d/integration/integrator.h"
#include "hsri3d/simulation/occupant_system.h"
#include "sample_run.h"

namespace hsri3d::bench {
namespace {

// `establishing`: false for a trial evaluation (the predictor's and the corrections' but the
// last: about two of every three), true for one the integrator establishes, which also writes
// the load-deflection memory to commit and, t = 0.065 s being a print time, the interaction
// records (EvaluationPurpose::Printed).
void right_hand_side(benchmark::State& state, bool establishing) {
  const Model& m = sample_model();
  const ThreeSegmentOccupant occupant(m);
  State run_state = State::initial(occupant);
  OccupantSystem dynamics(occupant, run_state.occupant);
  Integrator integrator(dynamics,
                        IntegratorSettings::from_controls(m.controls, m.effective_time_epsilon()),
                        run_state.integration);
  integrator.start(0.0, occupant.initial_z(), occupant.initial_zd());
  const double t = 0.065, eps = m.effective_time_epsilon();
  while (integrator.time() < t - eps) integrator.step();
  const VecX z = integrator.z(), zd = integrator.zd();
  VecX zdd(z.size());
  for (auto _ : state) {
    dynamics.accelerations(t, z, zd, zdd, establishing);
    benchmark::DoNotOptimize(zdd.data());
    benchmark::ClobberMemory();
  }
  // What was measured, from an established point at this state (a trial lists no interactions).
  dynamics.accelerations(t, z, zd, zdd, true);
  const Evaluation& established = dynamics.last_evaluation();
  state.counters["touching"] = double(established.contacts.interactions.size());
  state.counters["neck_stop_moment"] = established.joints[0].stop_moment.norm();
}
void BM_RightHandSide(benchmark::State& state) { right_hand_side(state, false); }
void BM_RightHandSideEstablishing(benchmark::State& state) { right_hand_side(state, true); }
BENCHMARK(BM_RightHandSide)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RightHandSideEstablishing)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace hsri3d::bench
