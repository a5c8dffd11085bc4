// Studies over MPI ranks (mpi.h). Built without MPI, a launch by mpirun is refused (each rank
// would run the whole study into the same database).

#include "hsri3d/study/mpi.h"

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#ifdef HSRI3D_HAVE_MPI
#include "hsri3d/optional/mpi_library.h"
#endif

namespace hsri3d::study {

bool mpi_built() {
#ifdef HSRI3D_HAVE_MPI
  return true;
#else
  return false;
#endif
}

bool mpi_launched() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
    if (const char* v = std::getenv(name); v && std::atoi(v) > 1) return true;
  return false;
}

#ifndef HSRI3D_HAVE_MPI

MpiSummary run_study_mpi(const PreparedStudy&, const std::string&, const RunnerOptions&) {
  throw StudyError(
      "started by an MPI launcher, but this hsri3d was built without MPI (HSRI3D_MPI; install "
      "libopenmpi-dev and build again), so every rank would run the whole study");
}

#else

namespace {

constexpr int kTagRun = 1;     // rank 0 -> worker: the run number to make, -1 for no more
constexpr int kTagRecord = 2;  // worker -> rank 0: a finished run's record

// A RunRecord as bytes (the ranks run the same program on the same kind of machine).
class Bytes {
 public:
  std::vector<char> data;
  std::size_t at = 0;
  template <class T>
  void put(const T& v) {
    const char* p = reinterpret_cast<const char*>(&v);
    data.insert(data.end(), p, p + sizeof(T));
  }
  void put(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    data.insert(data.end(), s.begin(), s.end());
  }
  void put(const std::vector<double>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    for (double x : v) put(x);
  }
  template <class T>
  T get() {
    T v;
    std::memcpy(&v, data.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    std::string s(data.data() + at, n);
    at += n;
    return s;
  }
  std::vector<double> get_doubles() {
    std::vector<double> v(get<std::uint64_t>());
    for (double& x : v) x = get<double>();
    return v;
  }
};

Bytes pack(const RunRecord& r) {
  Bytes b;
  b.put(r.run);
  b.put(static_cast<int>(r.status));
  b.put(r.message);
  b.put(r.wall_time);
  b.put(static_cast<char>(r.stop_time.has_value()));
  b.put(r.stop_time.value_or(0.0));
  b.put(static_cast<std::uint64_t>(r.responses.size()));
  for (const auto& v : r.responses) {
    b.put(static_cast<char>(v.has_value()));
    b.put(v.value_or(0.0));
  }
  b.put(static_cast<std::uint64_t>(r.histories.size()));
  for (const auto& h : r.histories) {
    b.put(static_cast<std::int64_t>(h.channel));
    b.put(h.time);
    b.put(h.value);
  }
  return b;
}

RunRecord unpack(Bytes& b) {
  RunRecord r;
  r.run = b.get<std::int64_t>();
  r.status = static_cast<RunRecord::Status>(b.get<int>());
  r.message = b.get_string();
  r.wall_time = b.get<double>();
  const bool stopped = b.get<char>();
  const double stop = b.get<double>();
  if (stopped) r.stop_time = stop;
  r.responses.resize(b.get<std::uint64_t>());
  for (auto& v : r.responses) {
    const bool has = b.get<char>();
    const double x = b.get<double>();
    if (has) v = x;
  }
  r.histories.resize(b.get<std::uint64_t>());
  for (auto& h : r.histories) {
    h.channel = static_cast<long>(b.get<std::int64_t>());
    h.time = b.get_doubles();
    h.value = b.get_doubles();
  }
  return r;
}

// Rank 0's outcome of the preparation, sent to every rank: "" or the bad input's message.
void share_error(std::string& message) {
  std::uint64_t n = message.size();
  MPI_Bcast(&n, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  message.resize(n);
  MPI_Bcast(message.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
}

struct Finalize {
  ~Finalize() { MPI_Finalize(); }
};

StudySummary writer(const PreparedStudy& prepared, const std::string& db_path,
                    const RunnerOptions& options, int ranks) {
  using Clock = std::chrono::steady_clock;
  std::string error;
  std::optional<Database> db;
  std::vector<PlannedRun> todo;
  try {
    const bool resumed = std::filesystem::exists(db_path);
    if (!resumed) check_runs(prepared, shard_runs(prepared.runs, options.shard), options.jobs);
    db.emplace(Database::for_study(db_path, prepared.study, prepared.runs, options.shard));
    todo = pending_runs(prepared, *db, options.shard);
    if (resumed) check_runs(prepared, todo, options.jobs);
  } catch (const StudyError& e) {
    error = e.what();
  }
  share_error(error);
  if (!error.empty()) throw StudyError(error);

  StudySummary summary;
  summary.total = db->planned_count();
  summary.before = summary.total - static_cast<std::int64_t>(todo.size());
  const Clock::time_point t0 = Clock::now();
  std::size_t next = 0;
  auto hand_out = [&](int rank) {
    std::int64_t number = -1;
    if (next < todo.size() && !(options.stop && options.stop->load())) number = todo[next++].number;
    MPI_Send(&number, 1, MPI_INT64_T, rank, kTagRun, MPI_COMM_WORLD);
    return number >= 0;
  };
  int busy = 0;
  for (int rank = 1; rank < ranks; ++rank) busy += hand_out(rank) ? 1 : 0;
  std::int64_t recorded = 0;
  while (busy > 0) {
    MPI_Status status;
    MPI_Probe(MPI_ANY_SOURCE, kTagRecord, MPI_COMM_WORLD, &status);
    int count = 0;
    MPI_Get_count(&status, MPI_CHAR, &count);
    Bytes b;
    b.data.resize(static_cast<std::size_t>(count));
    MPI_Recv(b.data.data(), count, MPI_CHAR, status.MPI_SOURCE, kTagRecord, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    const RunRecord rec = unpack(b);
    --busy;
    db->record({rec});
    ++recorded;
    if (rec.status == RunRecord::Status::Done) ++summary.done;
    if (rec.status == RunRecord::Status::Stopped) ++summary.stopped;
    if (rec.status == RunRecord::Status::Failed) ++summary.failed;
    if (options.on_progress)
      options.on_progress(Progress{summary.before + recorded, summary.total, recorded,
                                   std::chrono::duration<double>(Clock::now() - t0).count()});
    busy += hand_out(status.MPI_SOURCE) ? 1 : 0;
  }
  summary.elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  summary.interrupted = summary.before + recorded < summary.total;
  return summary;
}

StudySummary worker(const PreparedStudy& prepared) {
  std::string error;
  share_error(error);
  if (!error.empty()) throw StudyError(error);
  StudySummary summary;
  StudyBase::Workspace workspace;
  for (;;) {
    std::int64_t number = -1;
    MPI_Recv(&number, 1, MPI_INT64_T, 0, kTagRun, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (number < 0) break;
    // Run numbers are the design's positions from 1 (plan_runs).
    const RunRecord rec =
        execute_run(prepared, prepared.runs[static_cast<std::size_t>(number - 1)], workspace);
    ++summary.done;
    Bytes b = pack(rec);
    MPI_Send(b.data.data(), static_cast<int>(b.data.size()), MPI_CHAR, 0, kTagRecord,
             MPI_COMM_WORLD);
  }
  return summary;
}

}  // namespace

MpiSummary run_study_mpi(const PreparedStudy& prepared, const std::string& db_path,
                         const RunnerOptions& options) {
  MPI_Init(nullptr, nullptr);
  Finalize finalize;
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  MpiSummary out;
  if (ranks == 1) {
    out.summary = run_study(prepared, db_path, options);
    return out;
  }
  out.worker = rank != 0;
  out.summary = rank == 0 ? writer(prepared, db_path, options, ranks) : worker(prepared);
  return out;
}

#endif

}  // namespace hsri3d::study
