// How the run's cost grows: with the number of ellipsoid-contact pairs tested, and with the
// simulated time.
//  - Pairs: the sample deck tests 36 pairs. Fewer: the pairs after the first N (in ellipsoid,
//    contact order) are inhibited (W card mode -1). More: copies of contact surfaces 1, 2, ...
//    are added 1000 in to the side (tested at every evaluation, never touched).
//  - Time: the sample deck run to T_max = 0.2, 0.4 and 0.8 s.
#include <benchmark/benchmark.h>

#include "sample_run.h"

namespace hsri3d::bench {
namespace {

std::vector<std::pair<int, int>> tested_pairs(const Model& m) {
  std::vector<std::pair<int, int>> pairs;
  for (int e = 1; e <= kMaxEllipsoids; ++e)
    for (int c = 1; c <= kMaxContacts; ++c)
      if (m.ellipsoid(e) && m.contact(c) && m.inhibition(e, c) >= 0) pairs.emplace_back(e, c);
  return pairs;
}

Model with_pairs(int wanted) {
  Model m = sample_model();
  auto pairs = tested_pairs(m);
  // More pairs: copy surfaces (far to the side) into free contact numbers until enough.
  int source = 1;
  while (static_cast<int>(pairs.size()) < wanted) {
    int free = 1;
    while (free <= kMaxContacts && m.contacts[free - 1].present) ++free;
    if (free > kMaxContacts) break;
    while (!m.contact(source)) ++source;
    ContactSurface copy = m.contacts[source - 1];
    copy.number = free;
    for (auto& k : copy.keyframes)
      for (auto& c : k.corners_v) c.y() += 1000.0;
    m.contacts[free - 1] = copy;
    ++source;
    pairs = tested_pairs(m);
  }
  for (size_t i = static_cast<size_t>(wanted); i < pairs.size(); ++i)
    m.inhibitions.push_back({pairs[i].first, pairs[i].second, -1});
  return m;
}

void BM_SimulatePairs(benchmark::State& state) {
  const Model m = with_pairs(static_cast<int>(state.range(0)));
  long evaluations = 0;
  for (auto _ : state) {
    const RunResult r = simulate(m);
    evaluations = r.statistics.evaluations;
    benchmark::DoNotOptimize(r.points.back().time);
  }
  // Fewer pairs change the run itself (the occupant passes surfaces it no longer meets): compare
  // the cost per evaluation.
  state.counters["pairs"] = double(tested_pairs(m).size());
  state.counters["evaluations"] = double(evaluations);
}
BENCHMARK(BM_SimulatePairs)->Arg(6)->Arg(12)->Arg(24)->Arg(40)->Unit(benchmark::kMillisecond);

void BM_SimulateTime(benchmark::State& state) {
  Model m = sample_model();
  m.switches.t_max = double(state.range(0)) / 1000.0;
  RunResult last;
  for (auto _ : state) {
    last = simulate(m);
    benchmark::DoNotOptimize(last.points.back().time);
  }
  state.counters["simulated_ms"] = 1000.0 * last.stop_time;
  state.counters["evaluations"] = double(last.statistics.evaluations);
}
BENCHMARK(BM_SimulateTime)->Arg(200)->Arg(400)->Arg(800)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hsri3d::bench
