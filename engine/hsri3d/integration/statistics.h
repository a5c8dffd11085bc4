#pragma once
// The report's integration counters (common CNT; debug switch 3): what the integrator counts and
// what a run reports (RunResult::statistics), one type for both.

#include <array>

namespace hsri3d {

struct IntegratorStatistics {
  long steps = 0;             // KNTOT: established steps of all sizes
  long evaluations = 0;       // KNTACC: calls of the system's accelerations (ACCEL)
  long halvings = 0;          // step-size halvings (the starter's included)
  long doublings = 0;         // step-size doublings (4.4.8)
  long doubling_refused = 0;  // KNTDUB: convergence good enough to double, other conditions not
  std::array<long, 21> steps_at_level{};  // ICOUNT: established steps at dt_max / 2^level
};

}  // namespace hsri3d
