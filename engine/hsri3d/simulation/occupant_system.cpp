#include "hsri3d/simulation/occupant_system.h"

#include <cmath>
#include <utility>

namespace hsri3d {

State State::initial(const ThreeSegmentOccupant& occupant) {
  State s;
  s.occupant.memory = occupant.initial_memory();
  s.occupant.memory_before = s.occupant.memory;
  return s;
}

OccupantSystem::OccupantSystem(const ThreeSegmentOccupant& occupant, OccupantState& state,
                               DebugSink* debug)
    : occupant_(occupant),
      state_(state),
      debug_(debug),
      print_times_(occupant.model()),
      trial_next_(occupant.initial_memory()) {
  occupant_.reserve(trial_);
}

void OccupantSystem::accelerations(double t, const VecX& z, const VecX& zd, VecX& zdd,
                                   bool establish) {
  OccupantState& s = state_;
  if (establish && s.any_established && std::abs(t - s.last_establish_time) <= 1e-12) {
    // Re-establishing the same time (a starter's improvement pass): start again from the
    // memory that point started from.
    s.memory = s.memory_before;
  }
  // An established point lists its contact interactions only on a print time, where STASH
  // keeps them (Run::record).
  const EvaluationPurpose purpose = !establish           ? EvaluationPurpose::Trial
                                    : print_times_.of(t) ? EvaluationPurpose::Printed
                                                         : EvaluationPurpose::Established;
  occupant_.evaluate(t, z, zd, s.memory, trial_next_, trial_, workspace_, debug_, purpose);
  zdd = trial_.zdd;
  if (!establish) return;
  // Commit by swapping: memory_before takes the memory this point started from, memory the
  // trial's; trial_next_ is written whole by the next evaluation.
  std::swap(s.memory_before, s.memory);
  std::swap(s.memory, trial_next_);
  s.last_establish_time = t;
  s.any_established = true;
  // The established evaluation is recorded from where it was made: the State keeps what a run
  // continues from, and the evaluation is not part of that (a copy of its 2.5 KB at every
  // established point was 2 % of `simulate`).
  const Evaluation& ev = trial_;
  if (debug_ && (debug_->on(16, 1) || debug_->on(16, 3))) {
    // SPX/SPY at the established point: head A-P (XHPP); chest A-P, chest S-I, head lateral
    if (debug_->on(16, 1)) {
      const StepSample a = step_sample(occupant_, ev);
      debug_->line(16, -1, {t, a.head_acceleration_b.x()});
      debug_->line(
          16, -1,
          {t, a.chest_acceleration_b.x(), a.chest_acceleration_b.z(), a.head_acceleration_b.y()});
    }
    if (debug_->on(16, 3)) {
      debug_->line(16, -1, ev.z.data(), kDof);
      debug_->line(16, -1, ev.zd.data(), kDof);
      debug_->line(16, -1, ev.zdd.data(), kDof);
    }
  }
  if (on_establish_) on_establish_(ev);
}

}  // namespace hsri3d
