// Running: hsri3d.run(model) to the end; hsri3d.simulate(model, until) to a time, giving a State
// that continue_run(state, until) continues. A State wraps the engine's Run (simulation/run.h),
// a copyable value: continue_run advances a copy, so the state it was given stays usable and a
// run continued in pieces gives the same results, bit for bit, as one run (the engine's snapshot
// contract, tests/regression/snapshot_test.cpp). The GIL is released while the engine works, so
// that runs in a thread pool go on at once.
#include "hsri3d/simulation/run.h"

#include <pybind11/stl.h>

#include <cmath>
#include <optional>

#include "bindings.h"
#include "hsri3d/simulation/simulate.h"

namespace hsri3d::python {
namespace {

struct PyState {
  std::shared_ptr<const Run> run;
  std::string date;
};

// What may be run: a Model, a Scenario (its deck `deck`), or the path of a deck or scenario file.
std::shared_ptr<const Model> model_of(const py::object& what, int deck) {
  if (py::isinstance<PyModel>(what)) return what.cast<const PyModel&>().model;
  std::shared_ptr<ScenarioFile> file;
  if (py::isinstance<ScenarioFile>(what)) {
    file = what.cast<std::shared_ptr<ScenarioFile>>();
  } else if (py::isinstance<py::str>(what) ||
             py::hasattr(what, "__fspath__")) {  // str or os.PathLike
    file = py::module_::import("hsri3d").attr("read")(what).cast<std::shared_ptr<ScenarioFile>>();
  } else {
    throw py::type_error("expected an hsri3d.Model, an hsri3d.Scenario or a file path, not " +
                         std::string(py::str(what.get_type().attr("__name__"))));
  }
  if (deck < 1 || deck > static_cast<int>(file->set.decks.size()))
    throw py::index_error(file->source + ": deck " + std::to_string(deck) + " but the file has " +
                          std::to_string(file->set.decks.size()) + " deck(s)");
  return std::make_shared<const Model>(file->set.decks[static_cast<std::size_t>(deck - 1)]);
}

RunOptions options_of(bool literal_negative_force) {
  RunOptions o;
  o.literal_negative_force_rule = literal_negative_force;
  return o;
}

void check_until(std::optional<double> until) {
  if (until && !std::isfinite(*until)) throw py::value_error("until must be a finite time in s");
}

// Runs `body` without the GIL; integration controls that cannot be run (std::invalid_argument
// from the integrators) become hsri3d.Error once the GIL is held again.
template <typename Body>
auto without_gil(Body&& body) {
  std::string problem;
  {
    py::gil_scoped_release release;
    try {
      return body();
    } catch (const std::invalid_argument& e) {
      problem = e.what();
    }
  }
  raise_error(problem);
}

PyResult run(const py::object& what, int deck, bool literal_negative_force,
             const std::string& date) {
  const std::shared_ptr<const Model> model = model_of(what, deck);
  return without_gil(
      [&] { return make_result(simulate(*model, options_of(literal_negative_force)), date); });
}

PyState simulate_to(const py::object& what, std::optional<double> until, int deck,
                    bool literal_negative_force, const std::string& date) {
  check_until(until);
  const std::shared_ptr<const Model> model = model_of(what, deck);
  return without_gil([&] {
    auto r = std::make_shared<Run>(model, options_of(literal_negative_force));
    if (until)
      r->advance(*until);
    else
      r->finish();
    return PyState{std::move(r), date};
  });
}

PyState continue_run(const PyState& state, std::optional<double> until) {
  check_until(until);
  return without_gil([&] {
    auto copy = std::make_shared<Run>(*state.run);  // a snapshot: the original stays as it was
    if (until)
      copy->advance(*until);
    else
      copy->finish();
    return PyState{std::move(copy), state.date};
  });
}

}  // namespace

void bind_run(py::module_& m) {
  py::class_<PyState>(m, "State",
                      "A run stopped at a time (hsri3d.simulate): the engine's Run, a copyable "
                      "value. continue_run(state, until) continues a copy of it.")
      .def_property_readonly(
          "time", [](const PyState& s) { return s.run->time(); }, "The last established time, s.")
      .def_property_readonly(
          "ended", [](const PyState& s) { return s.run->ended(); },
          "True once the run reached T_max or stopped on a fatal error.")
      .def_property_readonly(
          "model",
          [](const PyState& s) { return PyModel{std::make_shared<const Model>(s.run->model())}; },
          "The Model being run.")
      .def(
          "result",
          [](const PyState& s) {
            return without_gil([&] { return make_result(s.run->result(), s.date); });
          },
          "The results recorded up to state.time (pages and injury data of that part).")
      .def("__repr__", [](const PyState& s) {
        return "<hsri3d.State t = " + std::to_string(s.run->time()) + " s" +
               (s.run->ended() ? ", ended" : "") + ">";
      });

  m.def("run", &run, py::arg("model"), py::kw_only(), py::arg("deck") = 1,
        py::arg("literal_negative_force") = false, py::arg("date") = "",
        R"(Runs a deck to T_max -> Result.

model: an hsri3d.Model, an hsri3d.Scenario (its deck `deck`, 1 = the first) or the path of a
deck or scenario file. literal_negative_force: the report's 2.4 rule taken literally
(`hsri3d run --literal-negative-force`). date: the date in the page headings (default
today). A run stopped by a fatal error (Table 19) returns what it established, with
result.completed False and result.stop_reason; bad input raises hsri3d.Error. The GIL is
released while the run goes, so runs in threads go on at once.)");
  m.def("simulate", &simulate_to, py::arg("model"), py::arg("until") = py::none(), py::kw_only(),
        py::arg("deck") = 1, py::arg("literal_negative_force") = false, py::arg("date") = "",
        R"(Starts a run and integrates it until `until` (s; a print time is met exactly) or
T_max -> State. None runs to T_max. Arguments as for run().)");
  m.def("continue_run", &continue_run, py::arg("state"), py::arg("until") = py::none(),
        R"(Continues a copy of `state` until `until` (s) or T_max (None) -> a new State.

The state given stays as it was and can be continued again. simulate(m, 0.1) then
continue_run(state, 0.2) gives the same results, bit for bit, as simulate(m, 0.2).)");
}

}  // namespace hsri3d::python
