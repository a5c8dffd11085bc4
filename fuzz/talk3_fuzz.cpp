// TALK3's dialogue (query/talk3.h) on the results of a short run of the sample deck
// (tests/fixtures/results/a045_short.*). The input is what the terminal types: "6" then
// conversational answers, or "7" then the instruction file of logical unit 4. A conversational
// bad answer is asked again; an instruction file stops with a QueryError naming its line.
#include <sstream>

#include "fuzz_common.h"
#include "hsri3d/output/results_json.h"
#include "hsri3d/query/talk3.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const hsri3d::ResultsFile results =
      hsri3d::read_results(hsri3d::fuzz::source_file("tests/fixtures/results/a045_short.json"));
  std::istringstream terminal(hsri3d::fuzz::as_text(data, size));
  std::ostringstream out;
  try {
    hsri3d::query::converse(results, terminal, out);
  } catch (const hsri3d::query::QueryError&) {
  } catch (...) {
    hsri3d::fuzz::unexpected_exception();
  }
  return 0;
}
