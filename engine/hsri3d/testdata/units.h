#pragma once
// Units of test channels: every unit a data set may declare, with its SI unit and the factor to
// it (SI value = factor x value). ISO/TS 13499 writes SI units ("m/(s*s)", "N", "Nm", "rad",
// "rad/s", "rad/(s*s)", "m", "m/s", "s"); the reader also takes the common spellings and the
// report's units (g, lb, in-lb, deg, in, in/s). docs/test-data.md lists them.

#include <optional>
#include <string>
#include <string_view>

namespace hsri3d::testdata {

inline constexpr double kStandardGravitySI = 9.80665;            // m/s^2 per g
inline constexpr double kPoundForce = 4.4482216152605;           // N per lbf
inline constexpr double kInch = 0.0254;                          // m per in
inline constexpr double kInchPound = kPoundForce * kInch;        // Nm per in-lb
inline constexpr double kDegree = 3.14159265358979323846 / 180;  // rad per deg

struct UnitConversion {
  std::string si;       // the ISO-MME spelling of the SI unit, e.g. "m/(s*s)"
  double factor = 1.0;  // SI value = factor * value
};

// The conversion of a declared unit (spaces ignored, case kept: "N" is not "n"), or nothing.
std::optional<UnitConversion> unit_to_si(std::string_view unit);

// The units the reader knows, for messages ("m/(s*s), m/s^2, g, ...").
std::string known_units();

}  // namespace hsri3d::testdata
