#pragma once
// How a run is made and what it reports as it goes.

#include <functional>

#include "hsri3d/simulation/debug_output.h"
#include "hsri3d/simulation/time_history.h"

namespace hsri3d {

struct RunOptions {
  bool record_steps = true;      // fill RunResult::steps (injury channels at every step)
  DebugOutput* debug = nullptr;  // P-card debug printout (logical unit 6), optional
  // Called at every print point as it is recorded (for movie/summary files written as the run
  // goes, so a run that stops part-way keeps what it had).
  std::function<void(const PrintPoint&)> on_print_point;
  // Literal report rule for negative force (add the deflection to the permanent set); off by
  // default because it does not reproduce the report's printed run (docs/mechanics.md).
  bool literal_negative_force_rule = false;
};

}  // namespace hsri3d
