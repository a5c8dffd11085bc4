// Reading ISO/TS 13499 data sets (a folder, its .mme file, or a zip of either, read with libzip)
// and CSV test files (test_data.h).
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "hsri3d/optional/zip_library.h"
#include "hsri3d/testdata/test_data.h"
#include "hsri3d/testdata/units.h"

namespace hsri3d::testdata {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

// The files of a data set by their path inside it ("Channel/x.001"), from a folder or a zip.
struct Files {
  std::string label;                        // folder or zip, for messages
  std::map<std::string, std::string> text;  // path -> content
  // The path whose lower-case form equals `want` (ISO-MME names differ in case: .CHN, .chn).
  const std::string* find(const std::string& want) const {
    for (const auto& [p, t] : text)
      if (lower(p) == lower(want)) return &p;
    return nullptr;
  }
};

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw TestDataError(fmt::format("{}: cannot open", p.string()));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Files folder_files(const fs::path& root) {
  Files f;
  f.label = root.string();
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file())
      f.text[fs::relative(e.path(), root).generic_string()] = read_file(e.path());
  return f;
}

Files zip_files(const std::string& path) {
  int err = 0;
  zip_t* z = zip_open(path.c_str(), ZIP_RDONLY, &err);
  if (z == nullptr) {
    zip_error_t ze;
    zip_error_init_with_code(&ze, err);
    const std::string why = zip_error_strerror(&ze);
    zip_error_fini(&ze);
    throw TestDataError(fmt::format("{}: not a readable zip file: {}", path, why));
  }
  std::unique_ptr<zip_t, int (*)(zip_t*)> guard(z, zip_close);
  Files f;
  f.label = path;
  const zip_int64_t n = zip_get_num_entries(z, 0);
  for (zip_int64_t i = 0; i < n; ++i) {
    zip_stat_t st;
    if (zip_stat_index(z, static_cast<zip_uint64_t>(i), 0, &st) != 0) continue;
    const std::string name = st.name;
    if (name.empty() || name.back() == '/') continue;
    zip_file_t* zf = zip_fopen_index(z, static_cast<zip_uint64_t>(i), 0);
    if (zf == nullptr)
      throw TestDataError(
          fmt::format("{}: entry {}: cannot be read: {}", path, name, zip_strerror(z)));
    std::string data(static_cast<std::size_t>(st.size), '\0');
    const zip_int64_t got = zip_fread(zf, data.data(), st.size);
    zip_fclose(zf);
    if (got != static_cast<zip_int64_t>(st.size))
      throw TestDataError(fmt::format("{}: entry {}: truncated", path, name));
    f.text[name] = std::move(data);
  }
  return f;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    out.push_back(line);
  }
  return out;
}

// "Key   :Value" -> (Key, Value); false when the line has no colon.
bool key_value(const std::string& line, std::string& key, std::string& value) {
  const auto c = line.find(':');
  if (c == std::string::npos) return false;
  key = trim(line.substr(0, c));
  value = trim(line.substr(c + 1));
  return !key.empty();
}

bool parse_number(const std::string& s, double& v) {
  const std::string t = trim(s);
  if (t.empty()) return false;
  const char* b = t.data();
  const char* e = t.data() + t.size();
  if (*b == '+') ++b;
  auto r = std::from_chars(b, e, v);
  return r.ec == std::errc() && r.ptr == e;
}

struct Header {
  std::map<std::string, std::pair<std::string, int>> fields;  // lower-case key -> value, line
  std::size_t first_value_line = 0;                           // index into the lines
  const std::pair<std::string, int>* get(const std::string& k) const {
    auto it = fields.find(lower(k));
    return it == fields.end() ? nullptr : &it->second;
  }
};

Header header_of(const std::vector<std::string>& lines) {
  Header h;
  std::size_t i = 0;
  for (; i < lines.size(); ++i) {
    std::string k, v;
    if (!key_value(lines[i], k, v)) break;
    h.fields.emplace(lower(k), std::make_pair(v, static_cast<int>(i + 1)));
  }
  h.first_value_line = i;
  return h;
}

double required_number(const Header& h, const std::string& key, const std::string& file) {
  const auto* f = h.get(key);
  if (f == nullptr)
    throw TestDataError(fmt::format("{}: the header has no \"{}\" line", file, key));
  double v = 0.0;
  if (!parse_number(f->first, v))
    throw TestDataError(
        fmt::format("{}:{}: {}: expected a number, found \"{}\"", file, f->second, key, f->first));
  return v;
}

TestChannel read_channel(const std::string& file, const std::string& text) {
  const auto lines = lines_of(text);
  const Header h = header_of(lines);
  TestChannel c;
  c.source = file;
  if (const auto* f = h.get("Channel code")) c.code = f->first;
  if (const auto* f = h.get("Name of the channel")) c.name = f->first;
  if (c.name.empty()) c.name = c.code;
  if (const auto* f = h.get("Reference system")) c.reference_system = f->first;
  if (const auto* f = h.get("Channel frequency class")) {
    double v = 0.0;
    if (parse_number(f->first, v)) c.cfc = static_cast<int>(std::lround(v));
  }
  const auto* unit = h.get("Unit");
  if (unit == nullptr)
    throw TestDataError(fmt::format("{}: the header has no \"Unit\" line", file));
  const auto conv = unit_to_si(unit->first);
  if (!conv)
    throw TestDataError(fmt::format("{}:{}: Unit: unknown unit \"{}\" (known: {})", file,
                                    unit->second, unit->first, known_units()));
  c.declared_unit = unit->first;
  c.unit = conv->si;
  const double t0 = required_number(h, "Time of first sample", file);
  const double dt = required_number(h, "Sampling interval", file);
  const double n_declared = required_number(h, "Number of samples", file);
  const int n_line = h.get("Number of samples")->second;
  if (!(dt > 0.0))
    throw TestDataError(fmt::format("{}:{}: Sampling interval: expected a positive time, found {}",
                                    file, h.get("Sampling interval")->second, dt));
  if (const auto* f = h.get("Reference channel"); f != nullptr && lower(f->first) == "explicit")
    throw TestDataError(fmt::format(
        "{}:{}: Reference channel: explicit time channels (non-uniform time) are not read; "
        "expected implicit (uniform sampling)",
        file, f->second));
  for (std::size_t i = h.first_value_line; i < lines.size(); ++i) {
    if (trim(lines[i]).empty()) continue;
    double v = 0.0;
    if (!parse_number(lines[i], v))
      throw TestDataError(
          fmt::format("{}:{}: expected a value, found \"{}\"", file, i + 1, trim(lines[i])));
    c.series.x.push_back(v * conv->factor);
  }
  if (static_cast<double>(c.series.x.size()) != n_declared)
    throw TestDataError(fmt::format(
        "{}:{}: Number of samples: the header says {}, the file holds {} values (wrong number of "
        "samples)",
        file, n_line, n_declared, c.series.x.size()));
  c.series.t.resize(c.series.x.size());
  for (std::size_t k = 0; k < c.series.t.size(); ++k) c.series.t[k] = t0 + dt * double(k);
  return c;
}

TestData read_files(const Files& f) {
  // The .mme file: the one at the top level (or the only one).
  std::vector<std::string> mmes;
  for (const auto& [p, t] : f.text)
    if (lower(fs::path(p).extension().string()) == ".mme") mmes.push_back(p);
  if (mmes.empty())
    throw TestDataError(fmt::format("{}: no .mme file (not an ISO-MME data set)", f.label));
  std::sort(mmes.begin(), mmes.end(),
            [](const std::string& a, const std::string& b) { return a.size() < b.size(); });
  const std::string mme = mmes.front();
  const fs::path base = fs::path(mme).parent_path();
  const std::string stem = fs::path(mme).stem().string();
  TestData d;
  d.source = f.label;
  for (const auto& line : lines_of(f.text.at(mme))) {
    std::string k, v;
    if (key_value(line, k, v)) {
      d.mme_lines.emplace_back(k, v);
      d.info.emplace(k, v);
    }
  }
  // The channel list: Channel/<stem>.chn (any case), else the only .chn in the Channel folder.
  const std::string chn_want = (base / "Channel" / (stem + ".chn")).generic_string();
  const std::string* chn = f.find(chn_want);
  if (chn == nullptr)
    throw TestDataError(
        fmt::format("{}: no channel list {} (ISO-MME: Channel/<test>.chn)", f.label, chn_want));
  const std::string chn_label = f.label + "/" + *chn;
  const auto chn_lines = lines_of(f.text.at(*chn));
  const Header ch = header_of(chn_lines);
  const auto* count = ch.get("Number of channels");
  if (count == nullptr)
    throw TestDataError(fmt::format("{}: no \"Number of channels\" line", chn_label));
  double nc = 0.0;
  if (!parse_number(count->first, nc) || nc < 0 || nc != std::floor(nc))
    throw TestDataError(
        fmt::format("{}:{}: Number of channels: expected a whole number, found \"{}\"", chn_label,
                    count->second, count->first));
  const std::string chn_stem = fs::path(*chn).stem().string();
  for (int i = 1; i <= static_cast<int>(nc); ++i) {
    const std::string want =
        (fs::path(*chn).parent_path() / fmt::format("{}.{:03}", chn_stem, i)).generic_string();
    const std::string* p = f.find(want);
    if (p == nullptr) {
      const auto* line = ch.get(fmt::format("Name of channel {:03}", i));
      throw TestDataError(fmt::format(
          "{}:{}: channel {} is listed but its file {} is missing (missing channel file)",
          chn_label, line ? line->second : count->second, i, want));
    }
    d.channels.push_back(read_channel(f.label + "/" + *p, f.text.at(*p)));
  }
  return d;
}

}  // namespace

TestData read_mme(const std::string& path) {
  const fs::path p(path);
  if (!fs::exists(p)) throw TestDataError(fmt::format("{}: no such file or folder", path));
  if (fs::is_directory(p)) return read_files(folder_files(p));
  const std::string ext = lower(p.extension().string());
  if (ext == ".zip") return read_files(zip_files(path));
  if (ext == ".mme") {
    TestData d = read_files(folder_files(p.has_parent_path() ? p.parent_path() : fs::path(".")));
    return d;
  }
  throw TestDataError(fmt::format(
      "{}: expected an ISO-MME data set (a folder, a .mme file or a .zip) or a .csv file", path));
}

TestData read_test_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw TestDataError(fmt::format("{}: cannot open", path));
  std::string line;
  int ln = 0;
  // Comment lines (#) before the header are skipped.
  do {
    if (!std::getline(in, line)) throw TestDataError(fmt::format("{}: empty file", path));
    ++ln;
    if (!line.empty() && line.back() == '\r') line.pop_back();
  } while (!line.empty() && line[0] == '#');
  std::vector<std::string> cols;
  {
    std::stringstream s(line);
    std::string c;
    while (std::getline(s, c, ',')) cols.push_back(trim(c));
  }
  if (cols.size() < 2)
    throw TestDataError(fmt::format(
        "{}:{}: expected a header \"time [s],name [unit],...\", found \"{}\"", path, ln, line));
  const int header_line = ln;
  std::vector<UnitConversion> conv;
  TestData d;
  d.source = path;
  for (std::size_t j = 0; j < cols.size(); ++j) {
    const auto a = cols[j].find('['), b = cols[j].rfind(']');
    if (a == std::string::npos || b == std::string::npos || b < a)
      throw TestDataError(
          fmt::format("{}:{}: column {} \"{}\": no unit in brackets (expected \"name [unit]\")",
                      path, header_line, j + 1, cols[j]));
    const std::string unit = trim(cols[j].substr(a + 1, b - a - 1));
    const auto u = unit_to_si(unit);
    if (!u)
      throw TestDataError(fmt::format("{}:{}: column {} \"{}\": unknown unit \"{}\" (known: {})",
                                      path, header_line, j + 1, cols[j], unit, known_units()));
    if (j == 0 && u->si != "s")
      throw TestDataError(fmt::format("{}:{}: column 1 \"{}\": expected time in s or ms", path,
                                      header_line, cols[j]));
    conv.push_back(*u);
    if (j > 0) {
      TestChannel c;
      c.name = trim(cols[j].substr(0, a));
      const bool iso =
          c.name.size() == 16 && std::all_of(c.name.begin(), c.name.end(), [](char ch) {
            return std::isalnum(static_cast<unsigned char>(ch));
          });
      if (iso) c.code = c.name;
      c.unit = u->si;
      c.declared_unit = unit;
      c.source = path;
      d.channels.push_back(std::move(c));
    }
  }
  std::vector<double> t;
  while (std::getline(in, line)) {
    ++ln;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty()) continue;
    std::stringstream s(line);
    std::string cell;
    std::size_t j = 0;
    while (std::getline(s, cell, ',')) {
      double v = 0.0;
      if (j >= cols.size() || !parse_number(cell, v))
        throw TestDataError(fmt::format("{}:{}: column {}: expected a number, found \"{}\"", path,
                                        ln, j + 1, trim(cell)));
      v *= conv[j].factor;
      if (j == 0)
        t.push_back(v);
      else
        d.channels[j - 1].series.x.push_back(v);
      ++j;
    }
    if (j != cols.size())
      throw TestDataError(
          fmt::format("{}:{}: {} values, the header has {} columns", path, ln, j, cols.size()));
  }
  check_uniform_time(t, path, header_line + 1);
  for (auto& c : d.channels) c.series.t = t;
  return d;
}

TestData read_test_data(const std::string& path) {
  if (lower(fs::path(path).extension().string()) == ".csv") return read_test_csv(path);
  return read_mme(path);
}

}  // namespace hsri3d::testdata
