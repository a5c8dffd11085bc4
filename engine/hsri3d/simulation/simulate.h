#pragma once
// A whole run at once: Run (run.h) from t = 0 to T_max. A run that stops on a fatal error
// returns what it established up to then.

#include "hsri3d/model/model.h"
#include "hsri3d/simulation/run.h"
#include "hsri3d/simulation/run_options.h"
#include "hsri3d/simulation/time_history.h"

namespace hsri3d {

RunResult simulate(const Model& model, const RunOptions& options = {});

}  // namespace hsri3d
