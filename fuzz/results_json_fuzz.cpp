// The results JSON summary with the CSV it names: input = JSON, kCsvSeparator, CSV.
#include "results_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hsri3d::fuzz;
  const std::string text = as_text(data, size);
  const size_t cut = text.find(kCsvSeparator);
  const std::string json = text.substr(0, cut);
  const std::string csv = cut == std::string::npos ? "" : text.substr(cut + kCsvSeparator.size());
  scratch_file("run.csv", csv);
  read_results_from(scratch_file("run.json", json));
  return 0;
}
