#pragma once
// Running a study (docs/studies.md): every run not yet in the database, on a pool of threads
// (each run builds its own Model and simulates it: simulation/simulate.h), the results written
// by one thread in batches, each batch one transaction. Resumable: runs already recorded are not
// run again. The results do not depend on the number of threads: a run's values come from the
// design alone and a run is a pure function of its Model.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hsri3d/study/database.h"
#include "hsri3d/study/design.h"
#include "hsri3d/study/study.h"
#include "hsri3d/study/variant.h"

namespace hsri3d::study {

struct Progress {
  std::int64_t done = 0;      // runs recorded (including those recorded before this start)
  std::int64_t total = 0;     // runs of the database (its shard)
  std::int64_t done_now = 0;  // recorded since this start
  double elapsed = 0.0;       // s since this start
};

struct RunnerOptions {
  int jobs = 1;
  Shard shard;
  // Called by the writing thread after every batch is committed.
  std::function<void(const Progress&)> on_progress;
  // When set to true, no new run is started; the runs in flight finish and are recorded.
  const std::atomic<bool>* stop = nullptr;
};

struct StudySummary {
  std::int64_t total = 0;                          // runs of the database
  std::int64_t before = 0;                         // recorded before this start
  std::int64_t done = 0, stopped = 0, failed = 0;  // recorded in this start
  bool interrupted = false;                        // stopped before every run was recorded
  double elapsed = 0.0;
};

// A study ready to run: its base read, its responses resolved, its runs planned.
struct PreparedStudy {
  Study study;
  std::unique_ptr<StudyBase> base;
  std::vector<PlannedRun> runs;  // the whole design
};
// Throws StudyError for bad input: the study, its base, its responses, its design.
PreparedStudy prepare_study(Study study);

// Checks that every run's Model compiles (a value outside its field's range is bad input:
// StudyError naming the parameter's line; nothing is run).
void check_runs(const PreparedStudy& prepared, const std::vector<PlannedRun>& runs, int jobs);

// One run: its Model, the simulation, the injury evaluation when needed, the responses and the
// requested time histories. Never throws: a fatal error of the run (Table 19) is a stopped run
// with its message, anything else a failed one. `workspace`: the thread's parsed copy of the
// base (StudyBase::Workspace, made at the first run of the thread when empty).
RunRecord execute_run(const PreparedStudy& prepared, const PlannedRun& run,
                      StudyBase::Workspace& workspace);

// The runs of `db` not yet recorded, in order.
std::vector<PlannedRun> pending_runs(const PreparedStudy& prepared, const Database& db,
                                     Shard shard);

// The database of a study file unless one is named (`hsri3d study run`, hsri3d.study): beside
// it, its extension replaced: study.yaml -> study.sqlite, shard K of N -> study-KofN.sqlite.
std::string default_database(const std::string& study_file, Shard shard);

// Runs every pending run of the study into the database at `db_path` (created when absent).
StudySummary run_study(const PreparedStudy& prepared, const std::string& db_path,
                       const RunnerOptions& options);

}  // namespace hsri3d::study
