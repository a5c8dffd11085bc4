// Values of a Scenario read and changed by the scenario's names (docs/scenario.md):
//   s.belts["left_shoulder"].slack = 1.0          s.contacts["seat_cushion"].k1 = 300.0
//   s.set("runs[1].belts.left_shoulder.slack", "25 mm")
// A number given from Python is in the unit of its card field (the report's: in, lb, s, deg),
// as the printed pages and the channels are; a string carries its own unit ("25 mm"). Every
// change is written into the scenario document, which is read and compiled again with every
// check of the reader (range checks, unknown keys with "did you mean", key paths) before the
// change is kept: a change the reader refuses raises hsri3d.Error and leaves the Scenario as it
// was.
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <sstream>
#include <variant>

#include "bindings.h"
#include "hsri3d/scenario/naming.h"
#include "hsri3d/scenario/scenario.h"
#include "hsri3d/scenario/schema_keys.h"
#include "hsri3d/scenario/units.h"

namespace hsri3d::python {
namespace {

using Step = std::variant<std::string, std::size_t>;  // a key, or a list item
using Path = std::vector<Step>;

std::string path_text(const Path& path) {
  std::string out;
  for (const Step& s : path) {
    if (const auto* k = std::get_if<std::string>(&s))
      out += (out.empty() ? "" : ".") + *k;
    else
      out += "[" + std::to_string(std::get<std::size_t>(s)) + "]";
  }
  return out;
}

// "belts.left_shoulder.anchor[0]" -> steps; raises ValueError on a malformed path.
Path parse_path(const std::string& text) {
  Path out;
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] == '.') {
      ++i;
      continue;
    }
    if (text[i] == '[') {
      const auto end = text.find(']', i);
      if (end == std::string::npos) throw py::value_error("key path \"" + text + "\": no ]");
      out.emplace_back(static_cast<std::size_t>(std::stoul(text.substr(i + 1, end - i - 1))));
      i = end + 1;
      continue;
    }
    const auto end = text.find_first_of(".[", i);
    out.emplace_back(text.substr(i, end == std::string::npos ? std::string::npos : end - i));
    i = end == std::string::npos ? text.size() : end;
  }
  return out;
}

// The key pattern (scenario/schema_keys.h) of a leaf path: names match "*", items "[]"; the
// steps "runs[n]" of a scenario's later runs are dropped (each run holds the keys of one deck).
const scenario::KeyPattern* pattern_of(const Path& path) {
  std::vector<std::string> tokens;
  std::size_t start = 0;
  if (path.size() >= 2 && std::holds_alternative<std::string>(path[0]) &&
      std::get<std::string>(path[0]) == "runs" && std::holds_alternative<std::size_t>(path[1]))
    start = 2;
  for (std::size_t i = start; i < path.size(); ++i)
    tokens.push_back(std::holds_alternative<std::string>(path[i]) ? std::get<std::string>(path[i])
                                                                  : "[]");
  for (const scenario::KeyPattern& p : scenario::deck_key_patterns()) {
    std::vector<std::string> pt;
    std::size_t i = 0;
    while (i < p.pattern.size()) {
      if (p.pattern[i] == '.') {
        ++i;
      } else if (p.pattern.compare(i, 2, "[]") == 0) {
        pt.push_back("[]");
        i += 2;
      } else {
        const auto end = p.pattern.find_first_of(".[", i);
        pt.push_back(p.pattern.substr(i, end == std::string::npos ? std::string::npos : end - i));
        i = end == std::string::npos ? p.pattern.size() : end;
      }
    }
    if (pt.size() != tokens.size()) continue;
    bool match = true;
    for (std::size_t k = 0; k < pt.size() && match; ++k)
      match = pt[k] == tokens[k] || (pt[k] == "*" && tokens[k] != "[]");
    if (match) return &p;
  }
  return nullptr;
}

// The card units a pattern allows ("s|g|deg/s^2" for pulse points).
std::vector<std::string> card_units(const scenario::KeyPattern& p) {
  std::vector<std::string> out;
  std::stringstream s(p.unit);
  for (std::string u; std::getline(s, u, '|');)
    if (!u.empty()) out.push_back(u);
  return out;
}

// The card unit of the same quantity as `written` (a value already there), or "".
std::string card_unit_for(const scenario::KeyPattern& p, const std::string& written) {
  const std::vector<std::string> units = card_units(p);
  if (units.size() == 1) return units.front();
  const Unit* w = find_unit(written);
  for (const std::string& u : units) {
    const Unit* c = find_unit(u);
    if (w && c && std::string(w->quantity) == c->quantity) return u;
  }
  return "";
}

// A scalar of the document as a Python value: numbers in their card field's unit.
py::object scalar_value(const YAML::Node& n, const Path& path) {
  const std::string text = n.Scalar();
  const scenario::KeyPattern* p = pattern_of(path);
  const std::string kind = p ? p->kind : "";
  if (kind == "flag" || text == "true" || text == "false") return py::bool_(text == "true");
  if (kind == "text" || kind == "choice" || kind == "name") return py::str(text);
  std::string problem;
  const auto v = parse_value_with_unit(text, problem);
  if (!v) return py::str(text);
  if (kind == "integer") return py::int_(static_cast<long long>(v->value));
  if (p && !v->unit.empty()) {
    const Unit* from = find_unit(v->unit);
    const Unit* to = find_unit(card_unit_for(*p, v->unit));
    if (from && to && std::string(from->quantity) == to->quantity)
      return py::float_(convert_unit(v->value, *from, *to));
  }
  return py::float_(v->value);
}

// Shortest text that reads back as the same double.
std::string number_text(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  for (int digits = 6; digits < 17; ++digits) {
    std::ostringstream t;
    t.precision(digits);
    t << v;
    if (std::stod(t.str()) == v) return t.str();
  }
  return s.str();
}

// A Python value as the scalar text the scenario writes at `path`; `old` is the value there.
std::string scalar_text(py::handle value, const Path& path, const YAML::Node& old) {
  const scenario::KeyPattern* p = pattern_of(path);
  const std::string where = path_text(path);
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) {
    const double v = value.cast<double>();
    if (!p || p->kind == "integer" || p->unit.empty()) {
      if (p && p->kind == "integer") return std::to_string(value.cast<long long>());
      return number_text(v);
    }
    std::string written;
    if (old && old.IsScalar()) {
      std::string problem;
      if (const auto w = parse_value_with_unit(old.Scalar(), problem)) written = w->unit;
    }
    const std::string unit = card_unit_for(*p, written);
    if (unit.empty())
      raise_error(where + ": a number here may be in " + p->unit +
                  "; give it with its unit, e.g. \"0.1 s\"");
    return number_text(v) + " " + unit;
  }
  throw py::type_error(where + ": expected a number, a string or a bool, not " +
                       std::string(py::str(value.get_type().attr("__name__"))));
}

YAML::Node to_node(py::handle value, const Path& path, const YAML::Node& old) {
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    YAML::Node seq(YAML::NodeType::Sequence);
    seq.SetStyle(YAML::EmitterStyle::Flow);
    std::size_t i = 0;
    for (py::handle item : value) {
      Path ip = path;
      ip.emplace_back(i);
      const YAML::Node o = old && old.IsSequence() && i < old.size() ? old[i] : YAML::Node();
      seq.push_back(to_node(item, ip, o));
      ++i;
    }
    return seq;
  }
  return YAML::Node(scalar_text(value, path, old));
}

// The node at `path` (an undefined node when a step is missing); `missing` gets the step. Nodes
// are rebound with reset(): a YAML::Node's operator= would write into the node it refers to.
YAML::Node find(const YAML::Node& root, const Path& path, std::size_t* missing = nullptr) {
  YAML::Node n;
  n.reset(root);
  for (std::size_t i = 0; i < path.size(); ++i) {
    const YAML::Node& here = n;  // const lookups: no entry is made for a missing key
    YAML::Node next;
    bool found = false;
    if (const auto* k = std::get_if<std::string>(&path[i])) {
      if (here.IsMap() && here[*k]) {
        next.reset(here[*k]);
        found = true;
      }
    } else if (here.IsSequence() && std::get<std::size_t>(path[i]) < here.size()) {
      next.reset(here[std::get<std::size_t>(path[i])]);
      found = true;
    }
    if (!found) {
      if (missing) *missing = i;
      return YAML::Node(YAML::NodeType::Undefined);
    }
    n.reset(next);
  }
  return n;
}

[[noreturn]] void no_such_key(const YAML::Node& root, const Path& path, std::size_t missing) {
  Path parent(path.begin(), path.begin() + static_cast<long>(missing));
  const YAML::Node at = find(root, parent);
  if (std::holds_alternative<std::size_t>(path[missing]))
    throw py::index_error(path_text(Path(path.begin(), path.begin() + missing + 1)) +
                          ": no such list item (the list has " + std::to_string(at.size()) + ")");
  std::string text =
      "no " + path_text(Path(path.begin(), path.begin() + missing + 1)) + " in the scenario";
  if (const auto* k = std::get_if<std::string>(&path[missing]); k && at.IsMap()) {
    std::vector<std::string> keys;
    for (const auto& kv : at) keys.push_back(kv.first.Scalar());
    const std::string near = scenario::did_you_mean(*k, keys);
    if (!near.empty()) text += " (did you mean " + near + "?)";
    std::string all;
    for (const auto& key : keys) all += (all.empty() ? "" : ", ") + key;
    text += "; there: " + all;
  }
  throw py::key_error(text);
}

struct Node {
  std::shared_ptr<ScenarioFile> file;
  Path path;
};

py::object value_at(const std::shared_ptr<ScenarioFile>& f, const Path& path) {
  const YAML::Node root = YAML::Load(f->yaml);
  std::size_t missing = 0;
  const YAML::Node n = find(root, path, &missing);
  if (!n.IsDefined()) no_such_key(root, path, missing);
  if (n.IsScalar()) return scalar_value(n, path);
  // A list of scalars (a vector, a list of names) is returned as a Python list of its values.
  if (n.IsSequence()) {
    bool scalars = true;
    for (const auto& item : n) scalars &= item.IsScalar();
    if (scalars) {
      py::list out;
      for (std::size_t i = 0; i < n.size(); ++i) {
        Path ip = path;
        ip.emplace_back(i);
        out.append(scalar_value(n[i], ip));
      }
      return out;
    }
  }
  if (n.IsNull()) return py::none();
  return py::cast(Node{f, path});
}

// Writes `value` at `path`, reads the document again and keeps the change only if it reads.
void set_at(const std::shared_ptr<ScenarioFile>& f, const Path& path, py::handle value) {
  if (path.empty()) throw py::key_error("an empty key path");
  YAML::Node root = YAML::Load(f->yaml);
  Path parent(path.begin(), path.end() - 1);
  std::size_t missing = 0;
  YAML::Node at = find(root, parent, &missing);
  if (!at.IsDefined()) no_such_key(root, parent, missing);
  const YAML::Node old = find(root, path);
  const YAML::Node node = to_node(value, path, old);
  if (const auto* k = std::get_if<std::string>(&path.back())) {
    if (!at.IsMap()) raise_error(path_text(parent) + " is not a map of names");
    at[*k] = node;
  } else {
    const std::size_t i = std::get<std::size_t>(path.back());
    if (!at.IsSequence() || i >= at.size())
      throw py::index_error(path_text(path) + ": no such list item");
    at[i] = node;
  }
  YAML::Emitter out;
  out << root;
  const std::string yaml = std::string(out.c_str()) + "\n";
  DeckSet set;
  {
    py::gil_scoped_release release;
    try {
      set = read_scenario_text(yaml, f->source);
    } catch (const DeckError& e) {
      py::gil_scoped_acquire acquire;
      // The diagnostics' lines are those of the changed document (scenario.to_yaml() with the
      // change); its key path names what was refused.
      raise_error(e.what(), e.diagnostics());
    }
  }
  for (Model& m : set.decks) m.scenario = yaml;
  f->yaml = yaml;
  f->set = std::move(set);
  f->changed = true;
}

Path child(const Path& p, Step s) {
  Path out = p;
  out.push_back(std::move(s));
  return out;
}

Step step_of(py::handle key) {
  if (py::isinstance<py::int_>(key)) {
    const long long i = key.cast<long long>();
    if (i < 0) throw py::index_error("negative list index");
    return static_cast<std::size_t>(i);
  }
  return key.cast<std::string>();
}

py::list keys_at(const std::shared_ptr<ScenarioFile>& f, const Path& path) {
  py::list out;
  const YAML::Node n = path.empty() ? YAML::Load(f->yaml) : find(YAML::Load(f->yaml), path);
  if (n.IsMap())
    for (const auto& kv : n) out.append(kv.first.Scalar());
  return out;
}

std::string yaml_at(const std::shared_ptr<ScenarioFile>& f, const Path& path) {
  YAML::Emitter out;
  out << find(YAML::Load(f->yaml), path);
  return out.c_str();
}

py::object getattr_or_raise(const std::shared_ptr<ScenarioFile>& f, const Path& path) {
  try {
    return value_at(f, path);
  } catch (py::key_error& e) {
    throw py::attribute_error(e.what());
  }
}

}  // namespace

void bind_scenario_values(py::module_& m) {
  py::class_<Node>(m, "ScenarioNode",
                   "A map or list of a Scenario's document, by the scenario's names: "
                   "node.key or node[\"name\"] reads, assignment changes (with the reader's "
                   "checks). Numbers are in the card field's unit (in, lb, s, deg).")
      .def("__getattr__",
           [](const Node& n, const std::string& k) {
             return getattr_or_raise(n.file, child(n.path, k));
           })
      .def("__setattr__", [](const Node& n, const std::string& k,
                             py::handle v) { set_at(n.file, child(n.path, k), v); })
      .def("__getitem__",
           [](const Node& n, py::handle k) { return value_at(n.file, child(n.path, step_of(k))); })
      .def("__setitem__", [](const Node& n, py::handle k,
                             py::handle v) { set_at(n.file, child(n.path, step_of(k)), v); })
      .def("__contains__",
           [](const Node& n, const std::string& k) {
             return find(YAML::Load(n.file->yaml), child(n.path, k)).IsDefined();
           })
      .def("__len__", [](const Node& n) { return find(YAML::Load(n.file->yaml), n.path).size(); })
      .def(
          "keys", [](const Node& n) { return keys_at(n.file, n.path); }, "The keys of a map.")
      .def("__dir__", [](const Node& n) { return keys_at(n.file, n.path); })
      .def_property_readonly(
          "path", [](const Node& n) { return path_text(n.path); }, "Its key path.")
      .def(
          "to_yaml", [](const Node& n) { return yaml_at(n.file, n.path); },
          "This part of the document as YAML.")
      .def("__repr__", [](const Node& n) {
        return "<hsri3d.ScenarioNode " + path_text(n.path) + ">\n" + yaml_at(n.file, n.path);
      });

  auto cls = py::reinterpret_borrow<py::class_<ScenarioFile, std::shared_ptr<ScenarioFile>>>(
      m.attr("Scenario"));
  cls.def("__getattr__", [](const std::shared_ptr<ScenarioFile>& f,
                            const std::string& k) { return getattr_or_raise(f, {k}); })
      .def("__setattr__", [](const std::shared_ptr<ScenarioFile>& f, const std::string& k,
                             py::handle v) { set_at(f, {k}, v); })
      .def(
          "get",
          [](const std::shared_ptr<ScenarioFile>& f, const std::string& path) {
            return value_at(f, parse_path(path));
          },
          py::arg("path"),
          "The value at a key path (\"belts.left_shoulder.slack\", \"runs[1].title\"): numbers "
          "in their card field's unit. Raises KeyError for a path not in the document.")
      .def(
          "set",
          [](const std::shared_ptr<ScenarioFile>& f, const std::string& path, py::handle v) {
            set_at(f, parse_path(path), v);
          },
          py::arg("path"), py::arg("value"),
          "Changes the value at a key path: a number in the card field's unit, a string with "
          "its unit (\"25 mm\"), a bool, or a list. The document is read again with every check "
          "of the reader; a change it refuses raises hsri3d.Error and changes nothing.")
      .def(
          "keys", [](const std::shared_ptr<ScenarioFile>& f) { return keys_at(f, {}); },
          "The top keys of the document.")
      .def("__dir__", [](const std::shared_ptr<ScenarioFile>& f) { return keys_at(f, {}); });
}

}  // namespace hsri3d::python
