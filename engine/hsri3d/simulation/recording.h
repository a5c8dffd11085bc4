#pragma once
// Recording (the report's STASH): what an established evaluation of the three-segment occupant
// gives the outputs. Every established point gives a StepSample (the injury channels); those on
// a print time give a PrintPoint (the printed pages, Tables 10-15). New negative-permanent-set
// warnings become messages in the report's words, once per interaction and belt segment.

#include <cmath>
#include <optional>
#include <vector>

#include "hsri3d/mechanics/occupant.h"
#include "hsri3d/simulation/state.h"
#include "hsri3d/simulation/time_history.h"

namespace hsri3d {

// The print times of one model, its print step, time epsilon and final time found once: a run
// asks at every established point (twice: what the evaluation is for, and its recording), and
// the epsilon alone is a halving per subdivision (Model::effective_time_epsilon).
class PrintTimes {
 public:
  explicit PrintTimes(const Model& m)
      : dt_print_(m.controls.dt_print),
        epsilon_(m.effective_time_epsilon()),
        t_max_(m.switches.t_max) {}
  // The print time of an established time t (STASH): within the time epsilon of a multiple k of
  // the print step, and not beyond the final time, it is printed as k times the print step.
  // Nothing for any other time.
  std::optional<double> of(double t) const {
    const double k = std::round(t / dt_print_);
    if (std::abs(t - k * dt_print_) <= epsilon_ && t <= t_max_ + epsilon_) return k * dt_print_;
    return std::nullopt;
  }
  double epsilon() const { return epsilon_; }  // the model's effective time epsilon

 private:
  double dt_print_, epsilon_, t_max_;
};

PrintPoint print_point(const ThreeSegmentOccupant& occupant, const Evaluation& ev);
StepSample step_sample(const ThreeSegmentOccupant& occupant, const Evaluation& ev);

// Appends to `messages` the warnings of `ev` not given before, and notes them in `state`.
void take_new_warnings(const Evaluation& ev, OccupantState& state,
                       std::vector<RunMessage>& messages);

}  // namespace hsri3d
