// The TALK3 summary file (logical unit 2, output/summary_file.h).
#include "results_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hsri3d::fuzz;
  read_results_from(scratch_file("run.summary", as_text(data, size)));
  return 0;
}
