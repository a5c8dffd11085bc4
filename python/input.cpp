// Reading: hsri3d.read(path) and hsri3d.loads(text) for a card deck or a scenario (told apart by
// the content, as the program does: scenario/model_file.cpp), the Scenario that holds the file
// and the Models compiled from it.
#include <pybind11/stl.h>

#include <fstream>
#include <sstream>

#include "bindings.h"
#include "hsri3d/scenario/scenario.h"

namespace hsri3d::python {
namespace {

std::shared_ptr<ScenarioFile> make_file(DeckSet set, const std::string& source, bool scenario,
                                        const std::string& text) {
  auto f = std::make_shared<ScenarioFile>();
  f->source = source;
  f->kind = scenario ? "scenario" : "deck";
  // A deck is held as its scenario in the report's units (what every Model carries, and what
  // values are changed by name in); its Models stay the ones compiled from its cards until a
  // value is changed.
  f->yaml = scenario ? text : scenario_from_cards(set.cards, ScenarioUnits::Report);
  for (Model& m : set.decks) m.scenario = f->yaml;
  f->set = std::move(set);
  return f;
}

std::shared_ptr<ScenarioFile> read(const py::object& path_like,
                                   const std::map<int, std::string>& units) {
  const std::string path = path_of(path_like);
  DeckSet set = read_model_file(path, units);  // raises for a file it cannot open
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return make_file(std::move(set), path, looks_like_scenario(text.str()), text.str());
}

std::shared_ptr<ScenarioFile> loads(const std::string& text, const std::string& kind,
                                    const std::string& name,
                                    const std::map<int, std::string>& units) {
  bool scenario = false;
  if (kind == "auto")
    scenario = looks_like_scenario(text);
  else if (kind == "scenario" || kind == "deck")
    scenario = kind == "scenario";
  else
    throw py::value_error("kind must be \"auto\", \"deck\" or \"scenario\", not \"" + kind + "\"");
  DeckSet set = scenario ? read_scenario_text(text, name) : read_deck_text(text, name, units);
  return make_file(std::move(set), name, scenario, text);
}

py::list warnings_of(const ScenarioFile& f) {
  py::list out;
  for (const auto& w : f.set.warnings) out.append(w.text());
  return out;
}

}  // namespace

void bind_input(py::module_& m) {
  py::class_<PyModel>(m, "Model",
                      "One compiled data deck (report 4.1): constant; every run made from it "
                      "shares it. Made by Scenario.model() or Scenario.decks.")
      .def_property_readonly(
          "title", [](const PyModel& p) { return p.model->title; }, "The run title (V card).")
      .def_property_readonly(
          "source", [](const PyModel& p) { return p.model->source; }, "The file it was read from.")
      .def_property_readonly(
          "deck_number", [](const PyModel& p) { return p.model->deck_number; },
          "Its position in its file (1 for the first deck).")
      .def_property_readonly(
          "scenario", [](const PyModel& p) { return p.model->scenario; },
          "The scenario (YAML) of its file, as the results carry it.")
      .def_property_readonly(
          "dt_max", [](const PyModel& p) { return p.model->controls.dt_max; },
          "The largest integration step, s (R card).")
      .def_property_readonly(
          "t_max", [](const PyModel& p) { return p.model->switches.t_max; },
          "The end time of the run, s (T card).")
      .def_property_readonly(
          "dt_print", [](const PyModel& p) { return p.model->controls.dt_print; },
          "The print step, s (R card).")
      .def("__repr__", [](const PyModel& p) {
        return "<hsri3d.Model deck " + std::to_string(p.model->deck_number) + " \"" +
               p.model->title + "\">";
      });

  py::class_<ScenarioFile, std::shared_ptr<ScenarioFile>>(
      m, "Scenario",
      "A card deck or scenario file as read: its decks (compiled Models) and its scenario "
      "document, whose values are read and changed by the scenario's names\n"
      "(s.belts[\"left_shoulder\"].slack = 1.0; docs/python.md). A card deck is held as its "
      "scenario in the report's units.")
      .def_readonly("source", &ScenarioFile::source, "The file name (\"<string>\" for loads).")
      .def_readonly("kind", &ScenarioFile::kind, "\"deck\" or \"scenario\": what was read.")
      .def_property_readonly(
          "changed", [](const ScenarioFile& f) { return f.changed; },
          "True once a value has been changed from Python.")
      .def_property_readonly(
          "decks",
          [](const ScenarioFile& f) {
            std::vector<PyModel> out;
            for (const Model& mo : f.set.decks) out.push_back({std::make_shared<const Model>(mo)});
            return out;
          },
          "Every deck of the file (each ended by a Z card; a scenario's runs), compiled.")
      .def(
          "model",
          [](const ScenarioFile& f, int deck) {
            if (deck < 1 || deck > static_cast<int>(f.set.decks.size()))
              throw py::index_error(f.source + ": deck " + std::to_string(deck) +
                                    " but the file has " + std::to_string(f.set.decks.size()) +
                                    " deck(s)");
            return PyModel{std::make_shared<const Model>(f.set.decks[deck - 1])};
          },
          py::arg("deck") = 1,
          "The compiled Model of deck `deck` (1 = the first, as --deck-number counts).")
      .def_property_readonly("warnings", &warnings_of,
                             "The reader's warnings, as the program prints them.")
      .def(
          "to_yaml", [](const ScenarioFile& f) { return f.yaml; },
          "The scenario document (YAML), with every change made from Python.")
      .def(
          "to_deck", [](const ScenarioFile& f) { return deck_from_scenario(f.yaml, f.source); },
          "The card deck (80-column cards) of the scenario document.")
      .def(
          "copy", [](const ScenarioFile& f) { return std::make_shared<ScenarioFile>(f); },
          "A copy to change on its own (a variant of a sweep); the original stays as it is.")
      .def("__copy__", [](const ScenarioFile& f) { return std::make_shared<ScenarioFile>(f); })
      .def("__deepcopy__",
           [](const ScenarioFile& f, py::handle) { return std::make_shared<ScenarioFile>(f); })
      .def("__len__", [](const ScenarioFile& f) { return f.set.decks.size(); })
      .def("__repr__", [](const ScenarioFile& f) {
        return "<hsri3d.Scenario " + f.kind + " \"" + f.source + "\", " +
               std::to_string(f.set.decks.size()) + " deck(s)>";
      });

  m.def("read", &read, py::arg("path"), py::arg("units") = std::map<int, std::string>{},
        R"(Reads a card deck or a scenario file (told apart by the content) -> Scenario.

path: the file. units: {logical unit: file} for Q cards (0-9), as `hsri3d run --unit`.
Raises hsri3d.Error with every problem of the file, as the program prints them.)");
  m.def("loads", &loads, py::arg("text"), py::arg("kind") = "auto", py::arg("name") = "<string>",
        py::arg("units") = std::map<int, std::string>{},
        R"(Reads a card deck or a scenario from a string -> Scenario.

kind: "auto" (by the content), "deck" or "scenario". name: the file name the messages give.
Raises hsri3d.Error as read() does.)");
}

}  // namespace hsri3d::python
