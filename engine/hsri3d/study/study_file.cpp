// The study file's reader (study_file.h, docs/studies.md).

#include "hsri3d/study/study_file.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "hsri3d/output/channels.h"
#include "hsri3d/output/results_csv.h"
#include "hsri3d/scenario/naming.h"
#include "hsri3d/scenario/units.h"

namespace hsri3d::study {

std::string StudyPlace::text() const {
  std::string s = file;
  if (line > 0) s += fmt::format(":{}:{}", line, column);
  if (!key.empty()) s += (s.empty() ? "" : ": ") + key;
  return s;
}

StudyError::StudyError(const StudyPlace& where, const std::string& message)
    : std::runtime_error(where.text() + ": " + message), where_(where), message_(message) {}

std::string study_fingerprint(const Study& study) {
  Fnv1a h;
  constexpr char separator = '\xff';  // separates the two texts (no UTF-8 text has this byte)
  h.add(study.file_text);
  h.add(std::string_view(&separator, 1));
  h.add(study.base_text);
  h.add(std::string_view(&separator, 1));
  return h.hex();
}

namespace {

class Reader {
 public:
  Reader(std::string file) : file_(std::move(file)) {}

  StudyPlace at(const YAML::Node& n, const std::string& key) const {
    const YAML::Mark m = n ? n.Mark() : YAML::Mark::null_mark();
    return StudyPlace{file_, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0, key};
  }
  [[noreturn]] void fail(const YAML::Node& n, const std::string& key, const std::string& what) {
    throw StudyError(at(n, key), what);
  }

  void keys(const YAML::Node& map, const std::string& path, const std::set<std::string>& allowed) {
    if (!map.IsMap()) fail(map, path, "expected a map of keys");
    std::vector<std::string> all(allowed.begin(), allowed.end());
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (allowed.count(k)) continue;
      const std::string near = scenario::did_you_mean(k, all);
      fail(it->first, path.empty() ? k : path + "." + k,
           "unknown key \"" + k + "\"" + (near.empty() ? "" : " (did you mean " + near + "?)"));
    }
  }

  double number(const YAML::Node& n, const std::string& key) {
    if (!n || !n.IsScalar()) fail(n, key, "expected a number");
    const std::string s = n.Scalar();
    try {
      std::size_t used = 0;
      const double v = std::stod(s, &used);
      if (used == s.size() && std::isfinite(v)) return v;
    } catch (const std::exception&) {
    }
    fail(n, key, "expected a number, found \"" + s + "\"");
  }

  std::vector<double> numbers(const YAML::Node& n, const std::string& key) {
    if (!n.IsSequence()) fail(n, key, "expected a list of numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < n.size(); ++i)
      out.push_back(number(n[i], key + "[" + std::to_string(i) + "]"));
    return out;
  }

  // A time "0.05 s" or "50 ms" (seconds when no unit is written).
  double seconds(const YAML::Node& n, const std::string& key) {
    if (!n || !n.IsScalar()) fail(n, key, "expected a time");
    std::string problem;
    const auto v = parse_value_with_unit(n.Scalar(), problem);
    if (!v) fail(n, key, "expected a time such as 0.05 s, found \"" + n.Scalar() + "\"");
    if (v->unit.empty()) return v->value;
    const Unit* u = find_unit(v->unit);
    if (!u || std::string(u->quantity) != "time")
      fail(n, key,
           "expected a time in " + units_of_quantity("time") + ", found \"" + n.Scalar() + "\"");
    return v->value * u->to_si;
  }

  long channel(const YAML::Node& n, const std::string& key) {
    if (!n.IsScalar()) fail(n, key, "expected a channel's number or key");
    const std::string s = n.Scalar();
    if (!s.empty() && s.find_first_not_of("0123456789") == std::string::npos) {
      const long number = std::stol(s);
      if (!channels::find_channel(number)) fail(n, key, channels::why_not_a_channel(number));
      return number;
    }
    const auto ch = channels::find_channel(std::string_view(s));
    if (!ch)
      fail(n, key,
           "no channel \"" + s +
               "\" (a channel is named by its number or its column key, e.g. "
               "11 or torso_x_accel; docs/results-format.md lists them)");
    return ch->number;
  }

  Distribution distribution(const YAML::Node& n, const std::string& key);
  Parameter parameter(const YAML::Node& key_node, const YAML::Node& n, const std::string& key);
  void design(const YAML::Node& n, Study& s);
  Response response(const YAML::Node& key_node, const YAML::Node& n, const std::string& key);

 private:
  std::string file_;
};

Distribution Reader::distribution(const YAML::Node& n, const std::string& key) {
  if (!n.IsMap() || n.size() != 1)
    fail(n, key, "expected one of uniform, normal, lognormal, truncated_normal with its values");
  const auto it = n.begin();
  const std::string kind = it->first.Scalar();
  const YAML::Node v = it->second;
  const std::string k = key + "." + kind;
  Distribution d;
  auto need = [&](const char* name) {
    const YAML::Node x = v[name];
    if (!x) fail(v, k, std::string("expected ") + name);
    return number(x, k + "." + name);
  };
  if (kind == "uniform") {
    keys(v, k, {"min", "max"});
    d.kind = Distribution::Kind::Uniform;
    d.a = need("min");
    d.b = need("max");
    if (!(d.b > d.a)) fail(v, k, fmt::format("max must exceed min, found {} and {}", d.a, d.b));
  } else if (kind == "normal" || kind == "truncated_normal") {
    const bool truncated = kind == "truncated_normal";
    if (truncated)
      keys(v, k, {"mean", "sd", "min", "max"});
    else
      keys(v, k, {"mean", "sd"});
    d.kind = truncated ? Distribution::Kind::TruncatedNormal : Distribution::Kind::Normal;
    d.a = need("mean");
    d.b = need("sd");
    if (!(d.b > 0)) fail(v, k + ".sd", fmt::format("must be positive, found {}", d.b));
    if (truncated) {
      d.min = need("min");
      d.max = need("max");
      if (!(d.max > d.min))
        fail(v, k, fmt::format("max must exceed min, found {} and {}", d.min, d.max));
    }
  } else if (kind == "lognormal") {
    keys(v, k, {"mu", "sigma"});
    d.kind = Distribution::Kind::Lognormal;
    d.a = need("mu");
    d.b = need("sigma");
    if (!(d.b > 0)) fail(v, k + ".sigma", fmt::format("must be positive, found {}", d.b));
  } else {
    const std::string near =
        scenario::did_you_mean(kind, {"uniform", "normal", "lognormal", "truncated_normal"});
    fail(it->first, k,
         "unknown distribution \"" + kind + "\"" +
             (near.empty() ? " (uniform, normal, lognormal or truncated_normal)"
                           : " (did you mean " + near + "?)"));
  }
  return d;
}

Parameter Reader::parameter(const YAML::Node& key_node, const YAML::Node& n,
                            const std::string& key) {
  Parameter p;
  p.name = key_node.Scalar();
  p.where = at(key_node, key);
  keys(n, key, {"path", "paths", "pulse_scale", "unit", "range", "distribution", "levels"});
  const int given = (n["path"] ? 1 : 0) + (n["paths"] ? 1 : 0) + (n["pulse_scale"] ? 1 : 0);
  if (given != 1)
    fail(n, key,
         "give one of path (a scenario key path), paths (several moved together) or "
         "pulse_scale (amplitude or time)");
  if (n["path"]) {
    if (!n["path"].IsScalar()) fail(n["path"], key + ".path", "expected a key path");
    p.paths.push_back(n["path"].Scalar());
  } else if (n["paths"]) {
    const YAML::Node ps = n["paths"];
    if (!ps.IsSequence() || ps.size() == 0)
      fail(ps, key + ".paths", "expected a list of key paths");
    for (std::size_t i = 0; i < ps.size(); ++i) p.paths.push_back(ps[i].Scalar());
  } else {
    const std::string s = n["pulse_scale"].Scalar();
    if (s == "amplitude")
      p.kind = Parameter::Kind::PulseAmplitude;
    else if (s == "time")
      p.kind = Parameter::Kind::PulseTime;
    else
      fail(n["pulse_scale"], key + ".pulse_scale",
           "expected amplitude or time, found \"" + s + "\"");
    if (n["unit"]) fail(n["unit"], key + ".unit", "a pulse scale is a factor without a unit");
  }
  if (n["unit"]) p.unit = n["unit"].Scalar();
  if (n["range"] && n["distribution"])
    fail(n, key, "give range (uniform) or distribution, not both");
  if (n["range"]) {
    const auto r = numbers(n["range"], key + ".range");
    if (r.size() != 2 || !(r[1] > r[0]))
      fail(n["range"], key + ".range", "expected [min, max] with max above min");
    p.distribution = Distribution{Distribution::Kind::Uniform, r[0], r[1], 0, 0};
  }
  if (n["distribution"]) p.distribution = distribution(n["distribution"], key + ".distribution");
  if (p.distribution) {
    // Every value a design draws lies between these two quantiles (the quantile rises with the
    // probability), so a distribution whose ends are finite plans finite values only.
    const YAML::Node where = n["range"] ? n["range"] : n["distribution"];
    const std::string k = key + (n["range"] ? ".range" : ".distribution");
    for (const bool least : {true, false}) {
      const double v = p.distribution->quantile(least ? kLeastDraw : kGreatestDraw);
      if (!std::isfinite(v))
        fail(where, k,
             fmt::format("its values reach {} at the probability {}, the {} a design draws; a "
                         "value must lie within +-1.8e308 (a double): narrow the distribution",
                         v, least ? "2^-54" : "1 - 2^-53", least ? "least" : "greatest"));
    }
  }
  if (n["levels"]) {
    p.levels = numbers(n["levels"], key + ".levels");
    if (p.levels.empty()) fail(n["levels"], key + ".levels", "a grid needs at least one level");
  }
  return p;
}

void Reader::design(const YAML::Node& n, Study& s) {
  Design& d = s.design;
  d.where = at(n, "design");
  keys(n, "design", {"type", "runs", "base_runs", "seed", "cases"});
  if (!n["type"])
    fail(n, "design",
         "expected type (grid, cases, monte_carlo, latin_hypercube, "
         "sobol or saltelli)");
  const std::string type = n["type"].Scalar();
  std::vector<std::string> names;
  bool found = false;
  for (const auto& [name, kind] : kDesignNames) {
    names.push_back(name);
    if (name == type) {
      d.kind = kind;
      found = true;
    }
  }
  if (!found) {
    const std::string near = scenario::did_you_mean(type, names);
    fail(n["type"], "design.type",
         "unknown design \"" + type + "\"" + (near.empty() ? "" : " (did you mean " + near + "?)"));
  }
  auto whole = [&](const char* key) -> std::int64_t {
    const YAML::Node x = n[key];
    const double v = number(x, std::string("design.") + key);
    if (v != std::floor(v) || v < 0 || v > 1e9)
      fail(x, std::string("design.") + key, fmt::format("expected a whole number, found {}", v));
    return static_cast<std::int64_t>(v);
  };
  if (n["seed"]) d.seed = static_cast<std::uint64_t>(whole("seed"));
  const bool sampled = d.kind == Design::Kind::MonteCarlo ||
                       d.kind == Design::Kind::LatinHypercube || d.kind == Design::Kind::Sobol;
  const char* count_key = d.kind == Design::Kind::Saltelli ? "base_runs" : "runs";
  if (sampled || d.kind == Design::Kind::Saltelli) {
    if (!n[count_key]) fail(n, "design", std::string("a ") + type + " design needs " + count_key);
    d.runs = whole(count_key);
    if (d.runs == 0)
      fail(n[count_key], std::string("design.") + count_key, "a design with no runs");
  }
  if (d.kind == Design::Kind::Cases) {
    const YAML::Node cs = n["cases"];
    if (!cs || !cs.IsSequence() || cs.size() == 0)
      fail(cs ? cs : n, "design.cases", "a design with no runs: expected a list of cases");
    for (std::size_t i = 0; i < cs.size(); ++i) {
      const std::string ck = "design.cases[" + std::to_string(i) + "]";
      std::set<std::string> allowed;
      for (const Parameter& p : s.parameters) allowed.insert(p.name);
      keys(cs[i], ck, allowed);
      std::vector<double> row;
      for (const Parameter& p : s.parameters) {
        if (!cs[i][p.name]) fail(cs[i], ck, "the case gives no value of " + p.name);
        row.push_back(number(cs[i][p.name], ck + "." + p.name));
      }
      d.cases.push_back(std::move(row));
    }
  }
}

Response Reader::response(const YAML::Node& key_node, const YAML::Node& n, const std::string& key) {
  Response r;
  r.name = key_node.Scalar();
  r.where = at(key_node, key);
  keys(n, key, {"channel", "of", "at", "criterion", "severity_index", "exceedance"});
  using K = Response::Kind;
  if (n["channel"]) {
    r.channel = channel(n["channel"], key + ".channel");
    if (n["at"]) {
      r.kind = K::ChannelAt;
      r.time = seconds(n["at"], key + ".at");
      if (n["of"]) fail(n["of"], key + ".of", "give of (max, min, peak_time) or at, not both");
      return r;
    }
    const std::string of = n["of"] ? n["of"].Scalar() : "max";
    if (of == "max")
      r.kind = K::ChannelMax;
    else if (of == "min")
      r.kind = K::ChannelMin;
    else if (of == "peak_time")
      r.kind = K::ChannelPeakTime;
    else
      fail(n["of"], key + ".of", "expected max, min or peak_time, found \"" + of + "\"");
    return r;
  }
  if (n["criterion"]) {
    r.kind = K::Criterion;
    r.target = n["criterion"].Scalar();
    return r;
  }
  if (n["severity_index"]) {
    r.kind = K::SeverityIndex;
    return r;
  }
  if (n["exceedance"]) {
    r.target = n["exceedance"].Scalar();
    const std::string of = n["of"] ? n["of"].Scalar() : "count";
    if (of == "count")
      r.kind = K::ExceedCount;
    else if (of == "duration")
      r.kind = K::ExceedDuration;
    else
      fail(n["of"], key + ".of", "expected count or duration, found \"" + of + "\"");
    return r;
  }
  fail(n, key, "expected channel, criterion, severity_index or exceedance");
}

}  // namespace

Study read_study_text(const std::string& text, const std::string& path) {
  Reader rd(path);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw StudyError(StudyPlace{path, e.mark.line + 1, e.mark.column + 1, ""},
                     "not YAML: " + e.msg);
  }
  Study s;
  s.file = path;
  s.file_text = text;
  s.name = std::filesystem::path(path).stem().string();
  if (!root.IsMap()) rd.fail(root, "", "expected a study: a map beginning with hsri3d_study: 1");
  rd.keys(root, "",
          {kStudyKey, "name", "base", "parameters", "design", "responses", "time_histories"});
  if (!root[kStudyKey] || root[kStudyKey].Scalar() != std::to_string(kStudyVersion))
    rd.fail(root, kStudyKey,
            fmt::format("a study file begins with {}: {}", kStudyKey, kStudyVersion));
  if (root["name"]) s.name = root["name"].Scalar();
  if (!root["base"]) rd.fail(root, "base", "expected base: the scenario or deck the study varies");
  s.base_where = rd.at(root["base"], "base");
  const std::filesystem::path base = root["base"].Scalar();
  // Absolute, so that the database names a base its report can find from any folder.
  s.base_path = std::filesystem::absolute(
                    base.is_absolute() ? base : std::filesystem::path(path).parent_path() / base)
                    .lexically_normal()
                    .string();
  const YAML::Node ps = root["parameters"];
  if (!ps || !ps.IsMap() || ps.size() == 0)
    rd.fail(ps ? ps : root, "parameters", "expected a map of parameters (at least one)");
  for (auto it = ps.begin(); it != ps.end(); ++it)
    s.parameters.push_back(rd.parameter(it->first, it->second, "parameters." + it->first.Scalar()));
  if (!root["design"]) rd.fail(root, "design", "expected design");
  rd.design(root["design"], s);
  const YAML::Node rs = root["responses"];
  if (!rs || !rs.IsMap() || rs.size() == 0)
    rd.fail(rs ? rs : root, "responses", "expected a map of responses (at least one)");
  for (auto it = rs.begin(); it != rs.end(); ++it)
    s.responses.push_back(rd.response(it->first, it->second, "responses." + it->first.Scalar()));
  std::set<std::string> names;
  for (const Parameter& p : s.parameters) names.insert(p.name);
  for (const Response& r : s.responses)
    if (!names.insert(r.name).second)
      throw StudyError(r.where, "the name " + r.name + " is also a parameter's");
  if (const YAML::Node th = root["time_histories"]) {
    if (!th.IsSequence()) rd.fail(th, "time_histories", "expected a list of channels");
    for (std::size_t i = 0; i < th.size(); ++i)
      s.time_history_channels.push_back(
          rd.channel(th[i], "time_histories[" + std::to_string(i) + "]"));
  }
  return s;
}

Study read_study_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw StudyError(StudyPlace{path, 0, 0, ""}, "no such file");
  std::ostringstream text;
  text << in.rdbuf();
  return read_study_text(text.str(), path);
}

}  // namespace hsri3d::study
