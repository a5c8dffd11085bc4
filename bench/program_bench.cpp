// The program as a user starts it (docs/performance.md, "Seventh round"): a process
// spawned and waited for, wall time. BM_ProgramStart is `hsri3d --version`, the cost of starting
// alone (the loader, the libraries, the command line); BM_ProgramRunSampleDeck is one
// `hsri3d run` of the sample deck with its pages, CSV and JSON. HSRI3D_BENCH_PROGRAM names
// another build's program to compare with (the same benchmark, alternated in one sitting).
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "sample_run.h"

extern char** environ;

namespace hsri3d::bench {
namespace {

std::string program() {
  const char* other = std::getenv("HSRI3D_BENCH_PROGRAM");
  return other && *other ? other : HSRI3D_BINARY;
}

// Runs `args` (the program first), its output to /dev/null; false when it did not exit with 0.
bool spawn_and_wait(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&files, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (rc != 0) return false;
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

void BM_ProgramStart(benchmark::State& state) {
  const std::string p = program();
  for (auto _ : state)
    if (!spawn_and_wait({p, "--version"})) state.SkipWithError(("cannot run " + p).c_str());
}
BENCHMARK(BM_ProgramStart)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_ProgramRunSampleDeck(benchmark::State& state) {
  const std::string out = (std::filesystem::temp_directory_path() /
                           ("hsri3d_program_bench_" + std::to_string(getpid())))
                              .string();
  const std::string p = program();
  for (auto _ : state)
    if (!spawn_and_wait({p, "run", kSampleDeck, "-q", "-o", out, "--date", "1971-06-01"}))
      state.SkipWithError(("cannot run " + p).c_str());
  std::filesystem::remove_all(out);
}
BENCHMARK(BM_ProgramRunSampleDeck)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hsri3d::bench
