#pragma once
// The results database of a study: one SQLite file (docs/studies.md "The database" documents
// the schema for sqlite3 and pandas). Write-ahead log and one transaction per batch of finished
// runs, so that a study killed at any moment leaves a whole database that holds every run
// recorded before, and none half.

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "hsri3d/study/design.h"
#include "hsri3d/study/study.h"

struct sqlite3;

namespace hsri3d::study {

inline constexpr const char* kDatabaseFormat = "hsri3d-study-db 1";

// A finished run as recorded.
struct RunRecord {
  std::int64_t run = 0;
  enum class Status { Done, Stopped, Failed };
  Status status = Status::Done;
  std::string message;                           // the fatal error (Table 19) or failure
  double wall_time = 0.0;                        // s
  std::optional<double> stop_time;               // s, a stopped run's last established time
  std::vector<std::optional<double>> responses;  // in the study's order
  struct History {
    long channel = 0;
    std::vector<double> time, value;
  };
  std::vector<History> histories;
};
const char* status_name(RunRecord::Status s);

// What the database says of its study.
struct StudyInfo {
  std::string name, fingerprint, design, study_file, study_text, base_file, base_text;
  std::string generator, created;
  std::int64_t runs_total = 0;  // runs of the whole design
  Shard shard;
  struct Column {
    std::string name, unit, definition;
    std::string header() const { return unit.empty() ? name : name + " [" + unit + "]"; }
  };
  std::vector<Column> parameters, responses;
};

// One run of the database with its values (responses absent until it is recorded).
struct RunRow {
  std::int64_t run = 0;
  std::int64_t design_row = 0;
  std::string design_role;
  std::vector<double> values;
  bool recorded = false;
  std::string status, message;
  double wall_time = 0.0;
  std::vector<std::optional<double>> responses;
};

class Database {
 public:
  // Opens an existing database (throws StudyError when it is none of ours).
  static Database open(const std::string& path, bool writable = false);
  // The database of `study` at `path`: created with its runs (those of `shard`) when the file
  // does not exist, else opened and checked to be of this study and shard (StudyError when not).
  static Database for_study(const std::string& path, const Study& study,
                            const std::vector<PlannedRun>& all_runs, Shard shard);
  // Creates an empty database with the schema and these study rows, at a temporary name that is
  // renamed once the file is whole (for_study, merge). Until then nothing is synced to the disk
  // (synchronous OFF: a file that is not whole is never renamed, and is made again); seal()
  // folds the log into the file and syncs it once, before the rename.
  static Database create(const std::string& path, const StudyInfo& info);
  void seal() const;

  Database(Database&&) noexcept;
  Database& operator=(Database&&) noexcept;
  Database(const Database&) = delete;
  ~Database();

  const std::string& path() const { return path_; }
  StudyInfo info() const;
  std::set<std::int64_t> recorded() const;  // runs with a row in `runs`
  std::int64_t planned_count() const;       // runs of this database (its shard)
  // Records finished runs in one transaction (a run already recorded is an error).
  void record(const std::vector<RunRecord>& batch);
  std::vector<RunRow> rows() const;
  std::vector<RunRecord::History> histories(std::int64_t run) const;
  // Copies every planned and recorded run of `other` (same study) into this one, in one
  // transaction; a run both hold is an error naming it.
  void merge_from(const Database& other);
  bool integrity_ok() const;  // PRAGMA integrity_check
  // A PRAGMA's value on this connection ("journal_mode" -> "wal", "synchronous" -> "1").
  std::string setting(const std::string& pragma) const;

  void exec(const std::string& sql) const;

 private:
  // What record() writes with, made at its first call and kept: the response names and the
  // three INSERT statements. Read and prepared at every batch they were half of the writing
  // thread's time (0.18 of 0.40 ms a run), which on 2 cores the workers' runs share.
  struct RecordStatements;

  explicit Database(std::string path, sqlite3* db);
  void create_schema(const StudyInfo& info);  // with synchronous OFF
  void close();                               // the statements, then the connection
  std::string path_;
  sqlite3* db_ = nullptr;
  std::unique_ptr<RecordStatements> record_;
};

// Writes the run table (one row per run: parameters and responses, named as in the study file
// with their units) as CSV.
void export_csv(const Database& db, const std::string& path);

}  // namespace hsri3d::study
