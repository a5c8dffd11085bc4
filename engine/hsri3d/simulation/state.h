#pragma once
// The run's State: everything that changes while a run goes on, in one copyable value, beside
// the constant Model (the model/state split of MuJoCo's mjModel/mjData, Drake's Context).
//
//   integration  the integrator's (integration/integrator_state.h): the time history of
//                established points with their coordinates, velocities and accelerations
//                (common XX), the step-size level, the counters, Hamming's modifier;
//   occupant     the three-segment occupant's: the load-deflection memory of every contact pair
//                and belt segment (ULP/ULT), the memory the last point started from, and the
//                warnings already given. The last established evaluation is not part of it: it
//                is recorded (simulation/recording.h) when it is made, and a run continues from
//                the memories alone.
//
// A copy taken between steps, continued with the same Model and options, gives the same results
// as the run it was taken from (Run in run.h copies it so; tests/regression/snapshot_test.cpp).
// A later many-segment occupant brings its own occupant part beside this one; the integration
// part and the recording are the same for both.

#include <utility>
#include <vector>

#include "hsri3d/integration/integrator_state.h"
#include "hsri3d/mechanics/occupant.h"

namespace hsri3d {

struct OccupantState {
  ForceMemory memory;         // committed by the last established point
  ForceMemory memory_before;  // what that point started from (to establish its time again)
  double last_establish_time = -1e300;
  bool any_established = false;
  // Negative-permanent-set warnings already given: once per interaction and belt segment.
  std::vector<std::pair<int, int>> warned_interactions;
  std::vector<int> warned_belts;
};

struct State {
  IntegratorState integration{ThreeSegmentOccupant::size()};
  OccupantState occupant;

  // The state of a run about to start: memories for the occupant's contact pairs and belts.
  static State initial(const ThreeSegmentOccupant& occupant);
};

}  // namespace hsri3d
