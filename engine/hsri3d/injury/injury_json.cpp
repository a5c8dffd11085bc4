// The machine-readable injury summary (injury_to_json, injury.h).
#include "hsri3d/injury/injury.h"

namespace hsri3d {

using injury::ExceedMode;

namespace {

std::string mode_name(ExceedMode m) {
  switch (m) {
    case ExceedMode::Above:
      return "above";
    case ExceedMode::Below:
      return "below";
    case ExceedMode::Magnitude:
      return "magnitude above";
  }
  return "?";
}

}  // namespace

nlohmann::json injury_to_json(const InjuryReport& r) {
  using nlohmann::json;
  json j;
  j["units"] = {{"time", "s"}, {"note", "each value carries its own unit"}};
  j["basis"] = r.basis == InjuryBasis::Steps ? "integration steps" : "print points";
  j["samples"] = r.samples;
  j["severity_index"] = {
      {"value", r.severity_index},
      {"unit", "g^2.5 s"},
      {"definition", r.options.severity_from_resultant
                         ? "integral of a^2.5 dt, a = head resultant (g)"
                         : "integral of |a|^2.5 dt, a = head A-P component (g)"}};
  j["head_pitch_acceleration"] = r.options.head_pitch == HeadPitch::EulerAngle
                                     ? "second derivative of the head pitch angle (report)"
                                     : "head angular acceleration about its lateral axis j2";
  j["excursion_start"] = r.options.crossing == injury::Crossing::Linear
                             ? "linear crossing of the tolerance"
                             : "1971 EXCES arithmetic (tol - |x[k-1]|) / |x[k] - x[k-1]|";
  json checks = json::array();
  for (const auto& c : r.checks) {
    json e = json::array();
    for (const auto& x : c.excursions)
      e.push_back({{"peak", x.peak},
                   {"time_of_peak_s", x.t_peak},
                   {"start_s", x.start},
                   {"end_s", x.end},
                   {"duration_s", x.duration()}});
    json cj = {{"quantity", c.quantity},
               {"unit", c.unit},
               {"tolerance", c.tolerance},
               {"test", c.range ? "below lower or above upper limit" : mode_name(c.mode)},
               {"weighting_code", c.weighting},
               {"peak", {{"value", c.peak.value}, {"time_s", c.peak.time}}},
               {"excursions", e}};
    if (c.range) cj["lower_limit"] = c.lower;
    checks.push_back(cj);
  }
  j["checks"] = checks;
  j["angle_limits_deg"] = {{"flexible_torso", r.flexible_torso},
                           {"lower", r.angle_limits.lower},
                           {"upper", r.angle_limits.upper}};
  j["belt_tolerances_lb"] = {{"combined_shoulder", r.belt_tolerances[0]},
                             {"combined_lap", r.belt_tolerances[1]}};
  if (r.probability_given)
    j["probability"] = {
        {"events", r.event_names}, {"probabilities", r.probabilities}, {"product", r.probability}};
  json modern = json::array();
  for (const auto& c : r.modern)
    modern.push_back({{"name", c.name},
                      {"value", c.value},
                      {"unit", c.unit},
                      {"t1_s", c.t1},
                      {"t2_s", c.t2},
                      {"cfc", c.cfc},
                      {"definition", c.definition}});
  j["modern"] = modern;
  return j;
}

}  // namespace hsri3d
