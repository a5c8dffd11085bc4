// The results database (database.h; schema in docs/studies.md).

#include "hsri3d/study/database.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sqlite3.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>

#include "hsri3d/output/channels.h"

namespace hsri3d::study {

namespace {

class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s_, nullptr) != SQLITE_OK)
      throw StudyError(std::string("database: ") + sqlite3_errmsg(db) + " (in: " + sql + ")");
  }
  ~Statement() { sqlite3_finalize(s_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, std::int64_t v) {
    sqlite3_bind_int64(s_, i, v);
    return *this;
  }
  Statement& bind(int i, double v) {
    sqlite3_bind_double(s_, i, v);
    return *this;
  }
  Statement& bind(int i, const std::string& v) {
    sqlite3_bind_text(s_, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind(int i, std::optional<double> v) {
    if (v && std::isfinite(*v))
      sqlite3_bind_double(s_, i, *v);
    else
      sqlite3_bind_null(s_, i);
    return *this;
  }
  Statement& bind_blob(int i, const std::vector<double>& v) {
    sqlite3_bind_blob(s_, i, v.data(), static_cast<int>(v.size() * sizeof(double)),
                      SQLITE_TRANSIENT);
    return *this;
  }
  bool step() {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw StudyError(std::string("database: ") + sqlite3_errmsg(db_));
  }
  void run() {
    step();
    reset();
  }
  // Ready to run again, its values unbound (a statement kept for the next batch, after a step
  // that threw too).
  void reset() {
    sqlite3_reset(s_);
    sqlite3_clear_bindings(s_);
  }
  std::int64_t integer(int c) const { return sqlite3_column_int64(s_, c); }
  double real(int c) const { return sqlite3_column_double(s_, c); }
  bool null(int c) const { return sqlite3_column_type(s_, c) == SQLITE_NULL; }
  std::string text(int c) const {
    const auto* t = sqlite3_column_text(s_, c);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
  std::vector<double> blob(int c) const {
    const auto* b = static_cast<const double*>(sqlite3_column_blob(s_, c));
    const auto n = static_cast<std::size_t>(sqlite3_column_bytes(s_, c)) / sizeof(double);
    return b ? std::vector<double>(b, b + n) : std::vector<double>{};
  }

 private:
  sqlite3* db_;
  sqlite3_stmt* s_ = nullptr;
};

// NORMAL: in WAL mode a commit survives the program being killed (the log is in the file
// system); only a power cut may lose the last commits, never corrupt the file.
constexpr const char* kSynchronous = "PRAGMA synchronous = NORMAL";

sqlite3* open_file(const std::string& path, int flags) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, flags, nullptr) != SQLITE_OK) {
    const std::string why = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    throw StudyError(path + ": cannot open the database: " + why);
  }
  sqlite3_busy_timeout(db, 10000);
  return db;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string quoted_identifier(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

const char* status_name(RunRecord::Status s) {
  switch (s) {
    case RunRecord::Status::Done:
      return "done";
    case RunRecord::Status::Stopped:
      return "stopped";
    case RunRecord::Status::Failed:
      return "failed";
  }
  return "";
}

// The INSERTs of record(), prepared once for the connection.
struct Database::RecordStatements {
  explicit RecordStatements(sqlite3* db)
      : run(db, "INSERT INTO runs VALUES (?, ?, ?, ?, ?)"),
        result(db, "INSERT INTO results VALUES (?, ?, ?)"),
        history(db, "INSERT INTO time_histories VALUES (?, ?, ?, ?, ?, ?)") {}
  Statement run, result, history;
  std::vector<std::string> response_names;  // in the study's order
};

Database::Database(std::string path, sqlite3* db) : path_(std::move(path)), db_(db) {}
Database::Database(Database&& o) noexcept
    : path_(std::move(o.path_)), db_(o.db_), record_(std::move(o.record_)) {
  o.db_ = nullptr;
}
Database& Database::operator=(Database&& o) noexcept {
  if (this != &o) {
    close();
    path_ = std::move(o.path_);
    db_ = o.db_;
    record_ = std::move(o.record_);
    o.db_ = nullptr;
  }
  return *this;
}
Database::~Database() { close(); }

void Database::close() {
  record_.reset();  // a statement not finalized would keep the connection open
  sqlite3_close(db_);
  db_ = nullptr;
}

void Database::exec(const std::string& sql) const {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string why = err ? err : "error";
    sqlite3_free(err);
    throw StudyError(path_ + ": database: " + why);
  }
}

Database Database::open(const std::string& path, bool writable) {
  if (!std::filesystem::is_regular_file(path)) throw StudyError(path + ": no such file");
  Database db(path, open_file(path, writable ? SQLITE_OPEN_READWRITE : SQLITE_OPEN_READONLY));
  try {
    Statement s(db.db_, "SELECT value FROM study WHERE key = 'format'");
    if (!s.step() || s.text(0) != kDatabaseFormat) throw StudyError("");
  } catch (const StudyError&) {
    throw StudyError(path + ": not a study database of hsri3d (" + kDatabaseFormat + ")");
  }
  // A connection's own setting (the file keeps only the journal mode): without it each run's
  // commit synced the log to the disk (SQLite's default, FULL), 60 syncs of 1-30 ms here for a
  // 96-run study, on the thread that writes the database.
  if (writable) db.exec(kSynchronous);
  return db;
}

void Database::create_schema(const StudyInfo& info) {
  exec("PRAGMA synchronous = OFF");  // until seal()
  exec("PRAGMA journal_mode = WAL");
  exec(R"(BEGIN;
CREATE TABLE study (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE parameters (position INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE,
  unit TEXT NOT NULL, definition TEXT NOT NULL);
CREATE TABLE responses (position INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE,
  unit TEXT NOT NULL, definition TEXT NOT NULL);
CREATE TABLE design_runs (run INTEGER PRIMARY KEY, design_row INTEGER NOT NULL,
  design_role TEXT NOT NULL);
CREATE TABLE design (run INTEGER NOT NULL REFERENCES design_runs(run),
  parameter TEXT NOT NULL REFERENCES parameters(name), value REAL NOT NULL,
  PRIMARY KEY (run, parameter)) WITHOUT ROWID;
CREATE TABLE runs (run INTEGER PRIMARY KEY REFERENCES design_runs(run),
  status TEXT NOT NULL CHECK (status IN ('done', 'stopped', 'failed')),
  message TEXT NOT NULL, wall_time REAL NOT NULL, stop_time REAL);
CREATE TABLE results (run INTEGER NOT NULL REFERENCES runs(run),
  response TEXT NOT NULL REFERENCES responses(name), value REAL,
  PRIMARY KEY (run, response)) WITHOUT ROWID;
CREATE TABLE time_histories (run INTEGER NOT NULL REFERENCES runs(run), channel INTEGER NOT NULL,
  name TEXT NOT NULL, unit TEXT NOT NULL, time BLOB NOT NULL, value BLOB NOT NULL,
  PRIMARY KEY (run, channel)) WITHOUT ROWID;
COMMIT;)");
  exec("BEGIN");
  {
    Statement s(db_, "INSERT INTO study (key, value) VALUES (?, ?)");
    const std::vector<std::pair<std::string, std::string>> rows = {
        {"format", kDatabaseFormat},
        {"name", info.name},
        {"fingerprint", info.fingerprint},
        {"design", info.design},
        {"study_file", info.study_file},
        {"study_text", info.study_text},
        {"base_file", info.base_file},
        {"base_text", info.base_text},
        {"runs_total", std::to_string(info.runs_total)},
        {"shard", fmt::format("{}/{}", info.shard.k, info.shard.n)},
        {"generator", info.generator},
        {"created", info.created.empty() ? utc_now() : info.created}};
    for (const auto& [k, v] : rows) s.bind(1, k).bind(2, v).run();
    Statement p(db_, "INSERT INTO parameters VALUES (?, ?, ?, ?)");
    for (std::size_t i = 0; i < info.parameters.size(); ++i)
      p.bind(1, static_cast<std::int64_t>(i + 1))
          .bind(2, info.parameters[i].name)
          .bind(3, info.parameters[i].unit)
          .bind(4, info.parameters[i].definition)
          .run();
    Statement r(db_, "INSERT INTO responses VALUES (?, ?, ?, ?)");
    for (std::size_t i = 0; i < info.responses.size(); ++i)
      r.bind(1, static_cast<std::int64_t>(i + 1))
          .bind(2, info.responses[i].name)
          .bind(3, info.responses[i].unit)
          .bind(4, info.responses[i].definition)
          .run();
  }
  // One row per run with a column for each parameter and response ("name [unit]"): what
  // `study export` writes and what pandas reads with read_sql("SELECT * FROM run_table", ...).
  std::string view = "CREATE VIEW run_table AS SELECT d.run AS run, r.status AS status";
  for (const auto& p : info.parameters)
    view += fmt::format(", (SELECT value FROM design WHERE run = d.run AND parameter = '{}') AS {}",
                        p.name, quoted_identifier(p.header()));
  for (const auto& p : info.responses)
    view += fmt::format(", (SELECT value FROM results WHERE run = d.run AND response = '{}') AS {}",
                        p.name, quoted_identifier(p.header()));
  view +=
      ", r.message AS message, r.wall_time AS \"wall_time [s]\" FROM design_runs d LEFT JOIN runs "
      "r ON r.run = d.run ORDER BY d.run";
  exec(view);
  exec("COMMIT");
}

void Database::seal() const {
  // The log folded into the file (the -wal file keeps the temporary name), then the file synced
  // once: a file renamed to a database's name is whole on the disk, even after a power cut.
  exec("PRAGMA wal_checkpoint(TRUNCATE)");
  const int fd = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
  const bool synced = fd >= 0 && ::fsync(fd) == 0;
  if (fd >= 0) ::close(fd);
  if (!synced) throw StudyError(path_ + ": cannot sync the database to the disk");
}

Database Database::create(const std::string& path, const StudyInfo& info) {
  Database db(path, open_file(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE));
  db.create_schema(info);
  return db;
}

Database Database::for_study(const std::string& path, const Study& study,
                             const std::vector<PlannedRun>& all_runs, Shard shard) {
  const std::string fingerprint = study_fingerprint(study);
  const std::string shard_text = fmt::format("{}/{}", shard.k, shard.n);
  if (std::filesystem::exists(path)) {
    Database db = open(path, true);
    const StudyInfo info = db.info();
    if (info.fingerprint != fingerprint)
      throw StudyError(path + ": the database is of another study (" + info.study_file + ", " +
                       info.created +
                       "), or the study file or its base changed since; give "
                       "another --db or remove it");
    if (info.shard.k != shard.k || info.shard.n != shard.n)
      throw StudyError(fmt::format("{}: the database holds shard {}/{}, not {}", path, info.shard.k,
                                   info.shard.n, shard_text));
    return db;
  }
  // Made whole under a temporary name and renamed, so that a database at `path` always has its
  // schema and its design.
  const std::string temp = path + ".partial";
  std::filesystem::remove(temp);
  std::filesystem::remove(temp + "-wal");
  std::filesystem::remove(temp + "-shm");
  StudyInfo info;
  info.name = study.name;
  info.fingerprint = fingerprint;
  info.design = design_name(study.design.kind);
  info.study_file = study.file;
  info.study_text = study.file_text;
  info.base_file = study.base_path;
  info.base_text = study.base_text;
  info.runs_total = static_cast<std::int64_t>(all_runs.size());
  info.shard = shard;
  info.generator = std::string("hsri3d ") + HSRI3D_VERSION;
  for (const Parameter& p : study.parameters) {
    std::string def;
    if (p.kind == Parameter::Kind::PulseAmplitude) def = "pulse_scale: amplitude";
    if (p.kind == Parameter::Kind::PulseTime) def = "pulse_scale: time";
    for (const auto& path : p.paths) def += (def.empty() ? "" : ", ") + path;
    info.parameters.push_back({p.name, p.unit, def});
  }
  for (const Response& r : study.responses)
    info.responses.push_back({r.name, r.unit, r.definition});
  {
    Database db = create(temp, info);
    db.exec("BEGIN");
    Statement dr(db.db_, "INSERT INTO design_runs VALUES (?, ?, ?)");
    Statement dv(db.db_, "INSERT INTO design VALUES (?, ?, ?)");
    for (const PlannedRun& r : shard_runs(all_runs, shard)) {
      dr.bind(1, r.number).bind(2, r.design_row).bind(3, r.design_role).run();
      for (std::size_t j = 0; j < r.values.size(); ++j)
        dv.bind(1, r.number).bind(2, study.parameters[j].name).bind(3, r.values[j]).run();
    }
    db.exec("COMMIT");
    db.seal();
  }
  std::filesystem::remove(temp + "-wal");
  std::filesystem::remove(temp + "-shm");
  std::filesystem::rename(temp, path);
  return open(path, true);
}

StudyInfo Database::info() const {
  StudyInfo info;
  std::map<std::string, std::string> kv;
  {
    Statement s(db_, "SELECT key, value FROM study");
    while (s.step()) kv[s.text(0)] = s.text(1);
  }
  info.name = kv["name"];
  info.fingerprint = kv["fingerprint"];
  info.design = kv["design"];
  info.study_file = kv["study_file"];
  info.study_text = kv["study_text"];
  info.base_file = kv["base_file"];
  info.base_text = kv["base_text"];
  info.generator = kv["generator"];
  info.created = kv["created"];
  info.runs_total = std::atoll(kv["runs_total"].c_str());
  std::sscanf(kv["shard"].c_str(), "%d/%d", &info.shard.k, &info.shard.n);
  for (const char* table : {"parameters", "responses"}) {
    Statement s(db_, fmt::format("SELECT name, unit, definition FROM {} ORDER BY position", table));
    auto& out = std::string(table) == "parameters" ? info.parameters : info.responses;
    while (s.step()) out.push_back({s.text(0), s.text(1), s.text(2)});
  }
  return info;
}

std::set<std::int64_t> Database::recorded() const {
  std::set<std::int64_t> out;
  Statement s(db_, "SELECT run FROM runs");
  while (s.step()) out.insert(s.integer(0));
  return out;
}

std::int64_t Database::planned_count() const {
  Statement s(db_, "SELECT count(*) FROM design_runs");
  s.step();
  return s.integer(0);
}

void Database::record(const std::vector<RunRecord>& batch) {
  if (batch.empty()) return;
  if (!record_) {
    auto made = std::make_unique<RecordStatements>(db_);
    for (const auto& r : info().responses) made->response_names.push_back(r.name);
    record_ = std::move(made);
  }
  Statement& r = record_->run;
  Statement& v = record_->result;
  Statement& h = record_->history;
  const std::vector<std::string>& names = record_->response_names;
  exec("BEGIN IMMEDIATE");
  try {
    for (const RunRecord& rec : batch) {
      r.bind(1, rec.run)
          .bind(2, std::string(status_name(rec.status)))
          .bind(3, rec.message)
          .bind(4, rec.wall_time)
          .bind(5, rec.stop_time)
          .run();
      for (std::size_t i = 0; i < rec.responses.size() && i < names.size(); ++i)
        v.bind(1, rec.run).bind(2, names[i]).bind(3, rec.responses[i]).run();
      for (const auto& hist : rec.histories) {
        h.bind(1, rec.run).bind(2, static_cast<std::int64_t>(hist.channel));
        const auto ch = channels::find_channel(hist.channel);
        h.bind(3, ch ? ch->key : std::to_string(hist.channel)).bind(4, ch ? ch->unit : "");
        h.bind_blob(5, hist.time).bind_blob(6, hist.value).run();
      }
    }
  } catch (...) {
    for (Statement* st : {&r, &v, &h}) st->reset();
    exec("ROLLBACK");
    throw;
  }
  exec("COMMIT");
}

std::vector<RunRow> Database::rows() const {
  const StudyInfo inf = info();
  std::vector<RunRow> out;
  std::map<std::int64_t, std::size_t> index;
  {
    Statement s(db_,
                "SELECT d.run, d.design_row, d.design_role, r.status, r.message, r.wall_time "
                "FROM design_runs d LEFT JOIN runs r ON r.run = d.run ORDER BY d.run");
    while (s.step()) {
      RunRow row;
      row.run = s.integer(0);
      row.design_row = s.integer(1);
      row.design_role = s.text(2);
      row.recorded = !s.null(3);
      row.status = s.text(3);
      row.message = s.text(4);
      row.wall_time = s.real(5);
      row.values.assign(inf.parameters.size(), 0.0);
      row.responses.assign(inf.responses.size(), std::nullopt);
      index[row.run] = out.size();
      out.push_back(std::move(row));
    }
  }
  std::map<std::string, std::size_t> par, res;
  for (std::size_t i = 0; i < inf.parameters.size(); ++i) par[inf.parameters[i].name] = i;
  for (std::size_t i = 0; i < inf.responses.size(); ++i) res[inf.responses[i].name] = i;
  {
    Statement s(db_, "SELECT run, parameter, value FROM design");
    while (s.step()) out[index.at(s.integer(0))].values[par.at(s.text(1))] = s.real(2);
  }
  {
    Statement s(db_, "SELECT run, response, value FROM results");
    while (s.step())
      if (!s.null(2)) out[index.at(s.integer(0))].responses[res.at(s.text(1))] = s.real(2);
  }
  return out;
}

std::vector<RunRecord::History> Database::histories(std::int64_t run) const {
  std::vector<RunRecord::History> out;
  Statement s(db_,
              "SELECT channel, time, value FROM time_histories WHERE run = ? ORDER BY channel");
  s.bind(1, run);
  while (s.step()) out.push_back({static_cast<long>(s.integer(0)), s.blob(1), s.blob(2)});
  return out;
}

void Database::merge_from(const Database& other) {
  exec("ATTACH DATABASE " + quoted_identifier(other.path_) + " AS other");
  try {
    exec("BEGIN IMMEDIATE");
    {
      Statement dup(db_,
                    "SELECT d.run FROM other.design_runs d JOIN design_runs m ON m.run = d.run "
                    "LIMIT 1");
      if (dup.step())
        throw StudyError(fmt::format("{}: run {} is also in another input (shards overlap)",
                                     other.path_, dup.integer(0)));
    }
    exec("INSERT INTO design_runs SELECT * FROM other.design_runs");
    exec("INSERT INTO design SELECT * FROM other.design");
    exec("INSERT INTO runs SELECT * FROM other.runs");
    exec("INSERT INTO results SELECT * FROM other.results");
    exec("INSERT INTO time_histories SELECT * FROM other.time_histories");
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    exec("DETACH DATABASE other");
    throw;
  }
  exec("DETACH DATABASE other");
}

std::string Database::setting(const std::string& pragma) const {
  Statement s(db_, "PRAGMA " + pragma);
  return s.step() ? s.text(0) : std::string();
}

bool Database::integrity_ok() const {
  Statement s(db_, "PRAGMA integrity_check");
  return s.step() && s.text(0) == "ok";
}

namespace {

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

void export_csv(const Database& db, const std::string& path) {
  const StudyInfo inf = db.info();
  const std::string temp = path + ".partial";
  {
    std::ofstream out(temp, std::ios::binary);
    if (!out) throw StudyError(path + ": cannot write");
    out << "run,status";
    for (const auto& p : inf.parameters) out << ',' << csv_cell(p.header());
    for (const auto& r : inf.responses) out << ',' << csv_cell(r.header());
    out << ",message,wall_time [s]\n";
    for (const RunRow& row : db.rows()) {
      out << row.run << ',' << (row.recorded ? row.status : "pending");
      // Shortest text that reads back as the same double (bit for bit).
      for (double v : row.values) out << ',' << fmt::format("{}", v);
      for (const auto& v : row.responses) out << ',' << (v ? fmt::format("{}", *v) : "");
      out << ',' << csv_cell(row.message) << ','
          << (row.recorded ? fmt::format("{:.6f}", row.wall_time) : "") << '\n';
    }
    if (!out.flush()) throw StudyError(path + ": cannot write");
  }
  std::filesystem::rename(temp, path);
}

}  // namespace hsri3d::study
