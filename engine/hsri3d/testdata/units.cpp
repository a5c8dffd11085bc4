#include "hsri3d/testdata/units.h"

#include <array>

namespace hsri3d::testdata {

namespace {

struct Known {
  const char* name;
  const char* si;
  double factor;
};

// In the order known_units() lists them.
const std::array<Known, 32> kUnits = {{
    {"m/(s*s)", "m/(s*s)", 1.0},
    {"m/s^2", "m/(s*s)", 1.0},
    {"m/s2", "m/(s*s)", 1.0},
    {"m/s**2", "m/(s*s)", 1.0},
    {"g", "m/(s*s)", kStandardGravitySI},
    {"G", "m/(s*s)", kStandardGravitySI},
    {"N", "N", 1.0},
    {"kN", "N", 1000.0},
    {"lb", "N", kPoundForce},
    {"lbf", "N", kPoundForce},
    {"Nm", "Nm", 1.0},
    {"N*m", "Nm", 1.0},
    {"N.m", "Nm", 1.0},
    {"in-lb", "Nm", kInchPound},
    {"rad", "rad", 1.0},
    {"deg", "rad", kDegree},
    {"rad/s", "rad/s", 1.0},
    {"deg/s", "rad/s", kDegree},
    {"rad/(s*s)", "rad/(s*s)", 1.0},
    {"rad/s^2", "rad/(s*s)", 1.0},
    {"deg/s^2", "rad/(s*s)", kDegree},
    {"m", "m", 1.0},
    {"mm", "m", 0.001},
    {"in", "m", kInch},
    {"m/s", "m/s", 1.0},
    {"in/s", "m/s", kInch},
    {"km/h", "m/s", 1.0 / 3.6},
    {"s", "s", 1.0},
    {"ms", "s", 0.001},
    {"1", "1", 1.0},
    {"J", "J", 1.0},
    {"in/s^2", "m/(s*s)", kInch},
}};

}  // namespace

std::optional<UnitConversion> unit_to_si(std::string_view unit) {
  std::string u;
  for (char ch : unit)
    if (ch != ' ' && ch != '\t' && ch != '\r') u += ch;
  for (const Known& k : kUnits)
    if (u == k.name) return UnitConversion{k.si, k.factor};
  return std::nullopt;
}

std::string known_units() {
  std::string s;
  for (const Known& k : kUnits) s += (s.empty() ? "" : ", ") + std::string(k.name);
  return s;
}

}  // namespace hsri3d::testdata
