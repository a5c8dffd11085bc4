#pragma once
// The report's three-segment occupant behind the integrators' contract (second_order_system.h):
// each evaluation goes to ThreeSegmentOccupant::evaluate from the committed memory of the run's
// OccupantState; an evaluation that establishes a point commits its memory there (by swapping,
// never copying) and gives the evaluation to the recorder.
// Establishing the same time again (a starter's improvement pass) starts again from the memory
// that point started from.

#include <functional>

#include "hsri3d/integration/second_order_system.h"
#include "hsri3d/mechanics/occupant.h"
#include "hsri3d/simulation/recording.h"
#include "hsri3d/simulation/state.h"

namespace hsri3d {

class OccupantSystem final : public SecondOrderSystem {
 public:
  // `state` outlives the system; `debug` (may be null) receives the mechanics' debug lines and
  // the SPX/SPY lines of switch 16 at established points.
  OccupantSystem(const ThreeSegmentOccupant& occupant, OccupantState& state,
                 DebugSink* debug = nullptr);

  int size() const override { return ThreeSegmentOccupant::size(); }
  void accelerations(double t, const VecX& z, const VecX& zd, VecX& zdd, bool establish) override;

  // Called after every evaluation that establishes a point (in time order; the same time again
  // when a starter improves a point it already established), with the state already committed.
  void set_on_establish(std::function<void(const Evaluation&)> f) { on_establish_ = std::move(f); }

  const ThreeSegmentOccupant& occupant() const { return occupant_; }
  const OccupantState& state() const { return state_; }
  // The evaluation made last (after one that established a point, that point's), until the next.
  const Evaluation& last_evaluation() const { return trial_; }

 private:
  const ThreeSegmentOccupant& occupant_;
  OccupantState& state_;
  DebugSink* debug_;
  PrintTimes print_times_;  // which established points are on a print time
  OccupantWorkspace workspace_;
  Evaluation trial_;        // every evaluation is made here (the established ones recorded from it)
  ForceMemory trial_next_;  // the memory a trial would commit
  std::function<void(const Evaluation&)> on_establish_;
};

}  // namespace hsri3d
