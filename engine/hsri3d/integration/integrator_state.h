#pragma once
// Everything of the integration of report 4.4 that changes during a run: the time history of
// established points (common XX), the step-size level, the points a starter has established but
// not yet handed out, the counters (common CNT), what the last step did, and what a
// predictor-corrector carries from step to step (Hamming's modifier, PCX and PCV). A plain value:
// copying it copies the integration, so that a run can be taken at an established point and
// continued from the copy with the same results (simulation/state.h).
//
// What an Integrator holds besides (its settings, the trial point and the scratch of the rules)
// is either fixed by the settings or written whole before it is read in every step.

#include <cstdint>

#include "hsri3d/integration/established_history.h"
#include "hsri3d/integration/limits.h"
#include "hsri3d/integration/statistics.h"

namespace hsri3d {

// What the last step did (debug switches 9 and 13).
struct StepDiagnostics {
  double convergence = 0.0;  // (4.4.5) measure of the accepted correction
  int corrections = 0;       // corrections used in the accepted attempt
  LimitResult limits;        // (4.4.9), (4.4.10) of the accepted attempt
  bool doubled = false;      // the step was doubled after this point
};

// Predicted minus corrected coordinates and velocities of the last accepted step (report PCX,
// PCV). Milne-Hamming's modifier uses them in the next prediction; Adams-Moulton only prints them.
struct PredictorMemory {
  VecX pcx, pcv;
  void resize(int n) {
    pcx = VecX::Zero(n);
    pcv = VecX::Zero(n);
  }
};

struct IntegratorState {
  explicit IntegratorState(int dimension = 0) : history(dimension) { predictor.resize(dimension); }

  EstablishedHistory history;
  double t0 = 0.0;  // the time the run started at (origin of the time grid)
  int level = 0;    // dt = dt_max / 2^level
  int pending = 0;  // established points not yet handed out by step()
  bool started = false;
  IntegratorStatistics statistics;
  StepDiagnostics diagnostics;
  PredictorMemory predictor;
};

}  // namespace hsri3d
