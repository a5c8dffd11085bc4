// Benchmarks of the report's sample run (examples/a045.deck): read + simulate, and
// read + simulate + printed pages (input, output and injury data). Run:
//   build/hsri3d_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <sstream>

#include "hsri3d/deck/deck.h"
#include "hsri3d/injury/injury.h"
#include "hsri3d/output/injury_pages.h"
#include "hsri3d/output/page.h"
#include "hsri3d/output/printed_input.h"
#include "hsri3d/output/printed_output.h"
#include "hsri3d/simulation/simulate.h"

namespace {

const std::string kDeck = std::string(HSRI3D_SOURCE_DIR) + "/examples/a045.deck";

void BM_ReadAndSimulate(benchmark::State& state) {
  for (auto _ : state) {
    const hsri3d::DeckSet set = hsri3d::read_deck_file(kDeck);
    const hsri3d::RunResult r = hsri3d::simulate(set.decks.front());
    benchmark::DoNotOptimize(r.points.back().time);
  }
}
BENCHMARK(BM_ReadAndSimulate)->Unit(benchmark::kMillisecond);

void BM_ReadSimulateAndPrint(benchmark::State& state) {
  for (auto _ : state) {
    const hsri3d::DeckSet set = hsri3d::read_deck_file(kDeck);
    const hsri3d::Model& m = set.decks.front();
    const hsri3d::RunResult r = hsri3d::simulate(m);
    std::ostringstream out;
    hsri3d::PageWriter pages(out, m.title, "FEB 23, 1971");
    hsri3d::write_input_pages(pages, m);
    hsri3d::write_output_pages(pages, r);
    hsri3d::write_injury_pages(pages, r, hsri3d::evaluate_injury(r));
    benchmark::DoNotOptimize(out.str().size());
  }
}
BENCHMARK(BM_ReadSimulateAndPrint)->Unit(benchmark::kMillisecond);

void BM_SimulateOnly(benchmark::State& state) {
  // The run alone, the deck read once outside the loop.
  const hsri3d::DeckSet set = hsri3d::read_deck_file(kDeck);
  for (auto _ : state) {
    const hsri3d::RunResult r = hsri3d::simulate(set.decks.front());
    benchmark::DoNotOptimize(r.points.back().time);
  }
}
BENCHMARK(BM_SimulateOnly)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
