#pragma once
// The one table of units a scenario may write beside its values (docs/scenario.md). Each unit
// belongs to a quantity and has its factor to the quantity's SI unit. The report's
// inch-pound-second units and SI units are both accepted; values are converted to the unit of
// their card field (deck/fields.h) when read, and written in the report's units or in SI.
//
// The report's g is 386.4 in/s^2 (ESG), so 1 g = 9.81456 m/s^2 here, not the standard
// 9.80665 m/s^2: a pulse given in m/s^2 becomes the same in/s^2 as the report's g-units would.

#include <optional>
#include <string>
#include <vector>

namespace hsri3d {

struct Unit {
  const char* symbol;    // as written in a scenario: "in", "lb s^2/in", "kN/m"
  const char* quantity;  // "length", "mass", ...
  double to_si;          // value in the quantity's SI unit = value * to_si
};

// Every unit, the report's first within each quantity.
const std::vector<Unit>& unit_table();

const Unit* find_unit(const std::string& symbol);

// The unit an SI scenario writes for a value whose card unit is `deck_unit` (angles stay in
// degrees, which SI accepts; dimensionless values stay without a unit).
std::string si_unit_for(const std::string& deck_unit);

// The symbols of the units of one quantity ("in, m, mm, cm, ft").
std::string units_of_quantity(const std::string& quantity);

// A value with its unit, "19.4 in": nullopt with `problem` set when the text is no such value.
struct ValueWithUnit {
  double value = 0.0;
  std::string unit;  // "" when none was written
};
std::optional<ValueWithUnit> parse_value_with_unit(const std::string& text, std::string& problem);

// Converts `v` written in `from` to `to` (same quantity); exact when the units are equal.
double convert_unit(double v, const Unit& from, const Unit& to);

}  // namespace hsri3d
