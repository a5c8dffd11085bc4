#include "hsri3d/output/results_csv.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "hsri3d/output/exact_decimal.h"

namespace hsri3d {
namespace {

constexpr const char* kCsvMagic = "# hsri3d-results-csv ";

}  // namespace

std::string Fnv1a::hex() const { return fmt::format("{:016x}", h_); }

nlohmann::json results_controls(const Model& m) {
  const auto& c = m.controls;
  const auto& s = m.switches;
  nlohmann::json j;
  j["dt_max_s"] = c.dt_max;
  j["dt_print_s"] = c.dt_print;
  j["starter"] = c.starter;
  j["predictor_corrector"] = c.predictor_corrector;
  j["accel_min_magnitude"] = c.accel_min_magnitude;
  j["recording"] = c.recording;
  j["velocity_change_limit"] = c.velocity_change_limit;
  j["extrapolation_change_limit"] = c.extrapolation_change_limit;
  j["velocity_convergence"] = c.velocity_convergence;
  j["time_epsilon_s"] = m.effective_time_epsilon();
  j["max_subdivisions"] = c.max_subdivisions;
  j["execution_time_limit_min"] = c.execution_time_limit_min;
  j["weights"] = c.weights;
  j["t_max_s"] = s.t_max;
  j["gravity_in_per_s2"] = s.gravity;
  j["list_input"] = s.list_input;
  j["summary_inhibition"] = s.summary_inhibition;
  j["initial_relative"] = s.initial_relative;
  j["energy"] = s.energy;
  j["profile_modifiers"] = m.profile_modifiers;
  j["designations"] = {{"seat_back_contact", m.designations.seat_back},
                       {"seat_cushion_contact", m.designations.seat_cushion},
                       {"chest_ellipsoid", m.designations.chest},
                       {"knee_ellipsoid", m.designations.knee},
                       {"forward_contacts", m.designations.forward_contacts}};
  return j;
}

nlohmann::json results_statistics(const IntegrationStatistics& st) {
  return {{"steps", st.steps},
          {"evaluations", st.evaluations},
          {"halvings", st.halvings},
          {"doublings", st.doublings},
          {"doubling_refused", st.doubling_refused},
          {"steps_at_level", st.steps_at_level}};
}

std::string excerpt(const std::string& text, size_t n) {
  std::string s = text.substr(0, std::min(n, text.find('\n')));
  for (auto& c : s)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  return s;
}

namespace {

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    size_t p = line.find(sep, start);
    out.push_back(line.substr(start, p == std::string::npos ? std::string::npos : p - start));
    if (p == std::string::npos) break;
    start = p + 1;
  }
  return out;
}

bool parse_double(const std::string& s, double& v) {
  if (s.empty()) return false;
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (*b == '+') ++b;  // from_chars refuses a leading '+'
  auto r = std::from_chars(b, e, v);
  return r.ec == std::errc() && r.ptr == e;
}

}  // namespace

int ResultsFile::column(long number) const {
  for (size_t j = 0; j < channels.size(); ++j)
    if (channels[j].number == number) return static_cast<int>(j);
  return -1;
}
const ResultsContact* ResultsFile::contact(int number) const {
  for (const auto& c : contacts)
    if (c.number == number) return &c;
  return nullptr;
}
const ResultsEllipsoid* ResultsFile::ellipsoid(int number) const {
  for (const auto& e : ellipsoids)
    if (e.number == number) return &e;
  return nullptr;
}

namespace {

// printf's %.10g (what fmt's {:.10g} writes) for a finite value, by std::to_chars.
std::string_view to_chars_10g(double v, char (&buf)[32]) {
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 10);
  return {buf, static_cast<size_t>(r.ptr - buf)};
}

}  // namespace

void append_value(std::string& out, double v) {
  TenDigits d;
  if (ten_digits(v, d)) {
    out.append(d.text, d.size);
    return;
  }
  if (!std::isfinite(v)) {
    out += fmt::format("{:.10g}", v);
    return;
  }
  char buf[32];
  out += to_chars_10g(v, buf);
}

std::string format_value(double v) {
  std::string s;
  append_value(s, v);
  return s;
}

namespace {

// round_value, and when `text` is given, appends what append_value writes for the rounded
// value: the same digits, formatted once. A 10-digit decimal read back and written again with 10
// digits gives the same digits, except where a double has fewer than 10 digits of its own
// (subnormal numbers) or the rounding overflows to infinity; those are formatted again.
double round_value(double v, std::string* text) {
  TenDigits d;
  if (ten_digits(v, d)) {  // the same text and value as below, in the common case
    if (text) text->append(d.text, d.size);
    return d.value;
  }
  if (!std::isfinite(v)) {
    if (text) append_value(*text, v);
    return v;
  }
  char buf[32];
  const std::string_view s = to_chars_10g(v, buf);
  double r = 0.0;
  // Beyond the range of a double once rounded up (near DBL_MAX): what strtod reads, infinity.
  if (std::from_chars(s.data(), s.data() + s.size(), r).ec != std::errc{})
    r = std::strtod(std::string(s).c_str(), nullptr);
  if (text) {
    if (std::isfinite(r) && (r == 0.0 || std::abs(r) >= std::numeric_limits<double>::min()))
      *text += s;
    else
      append_value(*text, r);
  }
  return r;
}

}  // namespace

double round_value(double v) { return round_value(v, nullptr); }

namespace {

// The heading line of csv_rows(): the time column and each channel's column name.
std::string csv_heading(const ResultsFile& t) {
  std::string out = "time [s]";
  for (const auto& c : t.channels) {
    out += ',';
    out += c.column();
  }
  out += '\n';
  return out;
}

}  // namespace

std::string csv_rows(const ResultsFile& t) {
  std::string out = csv_heading(t);
  out.reserve(out.size() + t.times.size() * (t.channels.size() + 1) * 12);
  for (size_t i = 0; i < t.times.size(); ++i) {
    append_value(out, t.times[i]);
    for (double v : t.rows[i]) {
      out += ',';
      append_value(out, v);
    }
    out += '\n';
  }
  return out;
}

std::string results_fingerprint(const ResultsFile& table) {
  return csv_fingerprint(csv_rows(table));
}

std::string csv_fingerprint(const std::string& body) {
  Fnv1a h;
  h.add(body);
  return h.hex();
}

bool fingerprint_matches(const std::string& stated, const ResultsFile& table) {
  const std::string rows = csv_rows(table);
  if (stated == csv_fingerprint(rows)) return true;
  Fnv1a earlier(Fnv1a::kEarlierBasis);
  earlier.add(rows);
  return stated == earlier.hex();
}

ResultsFile tabulate(const RunResult& run) { return tabulate(run, nullptr); }

ResultsFile tabulate(const RunResult& run, std::string* rows, std::string* fingerprint) {
  ResultsFile t;
  t.hsri3d_version = HSRI3D_VERSION;
  t.title = run.model.title;
  t.deck_source = run.model.source;
  t.deck_number = run.model.deck_number;
  t.scenario = run.model.scenario;
  t.channels = channels::run_channels(run);
  t.times.reserve(run.points.size());
  t.rows.reserve(run.points.size());
  // The text appended since the last call goes into the fingerprint's hash.
  Fnv1a hash;
  size_t hashed = 0;
  auto hash_new_text = [&] {
    if (!rows || !fingerprint) return;
    hash.add(std::string_view(*rows).substr(hashed));
    hashed = rows->size();
  };
  if (rows) {  // the heading of csv_rows(t), then each row as the values are rounded
    *rows = csv_heading(t);
    rows->reserve(rows->size() + run.points.size() * (t.channels.size() + 1) * 12);
    hash_new_text();
  }
  for (const auto& p : run.points) {
    t.times.push_back(round_value(p.time, rows));
    std::vector<double> row;
    row.reserve(t.channels.size());
    for (const auto& c : t.channels) {
      if (rows) {
        hash_new_text();  // the value before and this comma, while this value is formatted
        *rows += ',';
      }
      row.push_back(round_value(channels::channel_value(c, p, run.model), rows));
    }
    t.rows.push_back(std::move(row));
    if (rows) *rows += '\n';
  }
  if (rows && fingerprint) {
    hash_new_text();
    *fingerprint = hash.hex();
  }
  t.model_known = true;
  for (const auto& c : run.model.contacts)
    if (c.present) t.contacts.push_back({c.number, c.name});
  for (const auto& e : run.model.ellipsoids)
    if (e.present) t.ellipsoids.push_back({e.number, e.name, segment_name(e.segment)});
  t.run_known = true;
  t.completed = run.completed;
  t.stop_time = round_value(run.stop_time);
  t.stop_reason = run.stop_reason;
  for (const auto& m : run.messages)
    t.messages.push_back(
        {m.kind == RunMessage::Kind::Fatal ? "fatal" : "warning", round_value(m.time), m.text});
  t.controls = results_controls(run.model);
  t.statistics = results_statistics(run.statistics);
  return t;
}

void write_file_atomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  std::string tmp = fmt::format("{}.tmp{}", path, static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw ResultsError(fmt::format("cannot write '{}': cannot create '{}': {}", path, tmp,
                                     std::strerror(errno)));
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) {
      int err = errno;
      out.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      throw ResultsError(fmt::format("cannot write '{}': {}", path, std::strerror(err)));
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignore;
    fs::remove(tmp, ignore);
    throw ResultsError(fmt::format("cannot write '{}': {}", path, ec.message()));
  }
}

void write_results_csv(const std::string& path, const ResultsFile& t) {
  const std::string body = csv_rows(t);
  write_results_csv(path, t, body, csv_fingerprint(body));
}

void write_results_csv(const std::string& path, const ResultsFile& t, const std::string& body,
                       const std::string& fingerprint) {
  nlohmann::json head;
  head["format_version"] = kResultsFormatVersion;
  head["hsri3d_version"] = t.hsri3d_version;
  head["title"] = t.title;
  head["deck"] = {{"source", t.deck_source}, {"number", t.deck_number}};
  head["units"] = "inches, degrees, pounds, seconds; linear accelerations in g (386.4 in/s^2)";
  head["rows"] = t.times.size();
  head["columns"] = t.channels.size() + 1;
  head["fingerprint"] = fingerprint;
  write_file_atomically(path, kCsvMagic + head.dump() + "\n" + body);
}

void write_results_csv(const std::string& path, const RunResult& run) {
  write_results_csv(path, tabulate(run));
}

ResultsFile read_results_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ResultsError(
        fmt::format("cannot open results file '{}': {}", path, std::strerror(errno)));
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  auto fail = [&](const std::string& why) -> ResultsError {
    return ResultsError(fmt::format("'{}' is not a readable hsri3d results CSV: {}", path, why));
  };
  if (text.empty()) throw fail("the file is empty");
  if (text.find('\0') != std::string::npos) throw fail("it is a binary file, not text");

  std::vector<std::string> lines = split(text, '\n');
  if (!lines.empty() && lines.back().empty()) lines.pop_back();
  for (auto& l : lines)
    if (!l.empty() && l.back() == '\r') l.pop_back();

  const std::string magic = kCsvMagic;
  if (lines[0].rfind(magic, 0) != 0)
    throw fail(fmt::format("line 1 should begin '{}' but begins '{}'", magic, excerpt(lines[0])));
  nlohmann::json head;
  try {
    head = nlohmann::json::parse(lines[0].substr(magic.size()));
  } catch (const nlohmann::json::exception& e) {
    throw fail(fmt::format("line 1 is corrupt ({})", e.what()));
  }
  if (!head.is_object() || !head.contains("format_version") ||
      !head["format_version"].is_number_integer())
    throw fail("line 1 has no format_version");
  int version = head["format_version"].get<int>();
  if (version != kResultsFormatVersion)
    throw ResultsError(fmt::format(
        "'{}' is results format version {}; this hsri3d ({}) reads format version {} only", path,
        version, HSRI3D_VERSION, kResultsFormatVersion));

  ResultsFile t;
  t.sources.push_back(path);
  t.format_version = version;
  try {
    t.hsri3d_version = head.value("hsri3d_version", "");
    t.title = head.value("title", "");
    if (head.contains("deck") && head["deck"].is_object()) {
      t.deck_source = head["deck"].value("source", "");
      t.deck_number = head["deck"].value("number", 1);
    }
  } catch (const nlohmann::json::exception& e) {
    throw fail(fmt::format("line 1 is corrupt ({})", e.what()));
  }

  if (lines.size() < 2) throw fail("it has no header row (line 2)");
  std::vector<std::string> header = split(lines[1], ',');
  if (header[0] != "time [s]")
    throw fail(fmt::format("line 2 should begin with the column 'time [s]', not '{}'", header[0]));
  std::set<long> seen;
  for (size_t j = 1; j < header.size(); ++j) {
    auto c = channels::find_channel(header[j]);
    if (!c)
      throw fail(fmt::format("column {} '{}' is not a channel of results format {}", j + 1,
                             header[j], kResultsFormatVersion));
    if (header[j] != c->column())
      throw fail(
          fmt::format("column {} '{}' should be labelled '{}'", j + 1, header[j], c->column()));
    if (!seen.insert(c->number).second)
      throw fail(fmt::format("column {} '{}' appears twice", j + 1, header[j]));
    t.channels.push_back(*c);
  }

  for (size_t i = 2; i < lines.size(); ++i) {
    std::vector<std::string> f = split(lines[i], ',');
    if (f.size() != header.size())
      throw fail(
          fmt::format("line {} has {} fields; the header has {}", i + 1, f.size(), header.size()));
    double time = 0.0;
    if (!parse_double(f[0], time))
      throw fail(fmt::format("line {}, column 1: '{}' is not a number", i + 1, f[0]));
    if (!t.times.empty() && !(time > t.times.back()))
      throw fail(fmt::format("line {}: time {} s does not follow {} s", i + 1, f[0],
                             format_value(t.times.back())));
    std::vector<double> row(header.size() - 1);
    for (size_t j = 1; j < f.size(); ++j)
      if (!parse_double(f[j], row[j - 1]))
        throw fail(fmt::format("line {}, column {} ({}): '{}' is not a number", i + 1, j + 1,
                               header[j], f[j]));
    t.times.push_back(time);
    t.rows.push_back(std::move(row));
  }
  if (!head.contains("rows") || !head["rows"].is_number_integer())
    throw fail("line 1 does not say how many rows follow");
  if (head["rows"].get<long>() != static_cast<long>(t.times.size()))
    throw fail(fmt::format("line 1 announces {} rows but {} follow (the file was cut short?)",
                           head["rows"].get<long>(), t.times.size()));
  if (t.times.empty()) throw fail("it has no data rows");
  if (!head.contains("fingerprint") || !head["fingerprint"].is_string() ||
      !fingerprint_matches(head["fingerprint"].get<std::string>(), t))
    throw fail("its rows do not match the fingerprint on line 1 (the file was edited or damaged)");
  return t;
}

}  // namespace hsri3d
