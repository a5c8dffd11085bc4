// Responses of a run: channels at the print points, and the injury evaluation's criteria.

#include "hsri3d/study/responses.h"

#include <fmt/format.h>

#include <cmath>

#include "hsri3d/injury/sample_channels.h"
#include "hsri3d/output/channels.h"

namespace hsri3d::study {

namespace {

std::string upper(std::string s) {
  for (char& c : s)
    c = c == '_' ? ' ' : static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

// Mirrors which quantities injury/modern_criteria.cpp and injury/report_checks.cpp report for a
// model; tests/study/responses_test.cpp checks it against an evaluation of the sample run.
std::vector<InjuryQuantity> injury_quantities(const Model& m) {
  const int clip_ms = static_cast<int>(std::lround(InjuryOptions{}.clip_duration * 1000));
  std::vector<InjuryQuantity> q = {
      {"HIC15", "G**2.5 SEC", true},
      {"HIC36", "G**2.5 SEC", true},
      {"HEAD PEAK", "G", true},
      {fmt::format("HEAD {} MS CLIP", clip_ms), "G", true},
      {fmt::format("HEAD {} MS CUMULATIVE", clip_ms), "G", true},
      {fmt::format("CHEST {} MS CLIP", clip_ms), "G", true},
      {fmt::format("CHEST {} MS CUMULATIVE", clip_ms), "G", true},
      {"HEAD ANGULAR ACCEL PEAK", "RAD/SEC**2", true},
  };
  for (int b = 0; b < kBeltSegments; ++b)
    if (m.belts[b].used) q.push_back({injury::belt_label(b) + " PEAK", "LB", true});
  q.push_back({"SEVERITY INDEX", "G**2.5 SEC", false});
  for (const char* j : {"NECK", "HIP"})
    for (const char* a : {"YAW", "PITCH", "ROLL"})
      q.push_back({fmt::format("{} {} ANGLE", j, a), "DEG", false});
  q.push_back({"HEAD PITCH ACCELERATION", "DEG/SEC**2", false});
  q.push_back({"HEAD SIDE ACCELERATION", "G", false});
  q.push_back({"CHEST FORWARD ACCELERATION", "G", false});
  if (m.designations.chest >= 1 && m.designations.chest <= kMaxEllipsoids)
    q.push_back({"CHEST LOAD", "LB", false});
  if (m.belts[0].used || m.belts[1].used) q.push_back({"SHOULDER BELT LOAD", "LB", false});
  if (m.belts[2].used || m.belts[3].used) q.push_back({"PELVIC BELT LOAD", "LB", false});
  for (int b = 0; b < kBeltSegments; ++b)
    if (m.belts[b].used && m.belts[b].tolerance > 0.0)
      q.push_back({injury::belt_label(b) + " LOAD", "LB", false});
  if (m.designations.knee >= 1 && m.designations.knee <= kMaxEllipsoids)
    q.push_back({"KNEE LOAD", "LB", false});
  q.push_back({"CHEST S-I ACCELERATION", "G", false});
  return q;
}

bool needs_injury(const std::vector<Response>& responses) {
  for (const Response& r : responses)
    if (r.kind != Response::Kind::ChannelMax && r.kind != Response::Kind::ChannelMin &&
        r.kind != Response::Kind::ChannelAt && r.kind != Response::Kind::ChannelPeakTime)
      return true;
  return false;
}

InjuryOptions injury_options(const std::vector<Response>& responses) {
  InjuryOptions o;
  o.modern_criteria.emplace();
  // A criterion's target is the name it is reported under (resolve_response); the names of page
  // 4's quantities match no modern criterion.
  for (const Response& r : responses)
    if (r.kind == Response::Kind::Criterion) o.modern_criteria->push_back(r.target);
  return o;
}

void resolve_response(Response& r, const Model& base) {
  using K = Response::Kind;
  switch (r.kind) {
    case K::ChannelMax:
    case K::ChannelMin:
    case K::ChannelAt:
    case K::ChannelPeakTime: {
      const auto ch = channels::find_channel(r.channel);
      if (!ch)
        throw StudyError(r.where, "no such channel: " + channels::why_not_a_channel(r.channel));
      const std::string what = r.kind == K::ChannelMax   ? "maximum"
                               : r.kind == K::ChannelMin ? "minimum"
                               : r.kind == K::ChannelAt
                                   ? fmt::format("value at t = {} s", r.time)
                                   : std::string("time of the largest magnitude");
      r.unit = r.kind == K::ChannelPeakTime ? "s" : ch->unit;
      r.definition =
          fmt::format("{} of channel {} ({}) at the print points", what, ch->number, ch->column());
      return;
    }
    case K::SeverityIndex:
      r.unit = "G**2.5 SEC";
      r.definition = "severity index of the whole run (page 4)";
      return;
    case K::Criterion:
    case K::ExceedCount:
    case K::ExceedDuration: {
      const std::string want = upper(r.target);
      std::vector<std::string> names;
      for (const InjuryQuantity& q : injury_quantities(base)) {
        if (r.kind != K::Criterion && q.modern) continue;
        names.push_back(q.name);
        if (q.name != want) continue;
        r.target = q.name;
        if (r.kind == K::Criterion) {
          r.unit = q.unit;
          r.definition = q.modern ? q.name + " (modern criterion)" : q.name + ", peak (page 4)";
        } else if (r.kind == K::ExceedCount) {
          r.unit = "";
          r.definition = "number of excursions of " + q.name + " past its tolerance (page 4)";
        } else {
          r.unit = "s";
          r.definition = "total time of " + q.name + " past its tolerance (page 4)";
        }
        return;
      }
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      throw StudyError(r.where,
                       "the base run has no injury quantity \"" + r.target + "\"; it has " + list);
    }
  }
}

namespace {

std::optional<double> channel_response(const Response& r, const RunResult& run) {
  const auto ch = channels::find_channel(r.channel);
  if (!ch || run.points.empty()) return std::nullopt;
  const Model& m = run.model;
  using K = Response::Kind;
  if (r.kind == K::ChannelAt) {
    // Linear between the print points around the time; nothing outside the run.
    const auto& p = run.points;
    if (r.time < p.front().time || r.time > p.back().time) return std::nullopt;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p[i].time == r.time) return channels::channel_value(*ch, p[i], m);
      if (i + 1 < p.size() && p[i + 1].time > r.time) {
        const double a = channels::channel_value(*ch, p[i], m);
        const double b = channels::channel_value(*ch, p[i + 1], m);
        const double w = (r.time - p[i].time) / (p[i + 1].time - p[i].time);
        return a + w * (b - a);
      }
    }
    return std::nullopt;
  }
  double best = 0.0, best_time = 0.0;
  bool first = true;
  for (const PrintPoint& p : run.points) {
    const double v = channels::channel_value(*ch, p, m);
    const bool better = r.kind == K::ChannelMax   ? v > best
                        : r.kind == K::ChannelMin ? v < best
                                                  : std::abs(v) > std::abs(best);
    if (first || better) {
      best = v;
      best_time = p.time;
      first = false;
    }
  }
  return r.kind == K::ChannelPeakTime ? best_time : best;
}

std::optional<double> injury_response(const Response& r, const InjuryReport& injury) {
  using K = Response::Kind;
  if (r.kind == K::SeverityIndex) return injury.severity_index;
  if (r.kind == K::Criterion)
    for (const ModernCriterion& c : injury.modern)
      if (c.name == r.target) return c.value;
  for (const ToleranceCheck& c : injury.checks) {
    if (c.quantity != r.target) continue;
    if (r.kind == K::Criterion) return c.peak.value;
    if (r.kind == K::ExceedCount) return static_cast<double>(c.excursions.size());
    double total = 0.0;
    for (const auto& e : c.excursions) total += e.duration();
    return total;
  }
  return std::nullopt;
}

}  // namespace

std::vector<std::optional<double>> evaluate_responses(const std::vector<Response>& responses,
                                                      const RunResult& run,
                                                      const InjuryReport* injury) {
  std::vector<std::optional<double>> out;
  out.reserve(responses.size());
  for (const Response& r : responses) {
    switch (r.kind) {
      case Response::Kind::ChannelMax:
      case Response::Kind::ChannelMin:
      case Response::Kind::ChannelAt:
      case Response::Kind::ChannelPeakTime:
        out.push_back(channel_response(r, run));
        break;
      default:
        out.push_back(injury ? injury_response(r, *injury) : std::nullopt);
    }
  }
  return out;
}

}  // namespace hsri3d::study
