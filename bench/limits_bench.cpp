// The report's limits at their edge (tests/fixtures/decks/report_limits.deck: 10 ellipsoids x 25
// contact surfaces = 250 pairs, 300 contact time points, 2 s): the run's cost against simulated
// time (0.25, 0.5, 1, 2 s) and against the number of tested pairs at 0.2 s (the sample's 36, the
// limit's 250). Linear growth shows as cost per simulated second and cost per pair-evaluation
// (counters) that stay flat. Run:
//   build/hsri3d_bench --benchmark_filter=Limits --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include "hsri3d/deck/deck.h"
#include "hsri3d/simulation/simulate.h"

namespace {

const std::string kSource = HSRI3D_SOURCE_DIR;

hsri3d::Model limits_model() {
  return hsri3d::read_deck_file(kSource + "/tests/fixtures/decks/report_limits.deck").decks.at(0);
}

int tested_pairs(const hsri3d::Model& m) {
  int e = 0, c = 0;
  for (int i = 1; i <= 10; ++i) e += m.ellipsoid(i) != nullptr;
  for (int i = 1; i <= 25; ++i) c += m.contact(i) != nullptr;
  return e * c;
}

void run(benchmark::State& state, const hsri3d::Model& m) {
  long evaluations = 0;
  for (auto _ : state) {
    const hsri3d::RunResult r = hsri3d::simulate(m);
    evaluations = r.statistics.evaluations;
    benchmark::DoNotOptimize(r.points.back().time);
  }
  state.counters["evaluations"] = static_cast<double>(evaluations);
  state.counters["pairs"] = tested_pairs(m);
  state.counters["s_per_simulated_s"] =
      benchmark::Counter(m.switches.t_max, benchmark::Counter::kIsIterationInvariantRate |
                                               benchmark::Counter::kInvert);
  state.counters["s_per_pair_evaluation"] = benchmark::Counter(
      static_cast<double>(evaluations) * tested_pairs(m),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Simulated time: the limit deck run to 0.25, 0.5, 1 and 2 s (state.range(0) in ms).
void BM_LimitsAgainstTime(benchmark::State& state) {
  hsri3d::Model m = limits_model();
  m.switches.t_max = static_cast<double>(state.range(0)) / 1000.0;
  run(state, m);
}
BENCHMARK(BM_LimitsAgainstTime)
    ->Arg(250)
    ->Arg(500)
    ->Arg(1000)
    ->Arg(2000)
    ->Unit(benchmark::kMillisecond);

// Pairs: the sample deck (6 x 6) and the limit deck (10 x 25), both to 0.2 s.
void BM_LimitsAgainstPairs(benchmark::State& state) {
  hsri3d::Model m = state.range(0) == 0
                        ? hsri3d::read_deck_file(kSource + "/examples/a045.deck").decks.at(0)
                        : limits_model();
  m.switches.t_max = 0.2;
  run(state, m);
}
BENCHMARK(BM_LimitsAgainstPairs)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
