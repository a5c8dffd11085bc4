// The X card and M card tolerances of the injury data: their defaults (Table 7, Table 15 page 2)
// and the checks of what a deck gives (injury.h).
#include <fmt/format.h>

#include "hsri3d/injury/injury.h"

namespace hsri3d {

namespace {

std::string at(const SourceLocation& w) {
  if (w.file.empty() && w.line == 0) return {};
  return fmt::format("{}:{}: ", w.file, w.line);
}

const char* const kAxis[3] = {"yaw", "pitch", "roll"};
const char* const kNumberWord[3] = {"one", "two", "three"};

}  // namespace

AngleLimits default_angle_limits(bool flexible) {
  AngleLimits a;
  a.lower = flexible ? kFlexibleTorsoAngleLower : kStiffTorsoAngleLower;
  a.upper = flexible ? kFlexibleTorsoAngleUpper : kStiffTorsoAngleUpper;
  return a;
}

double combined_belt_tolerance(const Model& model, int pair) {
  double sum = 0.0;
  for (int b = 2 * pair; b < 2 * pair + 2; ++b)
    if (model.belts[b].used && model.belts[b].tolerance > 0.0) sum += model.belts[b].tolerance;
  if (sum > 0.0) return sum;
  return pair == 0 ? kDefaultShoulderBeltTolerance : kDefaultLapBeltTolerance;
}

InjuryInputError::InjuryInputError(std::vector<std::string> m)
    : std::runtime_error([&] {
        std::string s = "injury input:";
        for (const auto& x : m) s += "\n  " + x;
        return s;
      }()),
      messages(std::move(m)) {}

std::vector<std::string> injury_input_errors(const Model& m) {
  std::vector<std::string> e;
  // Y card: probabilities must lie in 0..1 (Table 7).
  if (m.probabilities.given)
    for (int i = 0; i < 3; ++i) {
      const double p = m.probabilities.p[i];
      if (!(p >= 0.0 && p <= 1.0))
        e.push_back(
            fmt::format("Y card, field {} (probability of event {}{}): {} is outside 0 to 1", i + 1,
                        kNumberWord[i],
                        m.probabilities.names[i].empty() ? std::string()
                                                         : ", \"" + m.probabilities.names[i] + "\"",
                        p));
    }
  // X card form 0: tolerances must not be negative.
  const InjuryTolerances& t = m.tolerances;
  const std::pair<double, const char*> scalars[7] = {
      {t.severity_index, "severity index limit"},
      {t.pitch_concussion, "pitch concussion, rad/s^2"},
      {t.head_side_accel, "head side acceleration, g"},
      {t.chest_force, "chest force, lb"},
      {t.knee_force, "knee force, lb"},
      {t.chest_ap_accel, "forward chest acceleration, g"},
      {t.chest_si_accel, "chest S-I g-load, g"}};
  for (int f = 0; f < 7; ++f)
    if (!(scalars[f].first >= 0.0))
      e.push_back(fmt::format("X card (field 1 = 0), field {} ({}): {} is negative", f + 2,
                              scalars[f].second, scalars[f].first));
  // X card forms 1 and 2: each lower limit at or below its upper limit.
  for (int j = 0; j < 2; ++j)
    for (int a = 0; a < 3; ++a)
      if (t.angle_lower[j][a] > t.angle_upper[j][a])
        e.push_back(fmt::format(
            "X card (field 1 = 1), field {} ({} {} lower limit): {} deg is above the upper limit "
            "{} deg (X card with field 1 = 2, field {})",
            2 + 3 * j + a, j == 0 ? "neck" : "hip", kAxis[a], t.angle_lower[j][a],
            t.angle_upper[j][a], 2 + 3 * j + a));
  // M card field 8.
  for (int b = 0; b < kBeltSegments; ++b)
    if (m.belts[b].tolerance < 0.0)
      e.push_back(
          fmt::format("{}M card for belt {} ({}), field 8 (injury tolerance): {} lb is "
                      "negative",
                      at(m.belts[b].where), b + 1, belt_name(b), m.belts[b].tolerance));
  // K card: designations must name defined contacts and ellipsoids.
  const Designations& d = m.designations;
  auto contact = [&](int n, int field, const char* what) {
    if (n != 0 && !m.contact(n))
      e.push_back(fmt::format("K card, field {} ({}): contact {} is not defined (no J card)", field,
                              what, n));
  };
  auto ellipsoid = [&](int n, int field, const char* what) {
    if (n != 0 && !m.ellipsoid(n))
      e.push_back(fmt::format("K card, field {} ({}): ellipsoid {} is not defined (no B card)",
                              field, what, n));
  };
  contact(d.seat_back, 1, "seat back contact");
  contact(d.seat_cushion, 2, "seat cushion contact");
  ellipsoid(d.chest, 3, "chest ellipsoid");
  ellipsoid(d.knee, 4, "knee ellipsoid");
  for (std::size_t i = 0; i < d.forward_contacts.size(); ++i)
    contact(d.forward_contacts[i], static_cast<int>(5 + i), "forward vehicle structure contact");
  return e;
}

void validate_injury_input(const Model& model) {
  auto e = injury_input_errors(model);
  if (!e.empty()) throw InjuryInputError(std::move(e));
}

}  // namespace hsri3d
