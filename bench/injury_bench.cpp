// The injury data of the sample run alone (Table 15 pages 2-5 and the modern criteria), and
// HIC15 / HIC36 alone on the run's head resultant at every established step, unfiltered and as the
// injury evaluation gives it to HIC (CFC 1000 on a uniform 0.1 ms step).
#include <benchmark/benchmark.h>

#include "hsri3d/injury/criteria.h"
#include "hsri3d/injury/injury.h"
#include "hsri3d/injury/sample_channels.h"
#include "sample_run.h"

namespace hsri3d::bench {
namespace {

void BM_InjuryEvaluation(benchmark::State& state) {
  const RunResult& r = sample_run();
  for (auto _ : state) {
    const InjuryReport rep = evaluate_injury(r);
    benchmark::DoNotOptimize(rep.modern.size());
  }
}
BENCHMARK(BM_InjuryEvaluation)->Unit(benchmark::kMicrosecond);

// HIC of `s` over windows up to `window`, timed.
void time_hic(benchmark::State& state, const injury::Series& s, double window) {
  for (auto _ : state) {
    const injury::HicResult h = injury::hic(s, window);
    benchmark::DoNotOptimize(h.value);
  }
  state.counters["samples"] = double(s.size());
}

// The head resultant in g at every established step, unfiltered.
void BM_Hic(benchmark::State& state, double window) {
  injury::Series s;
  for (const StepSample& p : sample_run().steps) {
    s.t.push_back(p.time);
    s.x.push_back(p.head_acceleration_b.norm() / kStandardGravity);
  }
  time_hic(state, s, window);
}
BENCHMARK_CAPTURE(BM_Hic, HIC15, 0.015)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Hic, HIC36, 0.036)->Unit(benchmark::kMicrosecond);

// The head resultant as evaluate_injury's modern criteria give it to HIC: each component
// filtered with CFC 1000 on the uniform step of InjuryOptions (0.1 ms: 2001 samples in 0.2 s).
void BM_HicFiltered(benchmark::State& state, double window) {
  const InjuryOptions opt;
  time_hic(state,
           injury::resultant(
               sample_run().steps, [](const StepSample& p) { return p.head_acceleration_b; },
               1.0 / kStandardGravity, opt.head_cfc, opt.filter_step),
           window);
}
BENCHMARK_CAPTURE(BM_HicFiltered, HIC15, 0.015)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_HicFiltered, HIC36, 0.036)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace hsri3d::bench
