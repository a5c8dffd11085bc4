// Writing an ISO/TS 13499 data set (test_data.h): the .mme test information, the .chn channel
// list and one channel file per channel, each a block of "Key<padded to 28>:Value" header lines
// followed by one value per line.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "hsri3d/testdata/test_data.h"

namespace hsri3d::testdata {

namespace fs = std::filesystem;

const TestChannel* TestData::find_code(const std::string& c) const {
  for (const auto& ch : channels)
    if (!ch.code.empty() && ch.code == c) return &ch;
  return nullptr;
}

const TestChannel* TestData::find_name(const std::string& n) const {
  for (const auto& ch : channels)
    if (ch.name == n) return &ch;
  return nullptr;
}

char filter_class_letter(int cfc) {
  switch (cfc) {
    case 1000:
      return 'A';
    case 600:
      return 'B';
    case 180:
      return 'C';
    case 60:
      return 'D';
    default:
      return '0';
  }
}

int cfc_of_filter_class(char letter) {
  switch (letter) {
    case 'A':
    case 'E':
      return 1000;
    case 'B':
    case 'F':
      return 600;
    case 'C':
    case 'G':
      return 180;
    case 'D':
    case 'H':
      return 60;
    default:
      return 0;
  }
}

namespace {

std::string field(const std::string& key, const std::string& value) {
  return fmt::format("{:<28}:{}\n", key, value);
}

std::string number(double v, int digits) { return fmt::format("{:.{}E}", v, digits - 1); }

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw TestDataError(fmt::format("{}: cannot write", p.string()));
}

std::string channel_file(const TestChannel& c, const std::string& code, int digits) {
  const auto& s = c.series;
  const double dt = s.size() >= 2 ? (s.t.back() - s.t.front()) / double(s.size() - 1) : 0.0;
  std::size_t imax = 0, imin = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s.x[k] > s.x[imax]) imax = k;
    if (s.x[k] < s.x[imin]) imin = k;
  }
  std::string o;
  o += field("Channel code", code);
  o += field("Laboratory channel code", code);
  o += field("Customer channel code", code);
  o += field("Name of the channel", c.name);
  o += field("Location", code.substr(2, 10));
  o += field("Direction", code.substr(14, 1));
  o += field("Channel frequency class", c.cfc ? std::to_string(c.cfc) : "NOVALUE");
  o += field("Reference system", c.reference_system);
  o += field("Data source", "calculation");
  o += field("Unit", c.unit);
  o += field("Dimension", code.substr(12, 2));
  o += field("Time of first sample", s.empty() ? "NOVALUE" : number(s.t.front(), digits));
  o += field("Sampling interval", number(dt, digits));
  o += field("Number of samples", std::to_string(s.size()));
  if (!s.empty()) {
    o += field("First global maximum value", number(s.x[imax], digits));
    o += field("Time of maximum value", number(s.t[imax], digits));
    o += field("First global minimum value", number(s.x[imin], digits));
    o += field("Time of minimum value", number(s.t[imin], digits));
  }
  o += field("Data status", "ok");
  for (double v : s.x) o += number(v, digits) + '\n';
  return o;
}

}  // namespace

void write_mme(const std::string& dir, const std::string& name, const TestData& data, int digits) {
  const fs::path target(dir);
  std::error_code ec;
  if (fs::exists(target)) {
    bool is_data_set = fs::is_directory(target) && fs::is_empty(target);
    if (fs::is_directory(target))
      for (const auto& e : fs::directory_iterator(target))
        if (e.path().extension() == ".mme") is_data_set = true;
    if (!is_data_set)
      throw TestDataError(fmt::format(
          "{}: exists and is not an ISO-MME data set (no .mme file); not replaced", dir));
  }
  for (const auto& c : data.channels)
    if (c.code.size() != 16)
      throw TestDataError(
          fmt::format("channel \"{}\": code \"{}\" is not 16 characters", c.name, c.code));
  // Everything into a temporary folder beside the target, then one rename.
  std::mt19937_64 rng(std::random_device{}());
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const fs::path tmp =
      parent / fmt::format(".{}.tmp{:x}", target.filename().string(), rng() & 0xffffff);
  fs::create_directories(tmp / "Channel", ec);
  if (ec) throw TestDataError(fmt::format("{}: cannot create: {}", tmp.string(), ec.message()));
  try {
    std::string mme;
    for (const auto& [k, v] : data.mme_lines) mme += field(k, v);
    write_text(tmp / (name + ".mme"), mme);
    std::string chn;
    chn += field("Instrumentation standard", "SAE J211 (calculated channels)");
    chn += field("Number of channels", std::to_string(data.channels.size()));
    for (std::size_t i = 0; i < data.channels.size(); ++i) {
      const auto& c = data.channels[i];
      chn += field(fmt::format("Name of channel {:03}", i + 1), c.code + " / " + c.name);
      write_text(tmp / "Channel" / fmt::format("{}.{:03}", name, i + 1),
                 channel_file(c, c.code, digits));
    }
    write_text(tmp / "Channel" / (name + ".chn"), chn);
    if (fs::exists(target)) {
      const fs::path old =
          parent / fmt::format(".{}.old{:x}", target.filename().string(), rng() & 0xffffff);
      fs::rename(target, old);
      fs::rename(tmp, target);
      fs::remove_all(old, ec);
    } else {
      fs::rename(tmp, target);
    }
  } catch (const fs::filesystem_error& e) {
    fs::remove_all(tmp, ec);
    throw TestDataError(fmt::format("{}: {}", dir, e.what()));
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
}

void check_uniform_time(const std::vector<double>& t, const std::string& where, int first_line) {
  if (t.size() < 2) return;
  // Every step equal to the first within 0.1 % (times are often written with few digits).
  const double first = t[1] - t[0];
  for (std::size_t k = 1; k < t.size(); ++k) {
    const double step = t[k] - t[k - 1];
    if (!(first > 0.0) || !(step > 0.0) || std::abs(step - first) > 1e-3 * first)
      throw TestDataError(
          fmt::format("{}:{}: time {} s follows {} s: a step of {} s where the first step is {} s "
                      "(non-uniform time; the reader needs uniform sampling)",
                      where, first_line + static_cast<int>(k), t[k], t[k - 1], step, first));
  }
}

}  // namespace hsri3d::testdata
