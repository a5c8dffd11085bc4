// Benchmarks of the report's sample run (examples/a045.deck). Run (medians of 5 repetitions):
//   build/hsri3d_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// The README's table lists the figures; docs/performance.md says what each one measures.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "hsri3d/injury/injury.h"
#include "hsri3d/output/injury_pages.h"
#include "hsri3d/output/page.h"
#include "hsri3d/output/printed_input.h"
#include "hsri3d/output/printed_output.h"
#include "hsri3d/output/results_json.h"
#include "hsri3d/simulation/process_memory.h"
#include "sample_run.h"

namespace hsri3d::bench {
namespace {

void BM_ReadAndSimulate(benchmark::State& state) {
  for (auto _ : state) {
    const DeckSet set = read_deck_file(kSampleDeck);
    const RunResult r = simulate(set.decks.front());
    benchmark::DoNotOptimize(r.points.back().time);
  }
}
BENCHMARK(BM_ReadAndSimulate)->Unit(benchmark::kMillisecond);

// The printed output of a run (input, output and injury data pages), its size in characters.
size_t print_pages(const Model& m, const RunResult& r, const InjuryReport& injury) {
  std::ostringstream out;
  PageWriter pages(out, m.title, "FEB 23, 1971");
  write_input_pages(pages, m);
  write_output_pages(pages, r);
  write_injury_pages(pages, r, injury);
  return out.str().size();
}

void BM_ReadSimulateAndPrint(benchmark::State& state) {
  for (auto _ : state) {
    const DeckSet set = read_deck_file(kSampleDeck);
    const RunResult r = simulate(set.decks.front());
    benchmark::DoNotOptimize(print_pages(set.decks.front(), r, evaluate_injury(r)));
  }
}
BENCHMARK(BM_ReadSimulateAndPrint)->Unit(benchmark::kMillisecond);

// The run alone, the deck read once outside the loop.
void BM_SimulateOnly(benchmark::State& state) {
  const Model& m = sample_model();
  for (auto _ : state) {
    const RunResult r = simulate(m);
    benchmark::DoNotOptimize(r.points.back().time);
  }
  state.counters["evaluations"] = double(sample_run().statistics.evaluations);
}
BENCHMARK(BM_SimulateOnly)->Unit(benchmark::kMillisecond);

// What `hsri3d run` does for one deck: read it, run it, evaluate the injury data, print the
// pages (input, output, injury) and write the results CSV and JSON (to a temporary folder).
void BM_RunPerDeck(benchmark::State& state) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("hsri3d_bench_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string stem = (dir / "a045").string();
  for (auto _ : state) {
    const DeckSet set = read_deck_file(kSampleDeck);
    const RunResult r = simulate(set.decks.front());
    const InjuryReport injury = evaluate_injury(r);
    benchmark::DoNotOptimize(print_pages(set.decks.front(), r, injury));
    write_results(stem, r, injury_to_json(injury));
  }
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_RunPerDeck)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hsri3d::bench

// The benchmarks run under the program's memory policy (simulation/process_memory.h), so that
// an iteration costs what a run in a file of decks or in a study costs; with
// HSRI3D_BENCH_GLIBC_DEFAULTS set, under glibc's own (as the Python module runs).
int main(int argc, char** argv) {
  if (!std::getenv("HSRI3D_BENCH_GLIBC_DEFAULTS")) hsri3d::keep_freed_memory();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
