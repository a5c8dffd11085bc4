// The study file reader (study/study_file.h) and the planning of its runs (prepare_study): YAML
// naming a base scenario, parameters by its key paths, a design and responses. A bad study throws
// StudyError whose message names the study file; a good one plans its runs, each with a value for
// every parameter. The study file is read as if it lay in examples/, so that a base such as
// a045.yaml or a045.deck is found and its key paths checked. Designs of more than 2000 runs are
// read but not planned here (their planning is linear and would only slow the fuzzer down).
#include <algorithm>
#include <cmath>

#include "fuzz_common.h"
#include "hsri3d/study/runner.h"
#include "hsri3d/study/study_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = std::string(HSRI3D_SOURCE_DIR) + "/examples/fuzz_study.yaml";
  try {
    hsri3d::study::Study s =
        hsri3d::study::read_study_text(hsri3d::fuzz::as_text(data, size), path);
    if (s.design.runs > 2000 || s.design.cases.size() > 2000) return 0;
    double grid = 1.0;
    for (const auto& p : s.parameters)
      grid *= static_cast<double>(std::max<std::size_t>(1, p.levels.size()));
    if (grid > 2000.0) return 0;
    const std::size_t k = s.parameters.size();
    const hsri3d::study::PreparedStudy prepared = hsri3d::study::prepare_study(std::move(s));
    for (const auto& run : prepared.runs) {
      if (run.values.size() != k) hsri3d::fuzz::finding("a planned run without a value each");
      for (double v : run.values)
        if (!std::isfinite(v)) hsri3d::fuzz::finding("a planned run with a value not finite");
    }
  } catch (const hsri3d::study::StudyError& e) {
    if (std::string(e.what()).find("fuzz_study.yaml") == std::string::npos &&
        std::string(e.what()).find("examples/") == std::string::npos)
      hsri3d::fuzz::finding(std::string("a study error that names no file: ") + e.what());
  } catch (...) {
    hsri3d::fuzz::unexpected_exception();
  }
  return 0;
}
