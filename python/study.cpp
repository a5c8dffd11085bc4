// Studies from Python (docs/python.md "Studies"): hsri3d.study(...) runs a study file, or a study
// given as a dict with the study file's keys, into the same SQLite database as `hsri3d study run`
// (resumable the same way: the runs already recorded are not run again), and returns its table;
// hsri3d.open_study(db) reads the table of an existing database. A dict is written as the study
// file's YAML text and read by the study file's reader, so that its checks and its messages
// (line and key) are those of a file; the text is kept beside the database, where
// `hsri3d study run` can run it again. The study engine (engine/hsri3d/study/) does the work,
// without the GIL.
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <thread>

#include "bindings.h"
#include "hsri3d/study/database.h"
#include "hsri3d/study/runner.h"
#include "hsri3d/study/study_file.h"

namespace hsri3d::python {
namespace {

using study::Database;
using study::RunRow;
using study::Shard;
using study::StudyInfo;
using study::StudySummary;

// The table of a study's database as read: one row per run of the database (its shard).
struct StudyTable {
  std::string path;
  StudyInfo info;
  std::vector<RunRow> rows;
  std::optional<StudySummary> summary;  // what hsri3d.study(...) did; none for open_study
};

StudyTable read_table(const std::string& path) {
  const Database db = Database::open(path);
  return StudyTable{path, db.info(), db.rows(), std::nullopt};
}

// One Python value of a study dict as YAML: maps and lists as blocks (one key a line, so that a
// message names the line of the key at fault), lists of scalars in flow style as the study
// files write them ("range: [150, 350]").
void emit(YAML::Emitter& out, py::handle v) {
  if (py::hasattr(v, "tolist")) {
    // A NumPy array or number (np.linspace(...), np.int64(7)) as the Python list or number.
    emit(out, v.attr("tolist")());
  } else if (py::isinstance<py::dict>(v)) {
    out << YAML::BeginMap;
    for (auto [key, value] : py::reinterpret_borrow<py::dict>(v)) {
      out << YAML::Key << std::string(py::str(key)) << YAML::Value;
      emit(out, value);
    }
    out << YAML::EndMap;
  } else if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    const py::sequence seq = py::reinterpret_borrow<py::sequence>(v);
    bool scalars = true;
    for (py::handle item : seq)
      scalars = scalars && !py::isinstance<py::dict>(item) && !py::isinstance<py::list>(item) &&
                !py::isinstance<py::tuple>(item);
    if (scalars) out << YAML::Flow;
    out << YAML::BeginSeq;
    for (py::handle item : seq) emit(out, item);
    out << YAML::EndSeq;
  } else if (v.is_none()) {
    out << YAML::Null;
  } else if (py::isinstance<py::bool_>(v)) {
    out << (v.cast<bool>() ? "true" : "false");
  } else if (py::isinstance<py::float_>(v)) {
    // As a plain float (np.float64 is a subclass whose repr may name its type): repr is the
    // shortest text that reads back as the same double.
    out << std::string(py::repr(py::float_(v.cast<double>())));
  } else if (py::isinstance<py::str>(v) || py::hasattr(v, "__fspath__")) {
    out << path_of(v);
  } else if (py::isinstance<py::int_>(v) || py::hasattr(v, "__index__")) {
    // An int, or a NumPy integer (np.int64: runs, seed), as a plain integer.
    out << std::string(py::repr(py::reinterpret_steal<py::object>(PyNumber_Index(v.ptr()))));
  } else {
    // A NumPy float (np.float32) and anything else with a float value.
    py::object f = py::reinterpret_steal<py::object>(PyNumber_Float(v.ptr()));
    if (!f) throw py::error_already_set();  // not a number: Python's TypeError
    out << std::string(py::repr(f));
  }
}

// Writes `text` to `path` (through a temporary file) beside the database `db`. A database that
// exists is of the study whose files are there: a different text is another study's, which is
// not written over (the database names those files).
void write_beside(const std::string& db, const std::string& path, const std::string& text) {
  if (std::filesystem::exists(db) && std::filesystem::exists(path)) {
    std::ifstream in(path, std::ios::binary);
    const std::string old((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (old == text) return;
    raise_error(db + ": a database of another study: " + path +
                " beside it differs from this study's; give another db= or remove the database");
  }

  const std::string temp = path + ".partial";
  {
    std::ofstream out(temp, std::ios::binary);
    out << text;
    if (!out.flush()) raise_error(path + ": cannot write");
  }
  std::filesystem::rename(temp, path);
}

std::string absolute(const std::string& path) {
  return std::filesystem::absolute(path).lexically_normal().string();
}

// The study of a dict: its YAML text written beside the database as <db stem>.study.yaml, a
// Scenario base as <db stem>.base.yaml (the study engine reads its base from a file, and the
// database names that file for `hsri3d study report`).
study::Study study_of_dict(const py::dict& given, const std::string& db) {
  std::filesystem::path stem(db);
  stem.replace_extension();
  py::dict d;
  if (!given.contains(study::kStudyKey)) d[study::kStudyKey] = study::kStudyVersion;
  for (auto [key, value] : given) d[key] = value;
  // Named after the database (d.sqlite: "d"), not after the written file (d.study.yaml).
  if (!d.contains("name")) d["name"] = stem.filename().string();
  if (d.contains("base")) {
    py::object base = d["base"];
    if (py::isinstance<ScenarioFile>(base)) {
      const std::string base_file = stem.string() + ".base.yaml";
      write_beside(db, base_file, base.cast<const ScenarioFile&>().yaml);
      d["base"] = absolute(base_file);
    } else if (py::isinstance<py::str>(base) || py::hasattr(base, "__fspath__")) {
      d["base"] = absolute(path_of(base));  // a relative path is the caller's, not the db's
    } else {
      throw py::type_error("base: expected an hsri3d.Scenario or a file path, not " +
                           std::string(py::str(base.get_type().attr("__name__"))));
    }
  }
  YAML::Emitter out;
  emit(out, d);
  const std::string text = std::string(out.c_str()) + "\n";
  const std::string file = stem.string() + ".study.yaml";
  study::Study s = study::read_study_text(text, file);
  write_beside(db, file, text);  // read first: a study that does not read is not kept
  return s;
}

Shard shard_of(const py::object& shard) {
  if (shard.is_none()) return Shard{};
  Shard s;
  if (py::isinstance<py::str>(shard)) {
    const std::string t = shard.cast<std::string>();
    const auto slash = t.find('/');
    try {
      if (slash == std::string::npos) throw std::invalid_argument(t);
      std::size_t used_k = 0, used_n = 0;
      s.k = std::stoi(t.substr(0, slash), &used_k);
      s.n = std::stoi(t.substr(slash + 1), &used_n);
      if (used_k != slash || used_n != t.size() - slash - 1) throw std::invalid_argument(t);
    } catch (const std::exception&) {
      s = Shard{0, 0};
    }
  } else {
    const auto kn = shard.cast<std::pair<int, int>>();
    s.k = kn.first;
    s.n = kn.second;
  }
  if (s.n < 1 || s.k < 1 || s.k > s.n)
    throw py::value_error("shard " + std::string(py::str(shard)) +
                          ": expected \"K/N\" or (K, N) with 1 <= K <= N, e.g. \"3/10\"");
  return s;
}

// Ctrl-C while a study runs (the GIL released, Python's own handler cannot run): no new run is
// started, the runs in flight are recorded, and KeyboardInterrupt is raised; the same call goes
// on where the study stopped. Only in the main thread, where Python takes its signals.
std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) { g_interrupted = true; }

StudyTable run(const py::object& what, const py::object& db_arg, std::optional<int> jobs_arg,
               const py::object& shard_arg) {
  const Shard shard = shard_of(shard_arg);
  int jobs = jobs_arg.value_or(0);
  if (jobs < 0) throw py::value_error("jobs must be None or 0 (every core), or more");
  if (jobs == 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string db = db_arg.is_none() ? "" : path_of(db_arg);
  study::Study s;
  if (py::isinstance<py::dict>(what)) {
    if (db.empty())
      throw py::value_error("a study given as a dict needs db=, the path of its database");
    s = study_of_dict(what.cast<py::dict>(), db);
  } else {
    const std::string file = path_of(what);
    if (db.empty()) db = study::default_database(file, shard);
    s = study::read_study_file(file);
  }
  const py::module_ threading = py::module_::import("threading");
  const bool main_thread = threading.attr("current_thread")().is(threading.attr("main_thread")());
  study::RunnerOptions options;
  options.jobs = jobs;
  options.shard = shard;
  StudySummary summary;
  {
    py::gil_scoped_release release;
    study::PreparedStudy prepared = study::prepare_study(std::move(s));
    void (*previous)(int) = SIG_DFL;
    if (main_thread) {
      g_interrupted = false;
      options.stop = &g_interrupted;
      previous = std::signal(SIGINT, on_interrupt);
    }
    try {
      summary = study::run_study(prepared, db, options);
    } catch (...) {
      if (main_thread) std::signal(SIGINT, previous);
      throw;
    }
    if (main_thread) std::signal(SIGINT, previous);
  }
  if (summary.interrupted) {
    PyErr_SetString(PyExc_KeyboardInterrupt,
                    (db + ": interrupted; the same call goes on where the study stopped").c_str());
    throw py::error_already_set();
  }
  StudyTable table = read_table(db);
  table.summary = summary;
  return table;
}

py::list names_of(const std::vector<StudyInfo::Column>& columns) {
  py::list out;
  for (const auto& c : columns) out.append(c.name);
  return out;
}

// The table as a NumPy structured array: run, status, one float field per parameter and
// response named as in the study file (NaN for a response not recorded), message, wall_time.
py::object to_numpy(const StudyTable& t) {
  const py::module_ np = py::module_::import("numpy");
  std::size_t longest = 1;
  for (const RunRow& r : t.rows) longest = std::max(longest, r.message.size());
  py::list dtype;
  dtype.append(py::make_tuple("run", "i8"));
  dtype.append(py::make_tuple("status", "U7"));
  for (const auto& c : t.info.parameters) dtype.append(py::make_tuple(c.name, "f8"));
  for (const auto& c : t.info.responses) dtype.append(py::make_tuple(c.name, "f8"));
  dtype.append(py::make_tuple("message", "U" + std::to_string(longest)));
  dtype.append(py::make_tuple("wall_time", "f8"));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  py::list records;
  for (const RunRow& r : t.rows) {
    py::list rec;
    rec.append(r.run);
    rec.append(r.recorded ? r.status : "pending");
    for (double v : r.values) rec.append(v);
    for (std::size_t i = 0; i < t.info.responses.size(); ++i) {
      const bool known = i < r.responses.size() && r.responses[i].has_value();
      rec.append(known ? *r.responses[i] : nan);
    }
    rec.append(r.message);
    rec.append(r.recorded ? r.wall_time : nan);
    records.append(py::tuple(rec));
  }
  return np.attr("array")(records, py::arg("dtype") = np.attr("dtype")(dtype));
}

py::dict units_of(const StudyTable& t) {
  py::dict out;
  for (const auto* columns : {&t.info.parameters, &t.info.responses})
    for (const auto& c : *columns) out[py::str(c.name)] = c.unit;
  out["wall_time"] = "s";
  return out;
}

py::object summary_of(const StudyTable& t) {
  if (!t.summary) return py::none();
  const StudySummary& s = *t.summary;
  py::dict d;
  d["total"] = s.total;
  d["before"] = s.before;
  d["done"] = s.done;
  d["stopped"] = s.stopped;
  d["failed"] = s.failed;
  d["elapsed"] = s.elapsed;
  return d;
}

}  // namespace

void bind_study(py::module_& m) {
  py::class_<StudyTable>(m, "StudyTable",
                         "The table of a study's database: one row per run (its parameters' "
                         "values and its responses, named as in the study file), as\n"
                         "`hsri3d study export` writes it. to_numpy(), to_pandas().")
      .def_readonly("path", &StudyTable::path, "The database's path.")
      .def_property_readonly(
          "name", [](const StudyTable& t) { return t.info.name; }, "The study's name.")
      .def_property_readonly(
          "design", [](const StudyTable& t) { return t.info.design; },
          "The design of experiments (\"latin_hypercube\", ...).")
      .def_property_readonly(
          "study_file", [](const StudyTable& t) { return t.info.study_file; },
          "The study file the database was made from.")
      .def_property_readonly(
          "base_file", [](const StudyTable& t) { return t.info.base_file; },
          "The base scenario or deck the study varies.")
      .def_property_readonly(
          "parameters", [](const StudyTable& t) { return names_of(t.info.parameters); },
          "The parameters' names, in the study file's order.")
      .def_property_readonly(
          "responses", [](const StudyTable& t) { return names_of(t.info.responses); },
          "The responses' names, in the study file's order.")
      .def_property_readonly("units", &units_of,
                             "The unit of every parameter and response by name (\"\" for none).")
      .def_property_readonly(
          "runs_total", [](const StudyTable& t) { return t.info.runs_total; },
          "The runs of the whole design (a shard's database holds some of them).")
      .def_property_readonly("summary", &summary_of,
                             "What hsri3d.study() did: total, before (recorded by an earlier "
                             "call), done, stopped, failed, elapsed (s); None for open_study.")
      .def("to_numpy", &to_numpy,
           "The table as a NumPy structured array: run, status (done, stopped, failed, "
           "pending), a float field per parameter and response (NaN where none was "
           "recorded), message (a stopped or failed run's), wall_time (s).")
      .def(
          "to_pandas",
          [](const StudyTable& t) {
            py::module_ pd = py::module_::import("pandas");
            return pd.attr("DataFrame").attr("from_records")(to_numpy(t));
          },
          "The table as a pandas DataFrame (the columns of to_numpy()).")
      .def("__len__", [](const StudyTable& t) { return t.rows.size(); })
      .def("__repr__", [](const StudyTable& t) {
        std::size_t recorded = 0;
        for (const RunRow& r : t.rows) recorded += r.recorded ? 1 : 0;
        return "<hsri3d.StudyTable " + t.info.name + ": " + std::to_string(recorded) + " of " +
               std::to_string(t.rows.size()) + " runs recorded, " + t.path + ">";
      });

  m.def("study", &run, py::arg("study"), py::kw_only(), py::arg("db") = py::none(),
        py::arg("jobs") = py::none(), py::arg("shard") = py::none(),
        R"(Runs a study into its results database -> StudyTable (docs/studies.md).

study: the path of a study file, or a dict with the study file's keys ({"base": ...,
"parameters": {...}, "design": {...}, "responses": {...}}; hsri3d_study: 1 is added), whose
base is a file path or an hsri3d.Scenario. A dict is written as the study file's YAML to
<db stem>.study.yaml (a Scenario base to <db stem>.base.yaml) and read by the same reader, with
the same checks and messages. db: the database (default for a file: as `hsri3d study run`, the
study file's name with .sqlite; a dict needs one). jobs: threads (None or 0: every core).
shard: "K/N" or (K, N), the K-th of N contiguous slices of the runs, as --shard. Runs
already in the database are not run again. Bad input raises hsri3d.Error (file, line, key); Ctrl-C stops the study with every
finished run recorded and raises KeyboardInterrupt. The GIL is released while it runs.)");
  m.def(
      "open_study", [](const py::object& db) { return read_table(path_of(db)); }, py::arg("db"),
      "The table of an existing study database (hsri3d.study or `hsri3d study run`).");
}

}  // namespace hsri3d::python
