// The results CSV reader (docs/results-format.md), alone: no JSON beside it.
#include "results_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hsri3d::fuzz;
  read_results_from(scratch_file("run.csv", as_text(data, size)));
  return 0;
}
