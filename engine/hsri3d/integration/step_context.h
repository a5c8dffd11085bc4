#pragma once
// What every integration method of report 4.4 works with: the system's accelerations (counted,
// small values set to zero), the time history, the time grid, the current step-size level with
// its subdivision limit, the normalized weights of the convergence test and the counters.

#include <array>
#include <cstdint>
#include <string>

#include "hsri3d/integration/established_history.h"
#include "hsri3d/integration/second_order_system.h"
#include "hsri3d/integration/statistics.h"

namespace hsri3d {

// The message of Table 19 for the subdivision limit (printed after "AT TIME = t").
inline constexpr const char* kSubdivisionLimitMessage =
    "FATAL ERROR, MAXIMUM NUMBER OF INTERVAL SUBDIVISION EXCEEDED.";

// Calls the system's accelerations, counts the call (KNTACC) and applies the acceleration minimum
// magnitude (R card field 5): computed second derivatives smaller than it in magnitude are zero.
class Evaluator {
 public:
  Evaluator(SecondOrderSystem& system, double accel_min_magnitude, long& evaluations)
      : system_(system), accel_min_magnitude_(accel_min_magnitude), evaluations_(evaluations) {}

  void operator()(double t, const VecX& z, const VecX& zd, VecX& zdd, bool establish) const;

 private:
  SecondOrderSystem& system_;
  double accel_min_magnitude_;
  long& evaluations_;
};

// Established times are counted in ticks of dt_max / 2^20 (the finest level that ICOUNT can
// count), so that every step of every level lands exactly on the grid of the larger ones and
// print times are met exactly however the step was halved and doubled.
struct TimeGrid {
  static constexpr int kFinestLevel = 20;
  double t0 = 0.0;
  double dt_max = 0.0;

  static constexpr std::int64_t ticks_per_step(int level) {
    return std::int64_t{1} << (kFinestLevel - level);
  }
  double time(std::int64_t tick) const {
    return t0 + static_cast<double>(tick) * (dt_max / static_cast<double>(ticks_per_step(0)));
  }
};

class StepContext {
 public:
  // history, statistics and level are the run's (IntegratorState).
  StepContext(SecondOrderSystem& system, EstablishedHistory& history, TimeGrid grid,
              int max_subdivisions, const VecX& weights, double velocity_convergence,
              double accel_min_magnitude, IntegratorStatistics& statistics, int& level)
      : evaluate(system, accel_min_magnitude, statistics.evaluations),
        history(history),
        grid(grid),
        weights(weights),
        velocity_convergence(velocity_convergence),
        statistics(statistics),
        max_subdivisions_(max_subdivisions),
        level_(level) {}

  const Evaluator evaluate;
  EstablishedHistory& history;
  const TimeGrid grid;
  const VecX& weights;                // mu-bar_k of (4.4.5): the S-card weights normalized
  const double velocity_convergence;  // epsilon_v (S card field 1)
  IntegratorStatistics& statistics;

  // The step-size level: dt = dt_max / 2^level.
  int level() const { return level_; }
  void set_level(int level) { level_ = level; }
  double dt() const { return grid.dt_max / static_cast<double>(std::int64_t{1} << level_); }
  std::int64_t step_ticks() const { return TimeGrid::ticks_per_step(level_); }

  // Halves the step (counted); beyond N_max subdivisions of dt_max (S card field 3) this is the
  // fatal error of Table 19, raised at the last established time.
  void halve_step();
  void double_step();

  // Counts n newly established steps at the current level (KNTOT, ICOUNT).
  void count_established(int n);

  // Evaluates the accelerations at a newly established point with establish=true and enters it
  // into the history (ENTER). zdd receives the accelerations.
  void establish(std::int64_t tick, const VecX& z, const VecX& zd, VecX& zdd);

 private:
  int max_subdivisions_;
  int& level_;
};

}  // namespace hsri3d
