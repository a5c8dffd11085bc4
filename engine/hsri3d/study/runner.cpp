// Running a study on a pool of threads into its database (runner.h).

#include "hsri3d/study/runner.h"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <mutex>
#include <thread>

#include "hsri3d/injury/injury.h"
#include "hsri3d/output/channels.h"
#include "hsri3d/simulation/simulate.h"
#include "hsri3d/study/responses.h"

namespace hsri3d::study {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Runs `work(i, workspace)` for i in [0, n) on `jobs` threads, each taking the next index, each
// with its own parsed copy of the study's base (made at the thread's first run); stops taking
// new ones once `stop` is set.
template <class Stop, class Work>
void parallel_for(std::size_t n, int jobs, Stop&& stop, Work&& work) {
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    StudyBase::Workspace workspace;
    for (;;) {
      if (stop()) return;
      const std::size_t i = next.fetch_add(1);
      if (i >= n) return;
      work(i, workspace);
    }
  };
  std::vector<std::thread> pool;
  const int threads =
      std::max(1, std::min<int>(jobs, static_cast<int>(std::max<std::size_t>(n, 1))));
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
}

}  // namespace

PreparedStudy prepare_study(Study study) {
  PreparedStudy p;
  p.base = std::make_unique<StudyBase>(study);
  for (Response& r : study.responses) resolve_response(r, p.base->base_model());
  p.runs = plan_runs(study);
  p.study = std::move(study);
  return p;
}

void check_runs(const PreparedStudy& prepared, const std::vector<PlannedRun>& runs, int jobs) {
  // The first bad run in the design's order is reported, whatever the number of threads.
  std::mutex m;
  std::size_t first_bad = runs.size();
  std::string message;
  parallel_for(
      runs.size(), jobs, [] { return false; },
      [&](std::size_t i, StudyBase::Workspace& workspace) {
        {
          std::lock_guard<std::mutex> lock(m);
          if (i > first_bad) return;
        }
        try {
          (void)prepared.base->model_for(runs[i].values, workspace);
        } catch (const StudyError& e) {
          std::lock_guard<std::mutex> lock(m);
          if (i < first_bad) {
            first_bad = i;
            message = std::string(e.what()) + " (run " + std::to_string(runs[i].number) + ")";
          }
        }
      });
  if (first_bad < runs.size()) throw StudyError(message);
}

RunRecord execute_run(const PreparedStudy& prepared, const PlannedRun& run,
                      StudyBase::Workspace& workspace) {
  const Clock::time_point t0 = Clock::now();
  RunRecord rec;
  rec.run = run.number;
  rec.responses.assign(prepared.study.responses.size(), std::nullopt);
  try {
    const Model model = prepared.base->model_for(run.values, workspace);
    RunOptions options;
    const bool injury = needs_injury(prepared.study.responses);
    options.record_steps = injury;
    const RunResult result = simulate(model, options);
    for (long number : prepared.study.time_history_channels) {
      const auto ch = channels::find_channel(number);
      RunRecord::History h;
      h.channel = number;
      for (const PrintPoint& p : result.points) {
        h.time.push_back(p.time);
        h.value.push_back(channels::channel_value(*ch, p, result.model));
      }
      rec.histories.push_back(std::move(h));
    }
    if (!result.completed) {
      rec.status = RunRecord::Status::Stopped;
      rec.message = result.stop_reason;
      rec.stop_time = result.stop_time;
    } else {
      std::optional<InjuryReport> report;
      if (injury) report = evaluate_injury(result, injury_options(prepared.study.responses));
      rec.responses =
          evaluate_responses(prepared.study.responses, result, report ? &*report : nullptr);
    }
  } catch (const std::exception& e) {
    rec.status = RunRecord::Status::Failed;
    rec.message = e.what();
    rec.histories.clear();
  }
  rec.wall_time = seconds_since(t0);
  return rec;
}

std::vector<PlannedRun> pending_runs(const PreparedStudy& prepared, const Database& db,
                                     Shard shard) {
  const std::set<std::int64_t> done = db.recorded();
  std::vector<PlannedRun> out;
  for (const PlannedRun& r : shard_runs(prepared.runs, shard))
    if (!done.count(r.number)) out.push_back(r);
  return out;
}

StudySummary run_study(const PreparedStudy& prepared, const std::string& db_path,
                       const RunnerOptions& options) {
  // Bad values are found before the database is made or a run is started.
  const bool resumed = std::filesystem::exists(db_path);
  if (!resumed) check_runs(prepared, shard_runs(prepared.runs, options.shard), options.jobs);
  Database db = Database::for_study(db_path, prepared.study, prepared.runs, options.shard);
  const std::vector<PlannedRun> todo = pending_runs(prepared, db, options.shard);
  if (resumed) check_runs(prepared, todo, options.jobs);

  StudySummary summary;
  summary.total = db.planned_count();
  summary.before = summary.total - static_cast<std::int64_t>(todo.size());
  const Clock::time_point t0 = Clock::now();

  // Workers hand finished runs to this thread, which alone writes the database.
  std::mutex m;
  std::condition_variable ready;
  std::deque<RunRecord> finished;
  bool workers_done = false;
  std::atomic<bool> abort{false};  // the database cannot be written: start no more runs
  auto stop = [&] { return abort.load() || (options.stop && options.stop->load()); };
  std::thread computing([&] {
    parallel_for(todo.size(), options.jobs, stop, [&](std::size_t i, StudyBase::Workspace& w) {
      RunRecord rec = execute_run(prepared, todo[i], w);
      std::lock_guard<std::mutex> lock(m);
      finished.push_back(std::move(rec));
      ready.notify_one();
    });
    std::lock_guard<std::mutex> lock(m);
    workers_done = true;
    ready.notify_one();
  });
  std::int64_t recorded = 0;
  std::exception_ptr failure;
  // The finished runs are committed together, at most one commit per kCommitInterval (and at
  // once when the workers are done): a commit costs this thread about 0.1 ms whatever its size,
  // time that on 2 cores the runs share. A run finished but not yet committed when the study is
  // killed is made again when it is resumed, as one in flight is.
  constexpr auto kCommitInterval = std::chrono::milliseconds(50);
  Clock::time_point last_commit = Clock::now() - kCommitInterval;
  for (;;) {
    std::vector<RunRecord> batch;
    {
      std::unique_lock<std::mutex> lock(m);
      ready.wait(lock, [&] { return !finished.empty() || workers_done; });
      ready.wait_until(lock, last_commit + kCommitInterval, [&] { return workers_done; });
      last_commit = Clock::now();
      while (!finished.empty()) {
        batch.push_back(std::move(finished.front()));
        finished.pop_front();
      }
      if (batch.empty() && workers_done) break;
    }
    if (failure) continue;  // drain the workers; the first failure is thrown after them
    try {
      db.record(batch);
    } catch (...) {
      failure = std::current_exception();
      abort = true;
      continue;
    }
    for (const RunRecord& r : batch) {
      if (r.status == RunRecord::Status::Done) ++summary.done;
      if (r.status == RunRecord::Status::Stopped) ++summary.stopped;
      if (r.status == RunRecord::Status::Failed) ++summary.failed;
    }
    recorded += static_cast<std::int64_t>(batch.size());
    if (options.on_progress)
      options.on_progress(
          Progress{summary.before + recorded, summary.total, recorded, seconds_since(t0)});
  }
  computing.join();
  if (failure) std::rethrow_exception(failure);
  summary.elapsed = seconds_since(t0);
  summary.interrupted = summary.before + recorded < summary.total;
  return summary;
}

std::string default_database(const std::string& study_file, Shard shard) {
  std::filesystem::path p(study_file);
  p.replace_extension();
  std::string s = p.string();
  if (!shard.whole()) s += "-" + std::to_string(shard.k) + "of" + std::to_string(shard.n);
  return s + ".sqlite";
}

}  // namespace hsri3d::study
