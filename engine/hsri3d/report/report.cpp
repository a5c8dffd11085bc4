// The self-contained HTML report (docs/report.md).
#include "hsri3d/report/report.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hsri3d/mechanics/rotation.h"
#include "hsri3d/output/movie_file.h"
#include "hsri3d/picture/plot.h"
#include "hsri3d/picture/stick_figure.h"
#include "hsri3d_web_bundle_path.h"

namespace hsri3d::report {

using nlohmann::json;

namespace {

namespace fs = std::filesystem;

// The folder of the running program (Linux: /proc/self/exe); empty when it cannot be told.
fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

// True when `dir` is `root` or inside it (both made canonical as far as they exist).
bool is_within(const fs::path& dir, const fs::path& root) {
  std::error_code ec;
  const fs::path d = fs::weakly_canonical(dir, ec);
  if (ec) return false;
  const fs::path r = fs::weakly_canonical(root, ec);
  if (ec) return false;
  const fs::path rel = d.lexically_relative(r);
  return !rel.empty() && *rel.begin() != "..";
}

}  // namespace

std::vector<std::string> bundle_candidates() {
  std::vector<std::string> list;
  if (const char* env = std::getenv("HSRI3D_WEB_BUNDLE"); env && *env) list.emplace_back(env);
  const fs::path exe_dir = executable_dir();
  // The build tree's programs and tests use the bundle npm builds into the source tree; a
  // program anywhere else never reads the source tree, even when it is still on the disk.
  if (!exe_dir.empty() && is_within(exe_dir, HSRI3D_BUILD_DIR))
    list.emplace_back(HSRI3D_WEB_BUNDLE_PATH);
  // An installed program: <prefix>/bin/hsri3d finds <prefix>/share/hsri3d/report.bundle.js,
  // wherever the prefix was moved to.
  if (!exe_dir.empty())
    list.push_back((exe_dir / HSRI3D_INSTALLED_WEB_BUNDLE_FROM_BIN).lexically_normal().string());
  // A user's own program linked against the installed library lives elsewhere: the prefix the
  // build was configured for.
  // (The same place as the one before when the program runs from the configured prefix.)
  if (list.empty() || list.back() != HSRI3D_INSTALLED_WEB_BUNDLE)
    list.emplace_back(HSRI3D_INSTALLED_WEB_BUNDLE);
  return list;
}

std::string default_bundle_path() {
  const std::vector<std::string> list = bundle_candidates();
  for (const auto& path : list)
    if (fs::is_regular_file(path)) return path;
  return list.front();
}

std::string load_web_bundle(const std::string& path_in) {
  const std::string path = path_in.empty() ? default_bundle_path() : path_in;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (!path_in.empty())
      throw ReportError(fmt::format(
          "the report front end is not built: {} is missing. Build it with: cd web && npm ci && "
          "npm run build",
          path));
    throw ReportError(fmt::format(
        "the report front end (report.bundle.js) is not found; looked for: {}. In a source "
        "checkout build it with: cd web && npm ci && npm run build; an installed hsri3d has it "
        "in <prefix>/{}; or name it with --bundle or the HSRI3D_WEB_BUNDLE environment variable",
        fmt::join(bundle_candidates(), ", "), HSRI3D_INSTALL_WEB_BUNDLE));
  }
  std::ostringstream s;
  s << in.rdbuf();
  if (s.str().empty())
    throw ReportError(
        fmt::format("{} is empty: rebuild it with: cd web && npm ci && npm run build", path));
  return s.str();
}

std::string html_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

namespace {

// JSON inside <script>: "</" would end the element early; "<\/" means the same in JSON.
std::string script_safe(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '<' && i + 1 < s.size() && s[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else {
      out += s[i];
    }
  }
  return out;
}

// Code inside <script>: only "</script" ends it; esbuild's output has none, but a bundle that did
// would be broken silently, so it is escaped (inside JS strings "<\/script" is the same text).
std::string script_end_safe(const std::string& s) {
  std::string out = s;
  for (size_t i = out.find("</script"); i != std::string::npos; i = out.find("</script", i + 2))
    out.replace(i, 2, "<\\/");
  return out;
}

json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

std::string quantity_name(const std::string& unit) {
  if (unit == "in") return "DISPLACEMENT";
  if (unit == "in/s") return "VELOCITY";
  if (unit == "g") return "ACCELERATION";
  if (unit == "deg") return "ANGLE";
  if (unit == "deg/s") return "ANGULAR VELOCITY";
  if (unit == "deg/s^2" || unit == "rad/s^2") return "ANGULAR ACCELERATION";
  if (unit == "lb") return "FORCE";
  if (unit == "in-lb") return "MOMENT";
  return "VALUE";
}

json chart_json(const picture::Chart& c) {
  json j = {{"id", c.id},
            {"group", c.group},
            {"title", c.title},
            {"unit", c.unit},
            {"quantity", quantity_name(c.unit)}};
  json series = json::array();
  for (const auto& s : c.series)
    series.push_back({{"name", s.name}, {"t", s.t}, {"v", s.v}, {"reference", s.reference}});
  j["series"] = series;
  return j;
}

}  // namespace

json report_data(const RunResult& run, const ReportOptions& options) {
  json data;
  data["title"] = run.model.title;
  json charts = json::array();
  for (const auto& c : picture::run_charts(run)) charts.push_back(chart_json(c));
  if (!options.reference_dir.empty()) {
    for (auto c : picture::reference_charts(run, options.reference_dir)) {
      c.group = "Report comparison: " + c.group;
      charts.push_back(chart_json(c));
    }
  }
  // Test overlays: one chart per rated pair, the test curve as the (dashed) reference.
  if (options.correlation.is_object())
    for (const auto& c : options.correlation.value("channels", json::array())) {
      const auto& cur = c.at("curves");
      const std::string ours = c.at("ours").value("name", ""),
                        code = c.at("ours").value("code", "");
      json chart = {
          {"id", "test-" + code},
          {"group", "Test comparison (ISO/TS 18571)"},
          {"title", fmt::format("{} - rating {:.3f} ({})", ours, c.at("rating").get<double>(),
                                c.at("grade").get<std::string>())},
          {"unit", c.at("unit")},
          {"quantity", "SI"}};
      chart["series"] = json::array({{{"name", "hsri3d " + code},
                                      {"t", cur.at("ours").at("t")},
                                      {"v", cur.at("ours").at("x")},
                                      {"reference", false}},
                                     {{"name", "test " + c.at("test").value("code", "") + " " +
                                                   c.at("test").value("name", "")},
                                      {"t", cur.at("test").at("t")},
                                      {"v", cur.at("test").at("x")},
                                      {"reference", true}}});
      charts.push_back(chart);
    }
  data["charts"] = charts;

  // Motion: inertial simulator coordinates (in); the front end converts to the stick system.
  json motion;
  json times = json::array(), guys = json::array(), vehicle = json::array();
  json lines = json::array();
  for (const auto& l : picture::connectivity())
    lines.push_back({l.from, l.to, l.intensity, l.may_be_absent ? 1 : 0});
  motion["lines"] = lines;
  const auto scenes = picture::scenes_from_run(run, options.omega, true);
  json ellipsoids = json::array(), surfaces = json::array(), belts = json::array();
  if (!scenes.empty()) {
    for (const auto& e : scenes[0].ellipsoids) {
      const Ellipsoid* src = run.model.ellipsoid(e.number);
      ellipsoids.push_back({{"number", e.number},
                            {"name", src ? src->name : ""},
                            {"semiaxes", vec(e.semiaxes)},
                            {"frames", json::array()}});
    }
    for (const auto& s : scenes[0].surfaces) {
      const ContactSurface* src = run.model.contact(s.number);
      surfaces.push_back(
          {{"number", s.number}, {"name", src ? src->name : ""}, {"frames", json::array()}});
    }
    for (int b = 0; b < kBeltSegments; ++b)
      if (run.model.belts[b].used)
        belts.push_back({{"index", b}, {"name", belt_name(b)}, {"frames", json::array()}});
  }
  for (size_t k = 0; k < scenes.size(); ++k) {
    const auto& s = scenes[k];
    times.push_back(s.time);
    json g = json::array();
    for (const auto& p : s.guy) g.push_back(vec(p));
    guys.push_back(g);
    const Mat3 a = euler_matrix(s.vehicle.angles);
    vehicle.push_back(
        {{"p", vec(s.vehicle.position)},
         {"R", {a(0, 0), a(0, 1), a(0, 2), a(1, 0), a(1, 1), a(1, 2), a(2, 0), a(2, 1), a(2, 2)}}});
    for (size_t i = 0; i < s.ellipsoids.size() && i < ellipsoids.size(); ++i) {
      const auto& e = s.ellipsoids[i];
      json f = {e.center.x(), e.center.y(), e.center.z()};
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) f.push_back(e.axes(r, c));
      ellipsoids[i]["frames"].push_back(f);
    }
    for (size_t i = 0; i < s.surfaces.size() && i < surfaces.size(); ++i) {
      json f = json::array();
      for (const auto& c : s.surfaces[i].corners)
        for (int d = 0; d < 3; ++d) f.push_back(c[d]);
      surfaces[i]["frames"].push_back(f);
    }
    // Every used belt gets a frame at every time: zero length when the run lists none.
    for (auto& b : belts) {
      const int index = b["index"];
      const BeltState& st = run.points[k].belts[index];
      b["frames"].push_back({st.anchor.x(), st.anchor.y(), st.anchor.z(), st.attachment.x(),
                             st.attachment.y(), st.attachment.z(), st.force});
    }
  }
  motion["times"] = times;
  motion["guy"] = guys;
  motion["vehicle"] = vehicle;
  motion["ellipsoids"] = ellipsoids;
  motion["surfaces"] = surfaces;
  motion["belts"] = belts;
  data["motion"] = motion;
  return data;
}

namespace {

std::string num(double v, int digits = 4) {
  if (!std::isfinite(v)) return "-";
  return fmt::format("{:.{}g}", v, digits);
}

std::string row(std::initializer_list<std::string> cells, bool head = false) {
  std::string r = "<tr>";
  for (const auto& c : cells) r += (head ? "<th>" : "<td>") + c + (head ? "</th>" : "</td>");
  return r + "</tr>\n";
}

std::string input_summary(const RunResult& run) {
  const Model& m = run.model;
  std::string h;
  h += "<table class=\"kv\">\n";
  h += row({"Title (V card)", html_escape(m.title)});
  h += row({"Deck", html_escape(m.source) + fmt::format(" (deck {})", m.deck_number)});
  h += row({"Run time T<sub>max</sub>", num(m.switches.t_max) + " s"});
  h += row({"Maximum step / print step",
            num(m.controls.dt_max) + " s / " + num(m.controls.dt_print) + " s"});
  h += row({"Gravity", num(m.switches.gravity) + " in/s<sup>2</sup>"});
  h += row({"Status", run.completed ? std::string("completed to ") + num(run.stop_time) + " s"
                                    : "stopped at " + num(run.stop_time) +
                                          " s: " + html_escape(run.stop_reason)});
  h += row({"Integration", fmt::format("{} steps, {} evaluations, {} halvings, {} doublings",
                                       run.statistics.steps, run.statistics.evaluations,
                                       run.statistics.halvings, run.statistics.doublings)});
  h += row({"Print points", std::to_string(run.points.size())});
  h += "</table>\n";
  // The scenario that produced the run: saved as a .yaml file, `hsri3d run` runs it again.
  if (!m.scenario.empty())
    h += fmt::format(
        "<details class=\"scenario\"><summary>Scenario (run {} of the file; save as .yaml and "
        "<code>hsri3d run</code> it)</summary>\n<pre>{}</pre></details>\n",
        m.deck_number, html_escape(m.scenario));

  h += "<h3>Body segments (A cards)</h3>\n<table>\n";
  h += row({"Segment", "Mass (lb s<sup>2</sup>/in)", "Weight (lb)",
            "Inertia i, j, k (lb in s<sup>2</sup>)", "A field 6 (in)", "A field 7 (in)"},
           true);
  for (int s = 0; s < kSegments; ++s) {
    const auto& p = m.segments[s];
    h += row({segment_name(static_cast<Segment>(s)), num(p.mass), num(p.mass * kStandardGravity),
              num(p.inertia.x()) + ", " + num(p.inertia.y()) + ", " + num(p.inertia.z()),
              num(p.lower_joint), num(p.upper_joint)});
  }
  h += "</table>\n<h3>Contact ellipsoids (B cards)</h3>\n<table>\n";
  h += row({"No.", "Name", "Segment", "Center x, y, z (in)", "Semiaxes a, b, c (in)"}, true);
  for (const auto& e : m.ellipsoids)
    if (e.present)
      h += row({std::to_string(e.number), html_escape(e.name), segment_name(e.segment),
                num(e.center_b.x()) + ", " + num(e.center_b.y()) + ", " + num(e.center_b.z()),
                num(e.semiaxes.x()) + ", " + num(e.semiaxes.y()) + ", " + num(e.semiaxes.z())});
  h += "</table>\n<h3>Contact surfaces (J cards, vehicle system, first time point)</h3>\n<table>\n";
  h += row({"No.", "Name", "Point 1 (in)", "Point 2 (in)", "Point 3 (in)", "k<sub>1</sub> (lb/in)",
            "F<sub>max</sub> (lb)"},
           true);
  for (const auto& c : m.contacts) {
    if (!c.present) continue;
    std::array<std::string, 3> p;
    for (int i = 0; i < 3; ++i) {
      if (c.keyframes.empty()) continue;
      const Vec3& v = c.keyframes.front().corners_v[i];
      p[i] = num(v.x()) + ", " + num(v.y()) + ", " + num(v.z());
    }
    h += row({std::to_string(c.number), html_escape(c.name), p[0], p[1], p[2], num(c.law.k1),
              c.law.saturates() ? num(c.law.fmax) : "none"});
  }
  h += "</table>\n<h3>Belts (L and M cards)</h3>\n<table>\n";
  h += row({"Belt", "Used", "Anchor (vehicle, in)", "Attachment (torso, in)", "Slack (in)"}, true);
  for (int b = 0; b < kBeltSegments; ++b) {
    const auto& s = m.belts[b];
    if (!s.defined) continue;
    h += row(
        {belt_name(b), s.used ? "yes" : "no",
         num(s.anchor_v.x()) + ", " + num(s.anchor_v.y()) + ", " + num(s.anchor_v.z()),
         num(s.attachment_b.x()) + ", " + num(s.attachment_b.y()) + ", " + num(s.attachment_b.z()),
         num(s.slack)});
  }
  h += "</table>\n";
  if (!run.messages.empty()) {
    h += "<h3>Messages of the run</h3>\n<ul>\n";
    for (const auto& msg : run.messages)
      h += fmt::format("<li>{} at {} s: {}</li>\n",
                       msg.kind == RunMessage::Kind::Fatal ? "FATAL" : "warning", num(msg.time),
                       html_escape(msg.text));
    h += "</ul>\n";
  }
  return h;
}

// Any JSON as tables: objects as key/value rows, arrays of objects as one table with a column
// per key, scalars as text. The injury object's layout belongs to its author (docs/report.md).
std::string json_html(const json& j, int depth = 0) {
  auto scalar = [](const json& v) {
    if (v.is_string()) return html_escape(v.get<std::string>());
    if (v.is_number_float()) return num(v.get<double>(), 5);
    if (v.is_null()) return std::string("-");
    return html_escape(v.dump());
  };
  if (!j.is_structured()) return scalar(j);
  if (depth > 6) return html_escape(j.dump());
  if (j.is_array()) {
    bool objects = !j.empty();
    for (const auto& e : j) objects = objects && e.is_object();
    if (!objects) {
      bool flat = true;
      for (const auto& e : j) flat = flat && !e.is_structured();
      if (flat) {
        std::string s;
        for (const auto& e : j) s += (s.empty() ? "" : ", ") + scalar(e);
        return s;
      }
      std::string s = "<ol>";
      for (const auto& e : j) s += "<li>" + json_html(e, depth + 1) + "</li>";
      return s + "</ol>";
    }
    std::vector<std::string> keys;
    for (const auto& e : j)
      for (auto it = e.begin(); it != e.end(); ++it)
        if (std::find(keys.begin(), keys.end(), it.key()) == keys.end()) keys.push_back(it.key());
    std::string s = "<table><tr>";
    for (const auto& k : keys) s += "<th>" + html_escape(k) + "</th>";
    s += "</tr>\n";
    for (const auto& e : j) {
      s += "<tr>";
      for (const auto& k : keys)
        s += "<td>" + (e.contains(k) ? json_html(e[k], depth + 1) : std::string()) + "</td>";
      s += "</tr>\n";
    }
    return s + "</table>\n";
  }
  std::string s = "<table class=\"kv\">\n";
  for (auto it = j.begin(); it != j.end(); ++it)
    s += "<tr><th>" + html_escape(it.key()) + "</th><td>" + json_html(it.value(), depth + 1) +
         "</td></tr>\n";
  return s + "</table>\n";
}

constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1000px; color: #111; }
h1 { font-size: 1.4em; } h2 { border-bottom: 1px solid #ccc; margin-top: 1.6em; }
table { border-collapse: collapse; margin: 0.5em 0; font-size: 0.9em; }
td, th { border: 1px solid #ccc; padding: 2px 6px; text-align: left; vertical-align: top; }
th { background: #f3f3f3; } table.kv th { width: 16em; }
details > summary { cursor: pointer; font-weight: bold; margin: 0.6em 0; }
.chart { margin: 0.5em 0 1em; }
#view3d canvas { border: 1px solid #ccc; }
.controls { margin: 0.4em 0; display: flex; gap: 1em; align-items: center; }
#scrub { flex: 1; } .error { color: #b00; } footer { margin-top: 2em; color: #666; font-size: 0.8em; }
)";

}  // namespace

namespace {

// The ISO/TS 18571 ratings of the test comparison: one row per pair.
std::string ratings_table(const json& c) {
  std::string h = "<h2 id=\"test-comparison\">Test comparison (ISO/TS 18571)</h2>\n";
  h += "<p>Test: " + html_escape(c.value("test", "")) +
       ". Curves in SI units; charts under Time histories, group Test comparison (the test "
       "dashed).</p>\n<table id=\"ratings\"><tr><th>ours</th><th>test</th><th>unit</th>"
       "<th>corridor</th><th>phase</th><th>magnitude</th><th>slope</th><th>rating</th>"
       "<th>grade</th><th>shift (ms)</th></tr>\n";
  for (const auto& r : c.value("channels", json::array()))
    h += fmt::format(
        "<tr><td>{} {}</td><td>{} {}</td><td>{}</td><td>{:.3f}</td><td>{:.3f}</td><td>{:.3f}</td>"
        "<td>{:.3f}</td><td>{:.3f}</td><td>{}</td><td>{:.1f}</td></tr>\n",
        html_escape(r.at("ours").value("code", "")), html_escape(r.at("ours").value("name", "")),
        html_escape(r.at("test").value("code", "")), html_escape(r.at("test").value("name", "")),
        html_escape(r.value("unit", "")), r.value("corridor", 0.0), r.value("phase", 0.0),
        r.value("magnitude", 0.0), r.value("slope", 0.0), r.value("rating", 0.0),
        html_escape(r.value("grade", "")), 1000.0 * r.value("time_shift_s", 0.0));
  h += fmt::format("</table>\n<p>Mean rating {:.3f} ({}), lowest {:.3f}.</p>\n",
                   c.value("mean_rating", 0.0), html_escape(c.value("mean_grade", "")),
                   c.value("min_rating", 0.0));
  return h;
}

}  // namespace

std::string html_page(const std::string& title, const std::string& body, const json& data,
                      const std::string& bundle) {
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  // No network at view time: the policy forbids every fetch but inline script, style and data.
  h += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src "
       "'unsafe-inline'; style-src 'unsafe-inline'; img-src data: blob:\">\n";
  h +=
      "<title>" + html_escape(title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
  h += body;
  h += "<script type=\"application/json\" id=\"hsri3d-data\">" + script_safe(data.dump()) +
       "</script>\n";
  h += "<script>" + script_end_safe(bundle) + "</script>\n</body>\n</html>\n";
  return h;
}

std::string report_html(const RunResult& run, const json& injury, const ReportOptions& options) {
  const std::string bundle = load_web_bundle(options.bundle_path);
  const json data = report_data(run, options);
  std::string h;
  h += "<h1>" + html_escape(run.model.title) + "</h1>\n";
  h +=
      "<p>HSRI three-dimensional crash victim simulator (report of 1971, re-implemented). Units: "
      "inches, pounds, seconds, degrees; linear accelerations in g (386.4 in/s<sup>2</sup>).</p>\n";
  h += "<h2 id=\"input\">Input summary</h2>\n" + input_summary(run);
  h +=
      "<h2 id=\"motion\">Motion</h2>\n<div class=\"controls\"><button id=\"play\">Play</button>"
      "<input id=\"scrub\" type=\"range\" min=\"0\" max=\"0\" value=\"0\" step=\"1\" "
      "aria-label=\"time\"><span id=\"time-label\">T = 0 s</span><label><input type=\"checkbox\" "
      "id=\"relative\"> relative to the vehicle</label></div>\n<div id=\"view3d\"></div>\n"
      "<p>Drag to orbit, scroll to zoom, right-drag to pan. Black: the stick figure of report 5.3 "
      "(Tables 34-35); blue: contact ellipsoids; green: contact surfaces; orange: belts; axes: the "
      "vehicle system (red x forward, green y right, blue z down).</p>\n";
  h += "<h2 id=\"plots\">Time histories</h2>\n<p>Drag across a chart to zoom, double-click to "
       "reset; the legend shows the values under the cursor.</p>\n<div id=\"charts\"></div>\n";
  if (options.correlation.is_object()) h += ratings_table(options.correlation);
  h += "<h2 id=\"injury\">Injury</h2>\n";
  h += injury.is_null() || injury.empty() ? std::string("<p>No injury data given.</p>\n")
                                          : json_html(injury);
  h += "<footer>Written by " + html_escape(options.generator) + ".</footer>\n";
  return html_page(run.model.title.empty() ? "hsri3d run" : run.model.title, h, data, bundle);
}

void write_report(const std::string& path, const RunResult& run, const json& injury,
                  const ReportOptions& options) {
  const std::string html = report_html(run, injury, options);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw ReportError(fmt::format("{}: cannot write the report", path));
  out << html;
  out.close();
  if (!out) throw ReportError(fmt::format("{}: write failed", path));
}

}  // namespace hsri3d::report
