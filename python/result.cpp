// A run's results in Python: the channels of output/channels.h as NumPy arrays (the CSV's
// columns, in the printed pages' units), the time vector, the printed pages, the injury data as a
// dict, the messages and where the run stopped; to_pandas(); write(dir) writes what `hsri3d run`
// writes for one deck, with the same engine functions.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <functional>

#include "bindings.h"
#include "hsri3d/output/channels.h"
#include "hsri3d/output/movie_file.h"
#include "hsri3d/output/reference_comparison.h"
#include "hsri3d/output/results_csv.h"
#include "hsri3d/output/results_json.h"
#include "hsri3d/output/run_printout.h"
#include "hsri3d/output/summary_file.h"

namespace hsri3d::python {
namespace {

namespace fs = std::filesystem;

py::array_t<double> column(const std::vector<double>& values) {
  py::array_t<double> a(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

py::array_t<double> times(const PyResult& r) {
  std::vector<double> t;
  for (const auto& p : r.run->points) t.push_back(p.time);
  return column(t);
}

// Every channel at full precision (the CSV rounds the same values to 10 significant digits).
py::dict channel_arrays(const PyResult& r) {
  py::dict out;
  const Model& model = r.run->model;
  for (const channels::Channel& c : channels::run_channels(*r.run)) {
    std::vector<double> v;
    v.reserve(r.run->points.size());
    for (const auto& p : r.run->points) v.push_back(channels::channel_value(c, p, model));
    out[py::str(c.key)] = column(v);
  }
  return out;
}

py::dict channel_units(const PyResult& r) {
  py::dict out;
  for (const channels::Channel& c : channels::run_channels(*r.run)) out[py::str(c.key)] = c.unit;
  return out;
}

py::list channel_info(const PyResult& r) {
  py::list out;
  for (const channels::Channel& c : channels::run_channels(*r.run)) {
    py::dict d;
    d["number"] = c.number;
    d["key"] = c.key;
    d["unit"] = c.unit;
    d["group"] = c.group;
    d["name"] = c.name;
    d["column"] = c.column();
    out.append(d);
  }
  return out;
}

py::array_t<double> rows_of(const std::vector<StepSample>& steps, std::size_t width,
                            const std::function<double(const StepSample&, std::size_t)>& value) {
  py::array_t<double> a({static_cast<py::ssize_t>(steps.size()), static_cast<py::ssize_t>(width)});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < steps.size(); ++i)
    for (std::size_t j = 0; j < width; ++j)
      m(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) = value(steps[i], j);
  return a;
}

// The injury channels at every established integration step (RunResult::steps), the samples the
// injury criteria are computed from: linear accelerations in g (report's 386.4 in/s^2), angular
// in rad/s^2, forces in lb.
py::dict step_arrays(const PyResult& r) {
  const std::vector<StepSample>& st = r.run->steps;
  auto g = [](const Vec3& v, std::size_t j) { return v[static_cast<int>(j)] / kStandardGravity; };
  py::dict out;
  std::vector<double> t;
  for (const StepSample& s : st) t.push_back(s.time);
  out["time"] = column(t);
  out["head_acceleration"] =
      rows_of(st, 3, [&](const StepSample& s, std::size_t j) { return g(s.head_acceleration, j); });
  out["head_acceleration_b"] = rows_of(
      st, 3, [&](const StepSample& s, std::size_t j) { return g(s.head_acceleration_b, j); });
  out["chest_acceleration_b"] = rows_of(
      st, 3, [&](const StepSample& s, std::size_t j) { return g(s.chest_acceleration_b, j); });
  out["head_angular_acceleration_b"] = rows_of(st, 3, [](const StepSample& s, std::size_t j) {
    return s.head_angular_acceleration_b[static_cast<int>(j)];
  });
  out["chest_force"] = rows_of(st, 1, [](const StepSample& s, std::size_t) {
                         return s.chest_force;
                       }).attr("reshape")(-1);
  out["belt_force"] = rows_of(st, kBeltSegments,
                              [](const StepSample& s, std::size_t j) { return s.belt_force[j]; });
  return out;
}

py::dict step_units() {
  py::dict u;
  u["time"] = "s";
  for (const char* k : {"head_acceleration", "head_acceleration_b", "chest_acceleration_b"})
    u[k] = "g";
  u["head_angular_acceleration_b"] = "rad/s^2";
  u["chest_force"] = "lb";
  u["belt_force"] = "lb";
  return u;
}

py::list messages(const PyResult& r) {
  py::list out;
  for (const RunMessage& m : r.run->messages) {
    py::dict d;
    d["kind"] = m.kind == RunMessage::Kind::Fatal ? "fatal" : "warning";
    d["time"] = m.time;
    d["text"] = m.text;
    out.append(d);
  }
  return out;
}

std::string pages(const PyResult& r) {
  py::gil_scoped_release release;
  return run_printout(r.run->model, *r.run, *r.injury, r.date);
}

py::object to_pandas(const PyResult& r) {
  py::module_ pd;
  try {
    pd = py::module_::import("pandas");
  } catch (py::error_already_set&) {
    throw py::import_error(
        "to_pandas() needs pandas (Debian: apt-get install python3-pandas); "
        "result.channels and result.time are NumPy arrays without it");
  }
  py::dict data = channel_arrays(r);
  py::object index = pd.attr("Index")(times(r), py::arg("name") = "time");
  py::object df = pd.attr("DataFrame")(data, py::arg("index") = index);
  py::dict units = channel_units(r);
  units["time"] = "s";
  df.attr("attrs")["units"] = units;
  return df;
}

// What `hsri3d run -o dir` writes for one deck (programs/hsri3d/cmd_run.cpp): the printed pages
// NAME.txt, the results NAME.csv and NAME.json, and the movie and summary files when the R card's
// field 6 (or `recording`) asks for them. The movie and summary files are written from the
// recorded print points after the run, block for block what the run writes as it goes.
py::list write(const PyResult& r, py::handle dir_like, std::string name, int recording) {
  const std::string dir = path_of(dir_like);
  const Model& model = r.run->model;
  if (name.empty())
    name = model.source.empty() ? std::string("run") : fs::path(model.source).stem().string();
  if (recording < 0) recording = model.controls.recording;
  if (recording > 3) throw py::value_error("recording must be 0-3 (R card field 6), or -1");
  std::vector<std::string> written;
  {
    py::gil_scoped_release release;
    fs::create_directories(dir);
    const std::string base = (fs::path(dir) / name).string();
    write_file_atomically(base + ".txt", run_printout(model, *r.run, *r.injury, r.date));
    write_results(base + ".json", *r.run, r.injury_json);
    written = {base + ".txt", base + ".csv", base + ".json"};
    if (recording == 1 || recording == 3) {
      MovieFileWriter movie(base + ".movie", model);
      for (const PrintPoint& p : r.run->points) movie.add(p);
      movie.finish();
      written.push_back(base + ".movie");
    }
    if (recording == 2 || recording == 3) {
      write_summary_file(base + ".summary", *r.run, r.injury_json);
      written.push_back(base + ".summary");
    }
  }
  py::list out;
  for (const auto& w : written) out.append(w);
  return out;
}

py::dict agreement(const PyResult& r, py::handle reference_dir_like) {
  const std::string reference_dir = path_of(reference_dir_like);
  Agreement a;
  {
    py::gil_scoped_release release;
    try {
      a = compare_with_reference(*r.run, reference_dir);
    } catch (const std::runtime_error& e) {
      py::gil_scoped_acquire acquire;
      raise_error(e.what());
    }
  }
  py::dict out;
  out["values"] = a.values;
  out["within_one"] = a.within_one;
  out["within_five"] = a.within_five;
  out["slips"] = a.slips;
  out["share_within_one"] = a.share_within_one();
  out["share_within_five"] = a.share_within_five();
  py::list columns;
  for (const ColumnAgreement& c : a.columns) {
    py::dict d;
    d["table"] = c.table;
    d["column"] = c.column;
    d["values"] = c.values;
    d["slips"] = c.slips;
    d["within_one"] = c.within_one;
    d["within_five"] = c.within_five;
    d["worst_units"] = c.worst_units;
    d["worst_time"] = c.worst_time;
    columns.append(d);
  }
  out["columns"] = columns;
  return out;
}

}  // namespace

PyResult make_result(RunResult run, const std::string& date) {
  PyResult r;
  auto shared = std::make_shared<const RunResult>(std::move(run));
  r.injury = std::make_shared<const InjuryReport>(evaluate_injury(*shared));
  r.injury_json = injury_to_json(*r.injury);
  r.run = std::move(shared);
  r.date = date.empty() ? printout_date() : date;
  return r;
}

void bind_result(py::module_& m) {
  py::class_<PyResult>(m, "Result",
                       "The results of a run (hsri3d.run, State.result): channels as NumPy "
                       "arrays in the printed pages' units, pages, injury data, messages.")
      .def_property_readonly(
          "completed", [](const PyResult& r) { return r.run->completed; },
          "True when the run reached T_max.")
      .def_property_readonly(
          "stop_time", [](const PyResult& r) { return r.run->stop_time; },
          "The last established time, s.")
      .def_property_readonly(
          "stop_reason", [](const PyResult& r) { return r.run->stop_reason; },
          "Why the run stopped before T_max (Table 19's words); \"\" when it completed.")
      .def_property_readonly("time", &times, "The print times, s (NumPy array).")
      .def_property_readonly("channels", &channel_arrays,
                             "{channel key: NumPy array at the print times}, every column of the "
                             "results CSV, in the unit of result.units[key].")
      .def_property_readonly("units", &channel_units, "{channel key: unit}.")
      .def_property_readonly("channel_info", &channel_info,
                             "Every channel: number (Table 21, contact code 1CCEEQ, 2xx injury, "
                             "3xx energy), key, unit, group, name, CSV column.")
      .def_property_readonly("pages", &pages,
                             "The printed output (report 4.2: input, output and injury data "
                             "pages) as `hsri3d run` writes it to NAME.txt.")
      .def_property_readonly(
          "injury", [](const PyResult& r) { return to_python(r.injury_json); },
          "The injury results (Table 15 pages 2-5 and the modern criteria) as a dict, as in the "
          "results JSON.")
      .def_property_readonly("steps", &step_arrays,
                             "The injury channels at every established integration step: "
                             "{\"time\": (n,), \"head_acceleration\": (n, 3) inertial, "
                             "\"head_acceleration_b\", \"chest_acceleration_b\": (n, 3) in "
                             "the segment's axes, \"head_angular_acceleration_b\": (n, 3), "
                             "\"chest_force\": (n,), \"belt_force\": (n, 4)}; units in "
                             "result.step_units.")
      .def_property_readonly(
          "step_units", [](const PyResult&) { return step_units(); },
          "{step array: unit}: g, rad/s^2, lb, s.")
      .def_property_readonly("messages", &messages,
                             "The run's messages: [{kind: warning|fatal, time: s, text}].")
      .def_property_readonly(
          "statistics",
          [](const PyResult& r) { return to_python(results_statistics(r.run->statistics)); },
          "The integration counts (steps, evaluations, ...).")
      .def_property_readonly(
          "model",
          [](const PyResult& r) { return PyModel{std::make_shared<const Model>(r.run->model)}; },
          "The Model that was run.")
      .def("to_pandas", &to_pandas,
           "The channels as a pandas DataFrame indexed by time (s); df.attrs[\"units\"] "
           "gives each column's unit. Needs pandas.")
      .def("write", &write, py::arg("dir"), py::arg("name") = "", py::arg("recording") = -1,
           R"(Writes the files `hsri3d run -o DIR` writes for this deck -> the paths written.

NAME.txt (printed pages), NAME.csv and NAME.json (results), and NAME.movie / NAME.summary
when recording (R card field 6, or 0-3 given here) asks for them. name defaults to the
deck file's stem. Every file is written whole (a temporary file renamed).)")
      .def("agreement", &agreement, py::arg("reference_dir"),
           "Agreement with the report's printed tables (data/reference/a045): values compared, "
           "how many within one and five units of the last printed digit, per column.")
      .def("__repr__", [](const PyResult& r) {
        return "<hsri3d.Result " + std::to_string(r.run->points.size()) +
               " print points to t = " + std::to_string(r.run->stop_time) + " s" +
               (r.run->completed             ? ""
                : r.run->stop_reason.empty() ? ", short of T_max (a State's part)"
                                             : ", stopped: " + r.run->stop_reason) +
               ">";
      });
}

}  // namespace hsri3d::python
