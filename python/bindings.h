#pragma once
// The pieces of the Python module hsri3d (docs/python.md), one file each: errors.cpp (the one
// exception class), input.cpp (read, loads, Scenario, Model), scenario_values.cpp (values changed
// by the scenario's names, with the reader's checks), result.cpp (a run's results as NumPy
// arrays, pages, injury dict, files), run.cpp (run, simulate, continue_run, State), study.cpp
// (study, open_study, StudyTable: the study engine's runs and database).

#include <pybind11/pybind11.h>

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hsri3d/deck/deck.h"
#include "hsri3d/injury/injury.h"
#include "hsri3d/model/model.h"
#include "hsri3d/simulation/time_history.h"

namespace hsri3d::python {

namespace py = pybind11;

void bind_errors(py::module_& m);
void bind_input(py::module_& m);
void bind_scenario_values(py::module_& m);
void bind_result(py::module_& m);
void bind_run(py::module_& m);
void bind_study(py::module_& m);

// Raises hsri3d.Error (errors.cpp): `text` is str(error); the attributes come from the first
// error of `diagnostics` (every one is in error.diagnostics).
[[noreturn]] void raise_error(const std::string& text,
                              const std::vector<DeckDiagnostic>& diagnostics = {});

// A str or os.PathLike as a path (os.fspath).
std::string path_of(py::handle path);

// A JSON value as Python objects (dict, list, str, float, int, bool, None).
py::object to_python(const nlohmann::json& j);

// A file of decks or a scenario as the module holds it: its scenario document (a deck's in the
// report's units, as every Model carries it) and the decks compiled from it. Values changed by
// name (scenario_values.cpp) change the document, which is read again, with every check of the
// reader, before the change is kept.
struct ScenarioFile {
  std::string source;  // the file name, or "<string>" for loads()
  std::string kind;    // "deck" or "scenario"
  std::string yaml;    // the scenario document
  DeckSet set;         // the compiled decks and the reader's warnings
  bool changed = false;
};

// One compiled deck: constant, shared by every run made from it.
struct PyModel {
  std::shared_ptr<const Model> model;
};

// A run's results (result.cpp): what was recorded, and the injury evaluation of it.
struct PyResult {
  std::shared_ptr<const RunResult> run;
  std::shared_ptr<const InjuryReport> injury;
  nlohmann::json injury_json;
  std::string date;  // in the printed pages' headings
};

// Evaluates the injury data of a run (without the GIL held by the caller's choice).
PyResult make_result(RunResult run, const std::string& date);

}  // namespace hsri3d::python
