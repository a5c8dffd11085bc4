#include "hsri3d/simulation/simulate.h"

#include <utility>

namespace hsri3d {

RunResult simulate(const Model& model, const RunOptions& options) {
  Run run(model, options);
  run.finish();
  return std::move(run).take_result();
}

}  // namespace hsri3d
