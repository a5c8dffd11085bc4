#include "hsri3d/scenario/units.h"

#include <charconv>
#include <cmath>

namespace hsri3d {

namespace {
constexpr double kInch = 0.0254;                 // m
constexpr double kPoundForce = 4.4482216152605;  // N
constexpr double kFoot = 0.3048;                 // m
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kReportG = 386.4 * kInch;  // m/s^2 (report: ESG = 386.4 in/s^2)
}  // namespace

const std::vector<Unit>& unit_table() {
  static const std::vector<Unit> units = {
      {"in", "length", kInch},
      {"m", "length", 1.0},
      {"mm", "length", 1e-3},
      {"cm", "length", 1e-2},
      {"ft", "length", kFoot},
      {"in/s", "velocity", kInch},
      {"m/s", "velocity", 1.0},
      {"mm/s", "velocity", 1e-3},
      {"ft/s", "velocity", kFoot},
      {"km/h", "velocity", 1.0 / 3.6},
      {"mph", "velocity", 0.44704},
      {"lb s^2/in", "mass", kPoundForce / kInch},
      {"lbf s^2/in", "mass", kPoundForce / kInch},
      {"kg", "mass", 1.0},
      {"lb in s^2", "moment of inertia", kPoundForce * kInch},
      {"lbf in s^2", "moment of inertia", kPoundForce * kInch},
      {"kg m^2", "moment of inertia", 1.0},
      {"lb", "force", kPoundForce},
      {"lbf", "force", kPoundForce},
      {"N", "force", 1.0},
      {"kN", "force", 1e3},
      {"lb/in", "stiffness", kPoundForce / kInch},
      {"lbf/in", "stiffness", kPoundForce / kInch},
      {"N/m", "stiffness", 1.0},
      {"N/mm", "stiffness", 1e3},
      {"kN/m", "stiffness", 1e3},
      {"lb/in^2", "quadratic stiffness", kPoundForce / (kInch * kInch)},
      {"lbf/in^2", "quadratic stiffness", kPoundForce / (kInch * kInch)},
      {"N/m^2", "quadratic stiffness", 1.0},
      {"kN/m^2", "quadratic stiffness", 1e3},
      {"lb/in^3", "cubic stiffness", kPoundForce / (kInch * kInch * kInch)},
      {"lbf/in^3", "cubic stiffness", kPoundForce / (kInch * kInch * kInch)},
      {"N/m^3", "cubic stiffness", 1.0},
      {"kN/m^3", "cubic stiffness", 1e3},
      {"lb s/in", "damping", kPoundForce / kInch},
      {"lbf s/in", "damping", kPoundForce / kInch},
      {"N s/m", "damping", 1.0},
      {"kN s/m", "damping", 1e3},
      {"deg", "angle", kDeg},
      {"rad", "angle", 1.0},
      {"deg/s", "angular velocity", kDeg},
      {"rad/s", "angular velocity", 1.0},
      {"deg/s^2", "angular acceleration", kDeg},
      {"rad/s^2", "angular acceleration", 1.0},
      {"in lb/rad", "joint stiffness", kPoundForce * kInch},
      {"lb in/rad", "joint stiffness", kPoundForce * kInch},
      {"in lbf/rad", "joint stiffness", kPoundForce * kInch},
      {"N m/rad", "joint stiffness", 1.0},
      {"N m/deg", "joint stiffness", 1.0 / kDeg},
      {"in lb s/rad", "joint damping", kPoundForce * kInch},
      {"lb in s/rad", "joint damping", kPoundForce * kInch},
      {"N m s/rad", "joint damping", 1.0},
      {"s", "time", 1.0},
      {"ms", "time", 1e-3},
      {"min", "time", 60.0},
      {"g", "acceleration", kReportG},
      {"ft/s^2", "acceleration", kFoot},
      {"in/s^2", "acceleration", kInch},
      {"m/s^2", "acceleration", 1.0},
  };
  return units;
}

const Unit* find_unit(const std::string& symbol) {
  for (const Unit& u : unit_table())
    if (symbol == u.symbol) return &u;
  return nullptr;
}

std::string si_unit_for(const std::string& deck_unit) {
  const Unit* u = find_unit(deck_unit);
  if (!u) return deck_unit;
  const std::string q = u->quantity;
  if (q == "angle" || q == "angular velocity" || q == "angular acceleration") return deck_unit;
  for (const Unit& s : unit_table())
    if (q == s.quantity && s.to_si == 1.0) return s.symbol;
  return deck_unit;
}

std::string units_of_quantity(const std::string& quantity) {
  std::string out;
  for (const Unit& u : unit_table())
    if (quantity == u.quantity) out += (out.empty() ? "" : ", ") + std::string(u.symbol);
  return out;
}

std::optional<ValueWithUnit> parse_value_with_unit(const std::string& text, std::string& problem) {
  std::size_t i = text.find_first_not_of(' ');
  if (i == std::string::npos) {
    problem = "an empty value";
    return std::nullopt;
  }
  const char* begin = text.data() + i;
  if (*begin == '+') ++begin;
  double v = 0.0;
  auto [end, ec] = std::from_chars(begin, text.data() + text.size(), v);
  if (ec != std::errc() || !std::isfinite(v)) {
    problem = "\"" + text + "\" does not start with a number";
    return std::nullopt;
  }
  ValueWithUnit r;
  r.value = v;
  std::string rest(end, text.data() + text.size());
  const auto a = rest.find_first_not_of(' '), b = rest.find_last_not_of(' ');
  r.unit = a == std::string::npos ? "" : rest.substr(a, b - a + 1);
  if (!r.unit.empty() && rest[0] != ' ') {
    problem = "\"" + text + "\": put a blank between the number and its unit";
    return std::nullopt;
  }
  return r;
}

double convert_unit(double v, const Unit& from, const Unit& to) {
  if (from.to_si == to.to_si) return v;
  return v * from.to_si / to.to_si;
}

}  // namespace hsri3d
