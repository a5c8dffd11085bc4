// Runs per second of a study of the sample deck (docs/studies.md, docs/performance.md): a Monte
// Carlo study of examples/a045.deck (cushion stiffness, shoulder belt slack, pulse amplitude),
// responses only (HIC15, chest 3 ms clip, the head's largest forward excursion; no time
// histories), into a fresh SQLite database, on 1 and 2 threads. Counters: runs_per_s (wall
// clock) and runs_per_s_per_core (divided by the threads); the speed-up on 2 cores is their
// runs_per_s ratio. Each iteration is a whole study: plan, model checks, runs, database writes.
// Where a speed-up below linear goes: cores_busy (the process's CPU time, every thread's, over
// the wall time: below the threads, cores stood idle, in what the threads do not divide) and
// cpu_ms_per_run (above one thread's, the same work cost more, from the threads competing for
// the machine's caches and memory or from the writing thread); BM_StudyExecuteRun on 1 and 2
// threads gives the machine's own speed-up for two independent runs, without the study.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "hsri3d/study/runner.h"
#include "hsri3d/study/study_file.h"

namespace hsri3d::bench {
namespace {

namespace fs = std::filesystem;
using namespace hsri3d::study;

constexpr int kRuns = 96;

// CPU time of the whole process (every thread, user and system), seconds.
double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  auto seconds = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
  return seconds(u.ru_utime) + seconds(u.ru_stime);
}

const PreparedStudy& prepared() {
  static const PreparedStudy p = [] {
    const fs::path dir = fs::temp_directory_path() / "hsri3d_study_bench";
    fs::create_directories(dir);
    std::ofstream(dir / "bench.yaml")
        << "hsri3d_study: 1\nbase: " << HSRI3D_SOURCE_DIR
        << "/examples/a045.deck\nparameters:\n"
           "  cushion_k1: {path: contacts.seat_cushion.k1, range: [150, 350]}\n"
           "  slack: {path: belts.left_shoulder.slack, range: [0, 2]}\n"
           "  pulse: {pulse_scale: amplitude, range: [0.8, 1.2]}\n"
           "design: {type: monte_carlo, runs: "
        << kRuns
        << ", seed: 1}\nresponses:\n  hic15: {criterion: HIC15}\n"
           "  chest: {criterion: CHEST 3 MS CLIP}\n  head_x: {channel: head_x_disp, of: max}\n";
    return prepare_study(read_study_file((dir / "bench.yaml").string()));
  }();
  return p;
}

// A study's database and its WAL files, so that the next study starts anew.
void remove_database(const fs::path& db) {
  for (const char* ext : {"", "-wal", "-shm"}) fs::remove(db.string() + ext);
}

void BM_StudyOfTheSampleDeck(benchmark::State& state) {
  const PreparedStudy& p = prepared();
  const int jobs = static_cast<int>(state.range(0));
  const fs::path db = fs::temp_directory_path() / "hsri3d_study_bench" / "bench.sqlite";
  RunnerOptions options;
  options.jobs = jobs;
  std::int64_t runs = 0;
  double cpu = 0.0, wall = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    remove_database(db);
    state.ResumeTiming();
    const double cpu0 = process_cpu_seconds();
    const auto wall0 = std::chrono::steady_clock::now();
    const StudySummary s = run_study(p, db.string(), options);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    cpu += process_cpu_seconds() - cpu0;
    runs += s.done + s.stopped + s.failed;
  }
  state.counters["runs_per_s"] =
      benchmark::Counter(static_cast<double>(runs), benchmark::Counter::kIsRate);
  state.counters["runs_per_s_per_core"] =
      benchmark::Counter(static_cast<double>(runs) / jobs, benchmark::Counter::kIsRate);
  state.counters["cores_busy"] = wall > 0.0 ? cpu / wall : 0.0;
  state.counters["cpu_ms_per_run"] = runs > 0 ? 1e3 * cpu / static_cast<double>(runs) : 0.0;
}
BENCHMARK(BM_StudyOfTheSampleDeck)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The speed-up of 2 threads over 1, each iteration the study on 1 thread and then on 2: the two
// meet the same state of the machine (whose speed moves by a third from one minute to the next,
// and BM_StudyOfTheSampleDeck/1 and /2 run a minute apart). speed_up is the ratio of the summed
// wall times, efficiency the speed-up over 2.
void BM_StudySpeedUp(benchmark::State& state) {
  const PreparedStudy& p = prepared();
  const fs::path db = fs::temp_directory_path() / "hsri3d_study_bench" / "speedup.sqlite";
  double wall[3] = {0.0, 0.0, 0.0};
  for (auto _ : state) {
    for (const int jobs : {1, 2}) {
      state.PauseTiming();
      remove_database(db);
      state.ResumeTiming();
      RunnerOptions options;
      options.jobs = jobs;
      const auto wall0 = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(run_study(p, db.string(), options).done);
      wall[jobs] += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    }
  }
  state.counters["speed_up"] = wall[2] > 0.0 ? wall[1] / wall[2] : 0.0;
  state.counters["efficiency"] = wall[2] > 0.0 ? wall[1] / wall[2] / 2.0 : 0.0;
}
BENCHMARK(BM_StudySpeedUp)->Iterations(6)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace hsri3d::bench

namespace hsri3d::bench {
namespace {

// The study's own cost per run besides the simulation: the run's scenario text compiled to its
// Model (the scenario reader and deck compiler, with their checks).
// As a study's threads build it: the values set into the thread's parsed copy of the base.
void BM_StudyRunModel(benchmark::State& state) {
  const PreparedStudy& p = prepared();
  StudyBase::Workspace workspace = p.base->workspace();
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(p.base->model_for(p.runs[i++ % p.runs.size()].values, workspace));
}
BENCHMARK(BM_StudyRunModel)->Unit(benchmark::kMillisecond);

// From the run's own scenario text, parsed each time (how it was built before the workspaces).
void BM_StudyRunModelFromText(benchmark::State& state) {
  const PreparedStudy& p = prepared();
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(p.base->model_for(p.runs[i++ % p.runs.size()].values));
}
BENCHMARK(BM_StudyRunModelFromText)->Unit(benchmark::kMillisecond);

// One run as the study makes it: Model, simulation with its steps, injury, responses. On 1 and
// 2 threads at once, each with its own workspace and nothing shared (no queue, no database):
// the ratio of their runs_per_s is the speed-up the machine itself gives two independent runs.
void BM_StudyExecuteRun(benchmark::State& state) {
  const PreparedStudy& p = prepared();
  StudyBase::Workspace workspace = p.base->workspace();
  std::size_t i = static_cast<std::size_t>(state.thread_index());
  for (auto _ : state)
    benchmark::DoNotOptimize(execute_run(p, p.runs[i++ % p.runs.size()], workspace));
  state.counters["runs_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StudyExecuteRun)->Threads(1)->Threads(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hsri3d::bench
