// A study killed part-way (kill -9) or interrupted (Ctrl-C, SIGINT) and started again with the
// same command: no recorded run lost or run twice, the database whole, and the responses equal
// bit for bit to those of a study that ran without a stop.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "hsri3d/study/database.h"
#include "prerequisite.h"
#include "run_command.h"
#include "study_files.h"

namespace fs = std::filesystem;
using namespace hsri3d::study;

namespace {

// Enough runs that the study lasts well beyond the writer's commit interval (at most every
// 50 ms, docs/studies.md) and the 5 ms polling below: with 40, a study of today's runs (2.5 ms
// each, two threads) ended in 0.1 s, before the first commit could be seen, and the tests could
// not stop it part-way. 200 last about 0.25 s here.
constexpr int kRuns = 200;

fs::path make_study(const std::string& name) {
  const fs::path dir = hsri3d::test::fresh_folder("resume_" + name);
  hsri3d::test::write_study(dir,
                            hsri3d::test::sample_study(
                                "  k1: {path: contacts.seat_cushion.k1, range: [150, 350]}\n"
                                "  amp: {pulse_scale: amplitude, range: [0.8, 1.2]}\n",
                                "{type: monte_carlo, runs: " + std::to_string(kRuns) + ", seed: 5}",
                                "  hic15: {criterion: HIC15}\n"
                                "  head_x: {channel: head_x_disp, of: max}\n",
                                "time_histories: [head_x_disp]\n"));
  return dir;
}

// Starts `hsri3d study run` on the study of `dir` into `db` (output to a log file).
pid_t start(const fs::path& dir, const std::string& db, int jobs) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string log = (dir / "log.txt").string();
    freopen(log.c_str(), "a", stderr);
    const std::string s = (dir / "s.yaml").string(), j = std::to_string(jobs);
    execl(HSRI3D_BINARY, HSRI3D_BINARY, "study", "run", s.c_str(), "--db", db.c_str(), "--jobs",
          j.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

std::int64_t recorded_count(const std::string& db) {
  if (!fs::exists(db)) return 0;
  try {
    return static_cast<std::int64_t>(Database::open(db).recorded().size());
  } catch (const StudyError&) {
    return 0;
  }
}

// Waits until at least `n` runs are recorded, then sends `sig`; returns false when the study
// ended first.
bool signal_after(pid_t pid, const std::string& db, std::int64_t n, int sig) {
  for (int i = 0; i < 6000; ++i) {
    if (recorded_count(db) >= n) {
      kill(pid, sig);
      return true;
    }
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

}  // namespace

TEST(Resume, KilledPartWayGoesOnWithNoRunLostOrRepeated) {
  HSRI3D_REQUIRE(fs::exists(HSRI3D_BINARY), "the hsri3d program is not built");
  const fs::path dir = make_study("kill");
  const std::string db = (dir / "killed.sqlite").string(), whole = (dir / "whole.sqlite").string();
  const pid_t pid = start(dir, db, 2);
  ASSERT_TRUE(signal_after(pid, db, 5, SIGKILL)) << "the study ended before it could be killed";
  EXPECT_EQ(wait_exit(pid), -SIGKILL);
  // What the killed study kept: whole, part of the runs, each with its wall time.
  std::map<std::int64_t, RunRow> kept;
  {
    const Database d = Database::open(db);
    EXPECT_TRUE(d.integrity_ok());
    for (const RunRow& r : d.rows())
      if (r.recorded) kept[r.run] = r;
  }
  EXPECT_GE(kept.size(), 5u);
  EXPECT_LT(kept.size(), static_cast<std::size_t>(kRuns)) << "killed after the end";
  // Started again: the recorded runs are kept as they were (not run again: their wall times
  // are the same), the others are run.
  EXPECT_EQ(wait_exit(start(dir, db, 2)), 0);
  {
    const Database d = Database::open(db);
    EXPECT_TRUE(d.integrity_ok());
    const auto rows = d.rows();
    ASSERT_EQ(rows.size(), static_cast<std::size_t>(kRuns));
    for (const RunRow& r : rows) {
      ASSERT_TRUE(r.recorded) << "run " << r.run;
      if (kept.count(r.run)) {
        EXPECT_EQ(r.wall_time, kept[r.run].wall_time) << "run " << r.run << " ran twice";
        EXPECT_EQ(r.responses, kept[r.run].responses);
      }
      const auto h = d.histories(r.run);
      ASSERT_EQ(h.size(), 1u);
      // 0.2 s at 5 ms; a run stopped by a fatal error keeps the print points it reached.
      if (r.status == "done") {
        EXPECT_EQ(h[0].time.size(), 41u);
      } else {
        EXPECT_LT(h[0].time.size(), 41u);
      }
    }
  }
  // Equal to a study that ran in one go, on one thread.
  EXPECT_EQ(wait_exit(start(dir, whole, 1)), 0);
  hsri3d::test::expect_same_runs(db, whole);
}

TEST(Resume, CtrlCStopsAfterTheRunsInFlight) {
  HSRI3D_REQUIRE(fs::exists(HSRI3D_BINARY), "the hsri3d program is not built");
  const fs::path dir = make_study("interrupt");
  const std::string db = (dir / "s.sqlite").string(), whole = (dir / "whole.sqlite").string();
  const pid_t pid = start(dir, db, 2);
  ASSERT_TRUE(signal_after(pid, db, 3, SIGINT)) << "the study ended before it could be stopped";
  EXPECT_EQ(wait_exit(pid), 130);
  const std::int64_t kept = recorded_count(db);
  EXPECT_LT(kept, kRuns);
  EXPECT_TRUE(Database::open(db).integrity_ok());
  std::ifstream log(dir / "log.txt");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("interrupted; the same command goes on where the study stopped"),
            std::string::npos)
      << text;
  EXPECT_EQ(wait_exit(start(dir, db, 2)), 0);
  EXPECT_EQ(wait_exit(start(dir, whole, 2)), 0);
  hsri3d::test::expect_same_runs(db, whole);
}
