#include "hsri3d/output/summary_file.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "hsri3d/output/results_json.h"

namespace hsri3d {
namespace {

namespace fs = std::filesystem;
constexpr const char* kSummaryFormat = "hsri3d-summary";
constexpr const char* kUnits =
    "inches, degrees, pounds, seconds; linear accelerations in g (386.4 in/s^2)";

// JSON cannot hold NaN or infinities (a run that ran away): the strings "nan", "inf" and "-inf"
// stand for them, so that they read back as the CSV's do.
nlohmann::json number(double v) {
  if (std::isfinite(v)) return v;
  return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
}

bool valid_pair(const InteractionState& i) {
  return i.contact >= 1 && i.contact <= kMaxContacts && i.ellipsoid >= 1 &&
         i.ellipsoid <= kMaxEllipsoids;
}

std::string header_line(const Model& model, const std::vector<channels::Channel>& columns) {
  nlohmann::ordered_json h;
  h["format"] = kSummaryFormat;
  h["format_version"] = kResultsFormatVersion;
  h["hsri3d_version"] = HSRI3D_VERSION;
  h["title"] = model.title;
  h["deck"] = {{"source", model.source}, {"number", model.deck_number}};
  h["units"] = kUnits;
  h["controls"] = results_controls(model);
  nlohmann::ordered_json contacts = nlohmann::ordered_json::array();
  for (const auto& c : model.contacts)
    if (c.present) contacts.push_back({{"number", c.number}, {"name", c.name}});
  h["contacts"] = contacts;
  nlohmann::ordered_json ellipsoids = nlohmann::ordered_json::array();
  for (const auto& e : model.ellipsoids)
    if (e.present)
      ellipsoids.push_back(
          {{"number", e.number}, {"name", e.name}, {"segment", segment_name(e.segment)}});
  h["ellipsoids"] = ellipsoids;
  nlohmann::ordered_json cols = nlohmann::ordered_json::array();
  for (const auto& c : columns) cols.push_back(c.column());
  h["columns"] = cols;
  h["contact_record"] =
      "[contact, ellipsoid, force [lb], deflection [in], deflection_rate [in/s], "
      "impact_x [in], impact_y [in]]";
  return h.dump() + "\n";
}

std::string record_line(const PrintPoint& p, const Model& model,
                        const std::vector<channels::Channel>& columns) {
  nlohmann::ordered_json r;
  r["t"] = number(round_value(p.time));
  nlohmann::json v = nlohmann::json::array();
  for (const auto& c : columns)
    v.push_back(number(round_value(channels::channel_value(c, p, model))));
  r["v"] = v;
  nlohmann::json cs = nlohmann::json::array();
  std::set<std::pair<int, int>> seen;
  for (const auto& i : p.interactions) {
    // As channel_value: the first entry of a pair counts, pairs without a contact code do not.
    if (!valid_pair(i) || !seen.insert({i.contact, i.ellipsoid}).second) continue;
    cs.push_back({i.contact, i.ellipsoid, number(round_value(i.force)),
                  number(round_value(i.deflection)), number(round_value(i.rate)),
                  number(round_value(i.impact_x)), number(round_value(i.impact_y))});
  }
  r["c"] = cs;
  return r.dump() + "\n";
}

std::string end_line(const RunResult& run, const nlohmann::json& injury) {
  nlohmann::ordered_json e;
  e["completed"] = run.completed;
  e["stop_time_s"] = number(round_value(run.stop_time));
  e["stop_reason"] = run.stop_reason;
  nlohmann::ordered_json messages = nlohmann::ordered_json::array();
  for (const auto& m : run.messages)
    messages.push_back({{"kind", m.kind == RunMessage::Kind::Fatal ? "fatal" : "warning"},
                        {"time_s", number(round_value(m.time))},
                        {"text", m.text}});
  e["messages"] = messages;
  e["statistics"] = results_statistics(run.statistics);
  e["injury"] = injury;
  nlohmann::ordered_json line;
  line["end"] = e;
  return line.dump() + "\n";
}

double value_of(const nlohmann::json& v) {
  if (v.is_null()) return NAN;
  if (v.is_string()) {
    const std::string& s = v.get_ref<const std::string&>();
    if (s == "nan") return NAN;
    if (s == "inf") return INFINITY;
    if (s == "-inf") return -INFINITY;
  }  // anything else: get<double>() throws, the record is reported corrupt
  return v.get<double>();
}

}  // namespace

SummaryFileWriter::SummaryFileWriter(std::string path, const Model& model)
    : path_(std::move(path)), model_(model), columns_(channels::fixed_channels(model)) {
  out_.open(partial_path(), std::ios::binary | std::ios::trunc);
  if (!out_)
    throw ResultsError(fmt::format("cannot create the summary file '{}': {}", partial_path(),
                                   std::strerror(errno)));
  put(header_line(model_, columns_));
}

void SummaryFileWriter::put(const std::string& line) {
  if (finished_)
    throw ResultsError(fmt::format("the summary file '{}' is already finished", path_));
  out_ << line;
  out_.flush();  // precautionary: what the run established so far is on disk
  if (!out_)
    throw ResultsError(fmt::format("cannot write the summary file '{}': {}", partial_path(),
                                   std::strerror(errno)));
}

void SummaryFileWriter::record(const PrintPoint& point) {
  put(record_line(point, model_, columns_));
}

void SummaryFileWriter::finish(const RunResult& run, const nlohmann::json& injury) {
  put(end_line(run, injury));
  out_.close();
  finished_ = true;
  std::error_code ec;
  fs::rename(partial_path(), path_, ec);
  if (ec)
    throw ResultsError(
        fmt::format("cannot rename '{}' to '{}': {}", partial_path(), path_, ec.message()));
}

void write_summary_file(const std::string& path, const RunResult& run,
                        const nlohmann::json& injury) {
  std::vector<channels::Channel> columns = channels::fixed_channels(run.model);
  std::string text = header_line(run.model, columns);
  for (const auto& p : run.points) text += record_line(p, run.model, columns);
  text += end_line(run, injury);
  write_file_atomically(path, text);
}

bool is_summary_file_text(const std::string& first_line) {
  nlohmann::json j = nlohmann::json::parse(first_line, nullptr, false);
  return !j.is_discarded() && j.is_object() && j.contains("format") &&
         j["format"] == kSummaryFormat;
}

ResultsFile read_summary_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ResultsError(
        fmt::format("cannot open summary file '{}': {}", path, std::strerror(errno)));
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  auto fail = [&](const std::string& why) {
    return ResultsError(fmt::format("'{}' is not a readable hsri3d summary file: {}", path, why));
  };
  if (text.empty()) throw fail("the file is empty");
  bool ends_in_newline = text.back() == '\n';
  std::vector<std::string> lines;
  {
    std::istringstream ls(text);
    std::string l;
    while (std::getline(ls, l)) {
      if (!l.empty() && l.back() == '\r') l.pop_back();
      lines.push_back(l);
    }
  }

  nlohmann::json h = nlohmann::json::parse(lines[0], nullptr, false);
  if (h.is_discarded() || !h.is_object() || !h.contains("format") || h["format"] != kSummaryFormat)
    throw fail(fmt::format("line 1 is not its header (it begins '{}')", excerpt(lines[0])));
  if (!h.contains("format_version") || !h["format_version"].is_number_integer())
    throw fail("line 1 has no format_version");
  int version = h["format_version"].get<int>();
  if (version != kResultsFormatVersion)
    throw ResultsError(fmt::format(
        "'{}' is summary format version {}; this hsri3d ({}) reads format version {} only", path,
        version, HSRI3D_VERSION, kResultsFormatVersion));

  ResultsFile t;
  t.sources.push_back(path);
  std::vector<channels::Channel> fixed;
  try {
    t.hsri3d_version = h.at("hsri3d_version").get<std::string>();
    t.title = h.at("title").get<std::string>();
    t.deck_source = h.at("deck").at("source").get<std::string>();
    t.deck_number = json_integer(h.at("deck").at("number"));
    t.controls = h.at("controls");
    t.model_known = true;
    for (const auto& c : h.at("contacts"))
      t.contacts.push_back({json_integer(c.at("number")), c.at("name").get<std::string>()});
    for (const auto& e : h.at("ellipsoids"))
      t.ellipsoids.push_back({json_integer(e.at("number")), e.at("name").get<std::string>(),
                              e.at("segment").get<std::string>()});
    for (const auto& c : h.at("columns")) {
      std::string col = c.get<std::string>();
      auto ch = channels::find_channel(col);
      if (!ch || ch->column() != col || ch->kind == channels::Kind::Contact)
        throw fail(
            fmt::format("line 1 lists the column '{}', which is not a fixed channel of "
                        "format {}",
                        col, kResultsFormatVersion));
      fixed.push_back(*ch);
    }
  } catch (const nlohmann::json::exception& e) {
    throw fail(fmt::format("line 1 is corrupt ({})", e.what()));
  }

  // Records: fixed values, and the interactions present at each time.
  struct Record {
    double time;
    std::vector<double> values;
    std::map<std::pair<int, int>, std::array<double, 5>> contacts;
  };
  std::vector<Record> records;
  std::vector<std::pair<int, int>> order;  // interactions by first appearance
  std::set<std::pair<int, int>> seen;
  bool ended = false;
  bool cut_short = false;
  for (size_t n = 1; n < lines.size(); ++n) {
    const std::string& l = lines[n];
    if (ended) throw fail(fmt::format("line {} follows the end record", n + 1));
    nlohmann::json r = nlohmann::json::parse(l, nullptr, false);
    if (r.is_discarded()) {
      // A record cut short by a run that died while writing it: the last line, no newline.
      if (n + 1 == lines.size() && !ends_in_newline) {
        cut_short = true;
        break;
      }
      throw fail(fmt::format("line {} is not a JSON record", n + 1));
    }
    try {
      if (r.contains("end")) {
        const auto& e = r.at("end");
        t.run_known = true;
        t.completed = e.at("completed").get<bool>();
        t.stop_time = value_of(e.at("stop_time_s"));
        t.stop_reason = e.at("stop_reason").get<std::string>();
        for (const auto& m : e.at("messages"))
          t.messages.push_back({m.at("kind").get<std::string>(), value_of(m.at("time_s")),
                                m.at("text").get<std::string>()});
        t.statistics = e.at("statistics");
        t.injury = e.at("injury");
        ended = true;
        continue;
      }
      Record rec;
      rec.time = value_of(r.at("t"));
      if (!std::isfinite(rec.time))
        throw fail(fmt::format("line {}: the time is not a number", n + 1));
      if (!records.empty() && !(rec.time > records.back().time))
        throw fail(fmt::format("line {}: time {} s does not follow {} s", n + 1,
                               format_value(rec.time), format_value(records.back().time)));
      const auto& v = r.at("v");
      if (!v.is_array() || v.size() != fixed.size())
        throw fail(fmt::format("line {} has {} values; the header lists {} columns", n + 1,
                               v.is_array() ? v.size() : 0, fixed.size()));
      for (const auto& x : v) rec.values.push_back(value_of(x));
      for (const auto& c : r.at("c")) {
        if (!c.is_array() || c.size() != 7)
          throw fail(fmt::format("line {}: a contact entry needs 7 numbers", n + 1));
        std::pair<int, int> key{json_integer(c[0]), json_integer(c[1])};
        if (key.first < 1 || key.first > kMaxContacts || key.second < 1 ||
            key.second > kMaxEllipsoids)
          throw fail(fmt::format("line {}: contact {} ellipsoid {} is outside the report's limits",
                                 n + 1, key.first, key.second));
        std::array<double, 5> q{};
        for (int k = 0; k < 5; ++k) q[k] = value_of(c[2 + k]);
        if (rec.contacts.emplace(key, q).second && seen.insert(key).second) order.push_back(key);
      }
      records.push_back(std::move(rec));
    } catch (const nlohmann::json::exception& e) {
      throw fail(fmt::format("line {} is corrupt ({})", n + 1, e.what()));
    }
  }
  if (records.empty()) throw fail("it has no print-time records");

  t.channels = fixed;
  for (auto [c, e] : order)
    for (int q = 1; q <= 5; ++q)
      t.channels.push_back(
          channels::contact_channel(c, e, static_cast<channels::ContactQuantity>(q)));
  for (auto& rec : records) {
    std::vector<double> row = rec.values;
    for (auto key : order) {
      auto it = rec.contacts.find(key);
      for (int q = 0; q < 5; ++q) row.push_back(it == rec.contacts.end() ? 0.0 : it->second[q]);
    }
    t.times.push_back(rec.time);
    t.rows.push_back(std::move(row));
  }
  if (!ended) {
    t.run_known = true;
    t.completed = false;
    t.stop_time = t.times.back();
    t.stop_reason = fmt::format(
        "the summary file has no end record{}: the run was cut off after t = {} s",
        cut_short ? " (its last record was cut short)" : "", format_value(t.times.back()));
    t.messages.push_back({"warning", t.times.back(), t.stop_reason});
  }
  return t;
}

}  // namespace hsri3d
