// hsri3d study run|merge|export|report|status: studies of many runs into a results database
// (docs/studies.md). The engine (engine/hsri3d/study/) does the work; this file reads the
// command line, shows progress, and turns Ctrl-C into a clean stop.

#include <fmt/format.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "command.h"
#include "hsri3d/study/database.h"
#include "hsri3d/study/mpi.h"
#include "hsri3d/study/runner.h"
#include "hsri3d/study/study_file.h"
#include "hsri3d/study/study_report.h"
#include "study_progress.h"

namespace {

using namespace hsri3d::study;
namespace cli = hsri3d::cli;

std::atomic<bool> g_stop{false};

extern "C" void on_interrupt(int) {
  g_stop = true;
  // A second Ctrl-C ends the program at once (the database stays whole: WAL, transactions).
  std::signal(SIGINT, SIG_DFL);
}

Shard parse_shard(const std::string& text) {
  Shard s;
  char slash = 0;
  std::size_t used = 0;
  try {
    s.k = std::stoi(text, &used);
    if (used < text.size()) slash = text[used];
    s.n = std::stoi(text.substr(used + 1));
  } catch (const std::exception&) {
    slash = 0;
  }
  if (slash != '/' || s.n < 1 || s.k < 1 || s.k > s.n)
    cli::fail("--shard " + text + ": expected K/N with 1 <= K <= N, e.g. 3/10", cli::kExitBadInput);
  return s;
}

void study_run(const std::string& file, std::string db, int jobs, const std::string& shard_text) {
  const Shard shard = shard_text.empty() ? Shard{} : parse_shard(shard_text);
  if (db.empty()) db = default_database(file, shard);
  if (jobs < 0) cli::fail("--jobs must be 0 (every core) or more", cli::kExitBadInput);
  if (jobs == 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  PreparedStudy prepared;
  try {
    prepared = prepare_study(read_study_file(file));
  } catch (const StudyError& e) {
    cli::fail(e.what(), cli::kExitBadInput);
  }
  RunnerOptions options;
  options.jobs = jobs;
  options.shard = shard;
  options.stop = &g_stop;
  cli::StudyProgressBar bar(isatty(STDERR_FILENO) != 0);
  options.on_progress = [&bar](const Progress& p) { bar.show(p); };
  std::signal(SIGINT, on_interrupt);
  StudySummary summary;
  try {
    if (mpi_launched()) {
      const MpiSummary m = run_study_mpi(prepared, db, options);
      if (m.worker) return;  // rank 0 writes the database and says what was done
      summary = m.summary;
    } else {
      summary = run_study(prepared, db, options);
    }
  } catch (const StudyError& e) {
    bar.clear();
    cli::fail(e.what(), cli::kExitBadInput);
  }
  bar.clear();
  std::signal(SIGINT, SIG_DFL);
  std::cerr << db << ": " << summary.before + summary.done + summary.stopped + summary.failed
            << " of " << summary.total << " runs recorded ("
            << summary.done + summary.stopped + summary.failed << " now, in "
            << fmt::format("{:.1f}", summary.elapsed) << " s";
  if (summary.stopped) std::cerr << "; " << summary.stopped << " stopped by a fatal error";
  if (summary.failed) std::cerr << "; " << summary.failed << " failed";
  std::cerr << ")\n";
  if (summary.interrupted)
    cli::fail("interrupted; the same command goes on where the study stopped",
              cli::kExitInterrupted);
}

Database open_db(const std::string& path) {
  try {
    return Database::open(path);
  } catch (const StudyError& e) {
    cli::fail(e.what(), cli::kExitBadInput);
  }
}

void study_status(const std::string& path) {
  const Database db = open_db(path);
  const StudyInfo info = db.info();
  std::int64_t done = 0, stopped = 0, failed = 0, pending = 0;
  double wall = 0.0;
  for (const RunRow& r : db.rows()) {
    if (!r.recorded)
      ++pending;
    else if (r.status == "done")
      ++done;
    else if (r.status == "stopped")
      ++stopped;
    else
      ++failed;
    wall += r.wall_time;
  }
  std::cout << "study:      " << info.name << " (" << info.study_file << ")\n"
            << "base:       " << info.base_file << "\n"
            << "design:     " << info.design << ", " << info.runs_total << " runs";
  if (!info.shard.whole()) std::cout << "; shard " << info.shard.k << "/" << info.shard.n;
  std::cout << "\nparameters: ";
  for (std::size_t i = 0; i < info.parameters.size(); ++i)
    std::cout << (i ? ", " : "") << info.parameters[i].header();
  std::cout << "\nresponses:  ";
  for (std::size_t i = 0; i < info.responses.size(); ++i)
    std::cout << (i ? ", " : "") << info.responses[i].header();
  std::cout << "\nruns:       " << done + stopped + failed + pending
            << " in this database: " << done << " done, " << stopped
            << " stopped by a fatal error, " << failed << " failed, " << pending << " to run\n"
            << "run time:   " << fmt::format("{:.1f}", wall) << " s (sum of the runs' wall times)\n"
            << "made by:    " << info.generator << ", " << info.created << "\n";
}

void study_merge(const std::string& out, const std::vector<std::string>& inputs) {
  if (std::filesystem::exists(out))
    cli::fail(out + ": exists; merge writes a new database", cli::kExitBadInput);
  std::vector<Database> in;
  for (const auto& p : inputs) in.push_back(open_db(p));
  const StudyInfo first = in.front().info();
  for (std::size_t i = 1; i < in.size(); ++i) {
    const StudyInfo other = in[i].info();
    if (other.fingerprint != first.fingerprint)
      cli::fail(inputs[i] + ": a database of another study than " + inputs[0] + " (" +
                    other.study_file + " vs " + first.study_file + ")",
                cli::kExitBadInput);
  }
  StudyInfo merged = first;
  merged.shard = Shard{};
  const std::string temp = out + ".partial";
  std::filesystem::remove(temp);
  try {
    {
      Database db = Database::create(temp, merged);
      for (const Database& d : in) db.merge_from(d);
      db.seal();
      if (db.planned_count() != merged.runs_total)
        std::cerr << out << ": " << db.planned_count() << " of the study's " << merged.runs_total
                  << " runs are in the inputs (shards missing)\n";
    }
    std::filesystem::remove(temp + "-wal");
    std::filesystem::remove(temp + "-shm");
    std::filesystem::rename(temp, out);
  } catch (const StudyError& e) {
    std::filesystem::remove(temp);
    std::filesystem::remove(temp + "-wal");
    std::filesystem::remove(temp + "-shm");
    cli::fail(e.what(), cli::kExitBadInput);
  }
}

void study_report(const std::string& path, const std::string& html,
                  const std::vector<long long>& runs) {
  const Database db = open_db(path);
  StudyReportOptions options;
  options.generator = std::string("hsri3d ") + HSRI3D_VERSION;
  for (long long r : runs) options.run_reports.push_back(r);
  try {
    const StudyReportWritten written = write_study_report(db, html, options);
    if (!written.note.empty()) std::cerr << html << ": " << written.note << '\n';
    std::cerr << html << ": " << db.rows().size() << " runs; " << written.run_reports.size()
              << " run reports beside it\n";
  } catch (const StudyError& e) {
    cli::fail(e.what(), cli::kExitBadInput);
  } catch (const std::exception& e) {
    cli::fail(html + ": " + e.what(), cli::kExitFailure);
  }
}

const cli::RegisterCommand study_command(
    "study",
    "Studies: many runs of a base scenario or deck over a design of experiments, into a "
    "results database (docs/studies.md)",
    [](CLI::App* study) {
      study->require_subcommand(1);

      auto* run = study->add_subcommand(
          "run", "Run a study (all cores; resumable: the same command goes on where it stopped)");
      auto file = std::make_shared<std::string>();
      auto db = std::make_shared<std::string>();
      auto jobs = std::make_shared<int>(0);
      auto shard = std::make_shared<std::string>();
      run->add_option("STUDY", *file, "study file (YAML)")->required()->check(CLI::ExistingFile);
      run->add_option("--db", *db, "results database (default: STUDY with .sqlite)");
      run->add_option("--jobs,-j", *jobs, "threads (default 0: one per core)");
      run->add_option("--shard", *shard,
                      "run slice K of N into its own database (job arrays): K/N");
      run->callback([=] { study_run(*file, *db, *jobs, *shard); });

      auto* merge =
          study->add_subcommand("merge", "Join the databases of a study's shards into one");
      auto out = std::make_shared<std::string>();
      auto inputs = std::make_shared<std::vector<std::string>>();
      merge->add_option("OUT", *out, "the merged database (new)")->required();
      merge->add_option("IN", *inputs, "shard databases")->required()->check(CLI::ExistingFile);
      merge->callback([=] { study_merge(*out, *inputs); });

      auto* exp = study->add_subcommand("export", "Write the table of runs as CSV");
      auto edb = std::make_shared<std::string>();
      auto csv = std::make_shared<std::string>();
      exp->add_option("DB", *edb, "results database")->required()->check(CLI::ExistingFile);
      exp->add_option("-o,--output", *csv, "CSV file")->required();
      exp->callback([=] {
        const Database d = open_db(*edb);
        try {
          export_csv(d, *csv);
        } catch (const StudyError& e) {
          cli::fail(e.what(), cli::kExitFailure);
        }
      });

      auto* status = study->add_subcommand("status", "Say what a results database holds");
      auto sdb = std::make_shared<std::string>();
      status->add_option("DB", *sdb, "results database")->required()->check(CLI::ExistingFile);
      status->callback([=] { study_status(*sdb); });

      auto* rep = study->add_subcommand("report", "Write the study's HTML report");
      auto rdb = std::make_shared<std::string>();
      auto html = std::make_shared<std::string>();
      auto run_reports = std::make_shared<std::vector<long long>>();
      rep->add_option("DB", *rdb, "results database")->required()->check(CLI::ExistingFile);
      rep->add_option("-o,--output", *html, "HTML file")->required();
      rep->add_option(
          "--run-reports", *run_reports,
          "runs whose own reports are written beside it (FILE stem.runs/run-N.html) and "
          "linked; default: the lowest and highest run of each response");
      rep->callback([=] { study_report(*rdb, *html, *run_reports); });
    });

}  // namespace
