#include "hsri3d/output/results_json.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "hsri3d/output/json_writer.h"
#include "hsri3d/output/summary_file.h"

namespace hsri3d {
namespace {

namespace fs = std::filesystem;
constexpr const char* kJsonFormat = "hsri3d-results-json";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ResultsError(
        fmt::format("cannot open results file '{}': {}", path, std::strerror(errno)));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// "out/run.csv", "out/run.json", "out/run" -> "out/run".
std::string stem_of(const std::string& path) {
  fs::path p(path);
  if (p.extension() == ".csv" || p.extension() == ".json") p.replace_extension();
  return p.string();
}

}  // namespace

ChannelPeaks channel_peaks(const ResultsFile& t, size_t j) {
  ChannelPeaks k;
  for (size_t i = 0; i < t.times.size(); ++i) {
    double v = t.rows[i][j];
    if (!std::isfinite(v)) continue;
    if (!k.found || v > k.max) k.max = v, k.max_time = t.times[i];
    if (!k.found || v < k.min) k.min = v, k.min_time = t.times[i];
    k.found = true;
  }
  if (k.found) {
    bool max_wins = std::fabs(k.max) >= std::fabs(k.min);
    k.peak = max_wins ? k.max : k.min;
    k.peak_time = max_wins ? k.max_time : k.min_time;
  }
  return k;
}

void write_results_json(const std::string& path, const ResultsFile& t) {
  write_results_json(path, t, results_fingerprint(t));
}

std::string results_json_text(const ResultsFile& t, const std::string& csv_name,
                              const std::string& fingerprint) {
  // Members in the order docs/results-format.md lists them; the layout of nlohmann's dump(1).
  JsonWriter w(1);
  w.begin_object();
  w.member("format", kJsonFormat);
  w.member("format_version", kResultsFormatVersion);
  w.member("hsri3d_version", t.hsri3d_version);
  w.member("title", t.title);
  w.key("deck").begin_object().member("source", t.deck_source).member("number", t.deck_number);
  w.end_object();
  w.member("units", "inches, degrees, pounds, seconds; linear accelerations in g (386.4 in/s^2)");
  w.key("time_history").begin_object();
  w.member("file", csv_name);
  w.member("rows", t.times.size());
  w.member("columns", t.channels.size() + 1);
  w.member("fingerprint", fingerprint);
  if (t.times.empty())
    w.key("first_time_s").null().key("last_time_s").null();
  else
    w.member("first_time_s", t.times.front()).member("last_time_s", t.times.back());
  w.end_object();
  w.member("controls", t.controls);
  // The scenario of the run's file: run `deck.number` of it reproduces these results.
  if (!t.scenario.empty()) {
    w.key("scenario").begin_object().member("run", t.deck_number).member("yaml", t.scenario);
    w.end_object();
  }
  w.key("run").begin_object();
  w.member("completed", t.completed);
  w.member("stop_time_s", t.stop_time);
  w.member("stop_reason", t.stop_reason);
  w.member("statistics", t.statistics);
  w.end_object();
  w.key("messages").begin_array();
  for (const auto& m : t.messages)
    w.begin_object()
        .member("kind", m.kind)
        .member("time_s", m.time)
        .member("text", m.text)
        .end_object();
  w.end_array();
  w.key("contacts").begin_array();
  for (const auto& c : t.contacts)
    w.begin_object().member("number", c.number).member("name", c.name).end_object();
  w.end_array();
  w.key("ellipsoids").begin_array();
  for (const auto& e : t.ellipsoids)
    w.begin_object()
        .member("number", e.number)
        .member("name", e.name)
        .member("segment", e.segment)
        .end_object();
  w.end_array();
  w.key("channels").begin_array();
  for (size_t c = 0; c < t.channels.size(); ++c) {
    const auto& ch = t.channels[c];
    w.begin_object();
    w.member("column", ch.column()).member("number", ch.number).member("group", ch.group);
    w.member("name", ch.name).member("unit", ch.unit);
    const ChannelPeaks k = channel_peaks(t, c);
    if (k.found) {
      w.member("max", k.max).member("max_time_s", k.max_time);
      w.member("min", k.min).member("min_time_s", k.min_time);
      w.member("peak", k.peak).member("peak_time_s", k.peak_time);
    }
    w.end_object();
  }
  w.end_array();
  w.member("injury", t.injury);
  if (!t.correlation.is_null()) w.member("correlation", t.correlation);
  w.end_object();
  return w.take() + "\n";
}

void write_results_json(const std::string& path, const ResultsFile& t,
                        const std::string& fingerprint) {
  write_file_atomically(
      path,
      results_json_text(t, fs::path(stem_of(path)).filename().string() + ".csv", fingerprint));
}

void write_results_json(const std::string& path, const RunResult& run,
                        const nlohmann::json& injury) {
  ResultsFile t = tabulate(run);
  t.injury = injury;
  write_results_json(path, t);
}

void write_results(const std::string& path, const RunResult& run, const nlohmann::json& injury) {
  // The rows are formatted once, as they are rounded: for the CSV and for the fingerprint both
  // files carry.
  std::string rows, fingerprint;
  ResultsFile t = tabulate(run, &rows, &fingerprint);
  t.injury = injury;
  std::string stem = stem_of(path);
  write_results_csv(stem + ".csv", t, rows, fingerprint);
  write_results_json(stem + ".json", t, fingerprint);
}

int json_integer(const nlohmann::json& v) {
  if (v.is_number_integer()) {
    if (v.is_number_unsigned()) {
      const auto u = v.get<std::uint64_t>();
      if (u <= static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
        return static_cast<int>(u);
    } else {
      const auto i = v.get<std::int64_t>();
      if (i >= std::numeric_limits<int>::min() && i <= std::numeric_limits<int>::max())
        return static_cast<int>(i);
    }
  }
  std::string shown = v.dump();  // what was there, cut short if long
  if (shown.size() > 40) shown = shown.substr(0, 40) + "...";
  throw nlohmann::json::type_error::create(
      302,
      fmt::format("an integer from {} to {} was expected, not {}", std::numeric_limits<int>::min(),
                  std::numeric_limits<int>::max(), shown),
      nullptr);
}

ResultsFile read_results_json(const std::string& path) {
  std::string text = read_text(path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw ResultsError(fmt::format("'{}' is not readable JSON: {}", path, e.what()));
  }
  if (!j.is_object() || !j.contains("format") || j["format"] != kJsonFormat)
    throw ResultsError(
        fmt::format("'{}' is JSON but not an hsri3d results summary (it has no \"format\": \"{}\")",
                    path, kJsonFormat));
  if (!j.contains("format_version") || !j["format_version"].is_number_integer())
    throw ResultsError(fmt::format("'{}' has no format_version", path));
  int version = j["format_version"].get<int>();
  if (version != kResultsFormatVersion)
    throw ResultsError(fmt::format(
        "'{}' is results format version {}; this hsri3d ({}) reads format version {} only", path,
        version, HSRI3D_VERSION, kResultsFormatVersion));
  try {
    const auto& th = j.at("time_history");
    // The writer names the CSV beside the JSON by its file name alone; anything else (a folder,
    // a path elsewhere) is refused rather than followed, so that a results file cannot make the
    // reader open other files (docs/reliability.md).
    const std::string file = th.at("file").get<std::string>();
    if (file.empty() || file == "." || file == ".." || fs::path(file).has_parent_path())
      throw ResultsError(fmt::format(
          "'{}' names its time histories '{}': expected the file name of the CSV beside it", path,
          file));
    fs::path csv = fs::path(path).parent_path() / file;
    if (!fs::is_regular_file(csv))
      throw ResultsError(fmt::format("'{}' names its time histories '{}', which does not exist",
                                     path, csv.string()));
    ResultsFile t = read_results_csv(csv.string());
    if (!fingerprint_matches(th.at("fingerprint").get<std::string>(), t))
      throw ResultsError(fmt::format(
          "'{}' and '{}' belong to different runs (their fingerprints differ): write them again "
          "together",
          path, csv.string()));
    t.sources.insert(t.sources.begin(), path);
    t.title = j.at("title").get<std::string>();
    t.hsri3d_version = j.at("hsri3d_version").get<std::string>();
    t.deck_source = j.at("deck").at("source").get<std::string>();
    t.deck_number = json_integer(j.at("deck").at("number"));
    t.controls = j.at("controls");
    if (j.contains("scenario")) t.scenario = j.at("scenario").at("yaml").get<std::string>();
    const auto& run = j.at("run");
    t.run_known = true;
    t.completed = run.at("completed").get<bool>();
    t.stop_time = run.at("stop_time_s").is_null() ? NAN : run.at("stop_time_s").get<double>();
    t.stop_reason = run.at("stop_reason").get<std::string>();
    t.statistics = run.at("statistics");
    for (const auto& m : j.at("messages"))
      t.messages.push_back({m.at("kind").get<std::string>(),
                            m.at("time_s").is_null() ? NAN : m.at("time_s").get<double>(),
                            m.at("text").get<std::string>()});
    t.model_known = true;
    for (const auto& c : j.at("contacts"))
      t.contacts.push_back({json_integer(c.at("number")), c.at("name").get<std::string>()});
    for (const auto& e : j.at("ellipsoids"))
      t.ellipsoids.push_back({json_integer(e.at("number")), e.at("name").get<std::string>(),
                              e.at("segment").get<std::string>()});
    t.injury = j.at("injury");
    if (j.contains("correlation")) t.correlation = j.at("correlation");
    return t;
  } catch (const nlohmann::json::exception& e) {
    throw ResultsError(fmt::format("'{}' is corrupt: {}", path, e.what()));
  }
}

ResultsFile read_results(const std::string& given) {
  std::string path = given;
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    bool found = false;
    for (const char* ext : {".json", ".csv", ".summary"})
      if (fs::exists(given + ext, ec)) {
        path = given + ext;
        found = true;
        break;
      }
    if (!found)
      throw ResultsError(
          fmt::format("no results file '{}' (nor '{}.json', '{}.csv')", given, given, given));
  }
  if (fs::is_directory(path, ec))
    throw ResultsError(fmt::format("'{}' is a folder, not a results file", path));
  std::string text = read_text(path);
  if (text.empty()) throw ResultsError(fmt::format("'{}' is empty: not a results file", path));
  std::string first = text.substr(0, text.find('\n'));
  if (first.rfind("# hsri3d-results-csv ", 0) == 0) {
    // The CSV: read it with the JSON of the same stem when that JSON names this CSV.
    fs::path json = fs::path(path).replace_extension(".json");
    if (fs::path(path).extension() == ".csv" && fs::exists(json, ec)) {
      nlohmann::json j = nlohmann::json::parse(read_text(json.string()), nullptr, false);
      if (j.is_object() && j.contains("format") && j["format"] == kJsonFormat &&
          j.contains("time_history") && j["time_history"].is_object() &&
          j["time_history"].value("file", "") == fs::path(path).filename().string())
        return read_results_json(json.string());
    }
    return read_results_csv(path);
  }
  if (is_summary_file_text(first)) return read_summary_file(path);
  size_t lead = text.find_first_not_of(" \t\r\n");
  if (lead != std::string::npos && text[lead] == '{') return read_results_json(path);
  throw ResultsError(fmt::format(
      "'{}' is not an hsri3d results file: expected the CSV or JSON that `hsri3d run` writes, or "
      "a summary file (R card field 6 = 2 or 3); it begins '{}'",
      path, excerpt(first)));
}

}  // namespace hsri3d
