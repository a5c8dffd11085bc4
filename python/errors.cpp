// hsri3d.Error: the one exception class of the module. It carries what the command line prints
// for bad input (file, line, column, card, field, key path, message; deck/diagnostic.h) as
// attributes, and every diagnostic of the file in `diagnostics`.
#include <pybind11/eval.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "hsri3d/model/run_error.h"
#include "hsri3d/output/movie_file.h"
#include "hsri3d/output/results_csv.h"
#include "hsri3d/study/study.h"

namespace hsri3d::python {
namespace {

// Defined in Python so that it is an ordinary Exception subclass with keyword attributes.
const char* kErrorClass = R"(
class Error(Exception):
    """Bad input or a failed operation, as the hsri3d program reports it.

    str(error) is the program's message (every diagnostic, one a line). The attributes
    describe the first error: file, line, column (None when not known), card (the card
    letter, decks), field (the field number as Table 7 counts it), field_meaning
    ("anchor x, in"), key (a scenario's key path, "belts.left_shoulder.slack") and message
    (what is wrong and what was expected). diagnostics lists every diagnostic as a dict
    with the same keys, plus severity and text.
    """

    def __init__(self, text, file=None, line=None, column=None, card=None, field=None,
                 field_meaning=None, key=None, message=None, diagnostics=()):
        super().__init__(text)
        self.file = file
        self.line = line
        self.column = column
        self.card = card
        self.field = field
        self.field_meaning = field_meaning
        self.key = key
        self.message = text if message is None else message
        self.diagnostics = list(diagnostics)
)";

py::handle error_class;  // owned by the module

py::dict diagnostic_dict(const DeckDiagnostic& d) {
  py::dict out;
  auto or_none = [](bool known, py::object v) { return known ? v : py::none(); };
  out["severity"] = d.is_error() ? "error" : "warning";
  out["file"] = or_none(!d.where.file.empty(), py::str(d.where.file));
  out["line"] = or_none(d.where.line > 0, py::int_(d.where.line));
  out["column"] = or_none(d.where.column_begin > 0, py::int_(d.where.column_begin));
  out["card"] = or_none(d.card != ' ', py::str(std::string(1, d.card)));
  out["field"] = or_none(d.field > 0, py::int_(d.field));
  out["field_meaning"] = or_none(!d.field_meaning.empty(), py::str(d.field_meaning));
  out["key"] = or_none(!d.key.empty(), py::str(d.key));
  out["message"] = d.message;
  out["text"] = d.text();
  return out;
}

py::object make_error(const std::string& text, const std::vector<DeckDiagnostic>& diagnostics) {
  py::list all;
  const DeckDiagnostic* first = nullptr;
  for (const auto& d : diagnostics) {
    all.append(diagnostic_dict(d));
    if (first == nullptr && d.is_error()) first = &d;
  }
  if (first == nullptr && !diagnostics.empty()) first = &diagnostics.front();
  py::dict kw;
  kw["diagnostics"] = all;
  if (first != nullptr) {
    py::dict f = diagnostic_dict(*first);
    for (const char* k :
         {"file", "line", "column", "card", "field", "field_meaning", "key", "message"})
      kw[k] = f[k];
  }
  return error_class(text, **kw);
}

void set_error(const std::string& text, const std::vector<DeckDiagnostic>& diagnostics = {}) {
  py::object e = make_error(text, diagnostics);
  PyErr_SetObject(error_class.ptr(), e.ptr());
}

// A study's error as a diagnostic: the study file's line, column and key (its key path).
DeckDiagnostic study_diagnostic(const study::StudyError& e) {
  DeckDiagnostic d;
  d.where.file = e.where().file;
  d.where.line = e.where().line;
  d.where.column_begin = e.where().column;
  d.key = e.where().key;
  d.message = e.message();
  return d;
}

}  // namespace

void raise_error(const std::string& text, const std::vector<DeckDiagnostic>& diagnostics) {
  set_error(text, diagnostics);
  throw py::error_already_set();
}

std::string path_of(py::handle path) {
  py::object p = py::module_::import("os").attr("fspath")(path);
  if (!py::isinstance<py::str>(p)) throw py::type_error("expected a path as str or os.PathLike");
  return p.cast<std::string>();
}

py::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = to_python(v);
      return d;
    }
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& v : j) l.append(to_python(v));
      return l;
    }
    case nlohmann::json::value_t::string:
      return py::str(j.get<std::string>());
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.get<long long>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.get<unsigned long long>());
    case nlohmann::json::value_t::number_float:
      return py::float_(j.get<double>());
    default:
      return py::none();
  }
}

void bind_errors(py::module_& m) {
  py::dict scope;
  scope["__builtins__"] = py::module_::import("builtins");
  scope["__name__"] = "hsri3d";
  py::exec(kErrorClass, scope);
  py::object cls = scope["Error"];
  cls.attr("__module__") = "hsri3d";
  m.attr("Error") = cls;
  error_class = cls;
  // The engine's errors of bad input and of files, as hsri3d.Error. A run's own fatal errors
  // (Table 19) do not raise: they end the run (result.completed, result.stop_reason).
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const DeckError& e) {
      set_error(e.what(), e.diagnostics());
    } catch (const InjuryInputError& e) {
      set_error(e.what());
    } catch (const ResultsError& e) {
      set_error(e.what());
    } catch (const MovieFileError& e) {
      set_error(e.what());
    } catch (const SimulationError& e) {
      set_error(e.what());
    } catch (const study::StudyError& e) {
      set_error(e.what(), {study_diagnostic(e)});
    }
  });
}

}  // namespace hsri3d::python
