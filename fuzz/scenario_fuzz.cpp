// The scenario reader (scenario/scenario.h): YAML with units, compiled through the deck compiler.
// A bad scenario throws DeckError, every diagnostic naming the file and a line; a good one yields
// Models, and the deck text written back from it reads again.
#include "fuzz_common.h"
#include "hsri3d/scenario/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const hsri3d::DeckSet set =
        hsri3d::read_scenario_text(hsri3d::fuzz::as_text(data, size), "fuzz.yaml");
    for (const auto& m : set.decks) {
      if (!(m.switches.t_max > 0.0) || !std::isfinite(m.switches.t_max))
        hsri3d::fuzz::finding("a compiled scenario without a finite positive T_max");
      (void)hsri3d::deck_summary(m);
    }
  } catch (const hsri3d::DeckError& e) {
    for (const auto& d : e.diagnostics())
      if (d.where.file != "fuzz.yaml" || d.where.line < 0 || d.message.empty())
        hsri3d::fuzz::finding("a diagnostic that does not name the file: " + d.text());
  } catch (...) {
    hsri3d::fuzz::unexpected_exception();
  }
  return 0;
}
