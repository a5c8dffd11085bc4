#include "hsri3d/correlation/correlate.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>

namespace hsri3d::correlation {

using testdata::TestChannel;
using testdata::TestDataError;

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

const TestChannel* find(const std::vector<TestChannel>& list, const std::string& what) {
  for (const auto& c : list)
    if (!c.code.empty() && c.code == what) return &c;
  for (const auto& c : list)
    if (c.name == what) return &c;
  return nullptr;
}

// Channels sampled for the report's charts: at most `max` points (every k-th sample).
nlohmann::json curve_json(const injury::Series& s, std::size_t max = 2000) {
  const std::size_t step = std::max<std::size_t>(1, (s.size() + max - 1) / max);
  nlohmann::json t = nlohmann::json::array(), x = nlohmann::json::array();
  for (std::size_t k = 0; k < s.size(); k += step) {
    t.push_back(s.t[k]);
    x.push_back(s.x[k]);
  }
  return {{"t", t}, {"x", x}};
}

}  // namespace

std::vector<ChannelPair> read_mapping(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw TestDataError(fmt::format("{}: cannot open the mapping file", path));
  std::vector<ChannelPair> out;
  std::string line;
  int ln = 0;
  while (std::getline(in, line)) {
    ++ln;
    if (const auto h = line.find('#'); h != std::string::npos) line = line.substr(0, h);
    if (trim(line).empty()) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos || trim(line.substr(0, eq)).empty() ||
        trim(line.substr(eq + 1)).empty())
      throw TestDataError(fmt::format(
          "{}:{}: expected \"OUR CHANNEL = TEST CHANNEL\" (ISO codes or names), found \"{}\"", path,
          ln, trim(line)));
    out.push_back({trim(line.substr(0, eq)), trim(line.substr(eq + 1)), ln});
  }
  if (out.empty()) throw TestDataError(fmt::format("{}: the mapping file pairs no channels", path));
  return out;
}

std::vector<ChannelPair> default_mapping(const std::vector<TestChannel>& ours,
                                         const testdata::TestData& test) {
  std::vector<ChannelPair> out;
  for (const auto& t : test.channels) {
    if (t.code.size() != 16) continue;
    for (const auto& o : ours)
      if (o.code.size() == 16 && o.code.compare(0, 15, t.code, 0, 15) == 0) {
        out.push_back({o.code, t.code, 0});
        break;
      }
  }
  return out;
}

Correlation correlate(const std::vector<TestChannel>& ours, const testdata::TestData& test,
                      const std::vector<ChannelPair>& pairs, const CorrelationOptions& o) {
  Correlation c;
  c.test_source = test.source;
  for (const auto& p : pairs) {
    const std::string where = p.line ? fmt::format("mapping line {}", p.line) : "default mapping";
    const TestChannel* a = find(ours, p.ours);
    if (a == nullptr)
      throw TestDataError(
          fmt::format("{}: our channel \"{}\" is not one the run has", where, p.ours));
    const TestChannel* b = find(test.channels, p.test);
    if (b == nullptr)
      throw TestDataError(
          fmt::format("{}: test channel \"{}\" is not in {}", where, p.test, test.source));
    if (a->unit != b->unit)
      throw TestDataError(fmt::format("{}: our \"{}\" is in {}, the test's \"{}\" in {} ({})",
                                      where, a->name, a->unit, b->name, b->unit, b->source));
    ChannelRating r;
    r.pair = p;
    r.ours_code = a->code;
    r.ours_name = a->name;
    r.test_code = b->code;
    r.test_name = b->name;
    r.unit = a->unit;
    r.ours = a->series;
    r.test = b->series;
    int cfc = b->cfc;
    if (cfc == 0 && b->code.size() == 16) cfc = testdata::cfc_of_filter_class(b->code[15]);
    if (o.match_filter && cfc > 0 && a->cfc == 0 && r.ours.size() >= 2) {
      r.ours = injury::filter_series(r.ours, cfc);
      r.cfc = cfc;
    }
    try {
      r.rating = rate_iso18571(r.test, r.ours, o.t_start, o.t_end, o.parameters);
    } catch (const RatingError& e) {
      std::string why =
          fmt::format("{} (\"{}\" against \"{}\"): {}", where, a->name, b->name, e.what());
      if (!o.skip_unratable) throw RatingError(why);
      c.skipped.push_back({p, std::move(why)});
      continue;
    }
    c.channels.push_back(std::move(r));
  }
  if (!c.channels.empty()) {
    double sum = 0.0, mn = 1.0;
    for (const auto& r : c.channels) {
      sum += r.rating.rating;
      mn = std::min(mn, r.rating.rating);
    }
    c.mean_rating = sum / static_cast<double>(c.channels.size());
    c.min_rating = mn;
  }
  return c;
}

nlohmann::json correlation_to_json(const Correlation& c, const CorrelationOptions& o, bool curves) {
  using nlohmann::json;
  const auto& p = o.parameters;
  json list = json::array();
  for (const auto& r : c.channels) {
    json j = {{"ours", {{"code", r.ours_code}, {"name", r.ours_name}}},
              {"test", {{"code", r.test_code}, {"name", r.test_name}}},
              {"unit", r.unit},
              {"matched_cfc", r.cfc},
              {"corridor", r.rating.corridor},
              {"phase", r.rating.phase},
              {"magnitude", r.rating.magnitude},
              {"slope", r.rating.slope},
              {"rating", r.rating.rating},
              {"grade", grade_name(r.rating.grade)},
              {"time_shift_s", r.rating.time_shift},
              {"correlation", r.rating.correlation},
              {"magnitude_error", r.rating.magnitude_error},
              {"slope_error", r.rating.slope_error},
              {"interval_s", {r.rating.t_start, r.rating.t_end}},
              {"samples", r.rating.samples}};
    if (curves) j["curves"] = {{"ours", curve_json(r.ours)}, {"test", curve_json(r.test)}};
    list.push_back(j);
  }
  return {{"standard", "ISO/TS 18571"},
          {"test", c.test_source},
          {"parameters",
           {{"a0", p.a0},
            {"b0", p.b0},
            {"k_z", p.k_z},
            {"max_shift", p.max_shift},
            {"max_magnitude_error", p.max_magnitude},
            {"max_slope_error", p.max_slope},
            {"dtw_window", p.dtw_window},
            {"weights",
             {{"corridor", p.w_z}, {"phase", p.w_p}, {"magnitude", p.w_m}, {"slope", p.w_s}}},
            {"resampling_step_s", p.dt}}},
          {"channels", list},
          {"skipped",
           [&] {
             json sk = json::array();
             for (const auto& x : c.skipped)
               sk.push_back({{"ours", x.pair.ours}, {"test", x.pair.test}, {"reason", x.reason}});
             return sk;
           }()},
          {"mean_rating", c.mean_rating},
          {"min_rating", c.min_rating},
          {"mean_grade", grade_name(grade_of(c.mean_rating))}};
}

}  // namespace hsri3d::correlation
