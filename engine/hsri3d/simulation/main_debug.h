#pragma once
// The debug lines MAIN prints after every step (report 4.3, Table 17): switch 9 (step level,
// time, processor time; the integrated values and predictor-corrector differences; the time
// history), switch 13 (LIMIT), switch 14 (STASH's injury sums) and switch 3 (the counters at
// print times). The run calls it as an observer; it changes nothing.

#include <vector>

#include "hsri3d/integration/integrator.h"
#include "hsri3d/simulation/debug_output.h"
#include "hsri3d/simulation/time_history.h"

namespace hsri3d {

// `steps`: the step samples recorded so far (switch 14's severity index); cpu_ms: the run's
// processor time so far.
void print_main_debug(DebugOutput& d, const Integrator& integrator,
                      const std::vector<StepSample>& steps, double cpu_ms);

}  // namespace hsri3d
