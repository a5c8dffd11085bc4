#pragma once
// The columns of the report's printed tables (Tables 10-15 page 1) as functions of a print
// point: the quantity in printed units (inches, degrees, pounds, seconds; linear accelerations
// in g = 386.4 in/s^2) and the number format it is printed in. The printed pages
// (printed_output) and the regression comparison against data/reference/a045/*.csv both
// use these definitions, so a page and a comparison can never disagree on a unit or a digit.
//
// One ReferenceTable per CSV of the reference folder, with the CSV's column names in its
// order (the first column is the time).

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "hsri3d/output/number_format.h"
#include "hsri3d/simulation/time_history.h"

namespace hsri3d {

struct Column {
  std::string name;                                // CSV header name
  std::function<double(const PrintPoint&)> value;  // printed units, unrounded
  NumberFormat format;                             // as printed
  std::string unit;                                // of the printed value: "in", "deg/s", "g", ...

  std::string printed(const PrintPoint& p, ExponentSign sign = ExponentSign::Report) const {
    return format.format(value(p), sign);
  }
  // The value as printed and the unit of its last printed digit.
  PrintedValue printed_value(const PrintPoint& p) const {
    const double v = value(p);
    return {format.rounded(v), format.last_digit_unit(v)};
  }
};

struct ReferenceTable {
  std::string name;  // CSV file name without ".csv"
  std::vector<Column> columns;
};

// The time column: F.4 ("0.0", "0.0050").
Column time_column();

// Table 10 page 1 / Table 11 page 1: x, y, z displacement (F.2), velocity (F.2), acceleration in
// g (E.4). Vehicle: inertial. Segment: displacement relative to the vehicle system
// (SegmentKinematics::position_v), velocity and acceleration inertial.
std::vector<Column> vehicle_linear_columns();
std::vector<Column> segment_linear_columns(Segment s);
// Page 2: yaw, pitch, roll in degrees (F.2), rates deg/s (F.2), accelerations deg/s^2 (E.4).
std::vector<Column> vehicle_angular_columns();
std::vector<Column> segment_angular_columns(Segment s);
// Table 12: the four belt loads and the sums of the shoulder and the seat belts (F.1, lb).
std::vector<Column> belt_load_columns();
// Table 12 page 2: direction angles of each belt, anchor -> attachment, with I, J, K (F.1, deg).
std::vector<Column> belt_angle_columns();
// Table 13: elastic then stop moments, neck then hip, yaw pitch roll (F.1, in lb).
std::vector<Column> joint_moment_columns();
// Table 13 page 2: relative Euler angles of head and legs (F.1, deg), hip in the vehicle
// system (F.2, in).
std::vector<Column> relative_angle_columns();
// Table 14, one interaction: force rounded to the pound (F.0), deflection value (F.2) and rate
// (F.0), impact X and Y (F.1); zeros at a print point where the interaction produces no force.
// Names are prefix + "_force", "_defl", "_rate", "_x", "_y".
std::vector<Column> interaction_columns(int ellipsoid, int contact, const std::string& prefix);
// Table 15 page 1: translational, rotational, total kinetic energy of torso, head, legs, all
// (F.0, in lb).
std::vector<Column> kinetic_energy_columns();

// The interaction state of (ellipsoid, contact) at a print point if it produces force there.
const InteractionState* producing_interaction(const PrintPoint& p, int ellipsoid, int contact);

// The ten tables of the reference folder: vehicle_linear, vehicle_angular, torso_linear,
// torso_angular, belt_loads, belt_angles, joint_torques, relative_angles, contacts (hip (2) at
// seat cushion (2), knee (3) at seat cushion (2), knee (3) at left pan edge (3), right side (5)
// at seat cushion (2), without the columns the scan lost), kinetic_energy.
const std::vector<ReferenceTable>& reference_tables();
const ReferenceTable* find_reference_table(std::string_view name);

// The print point of a run at `time` (within a tenth of the smallest printed time digit,
// 0.00005 s), or nullptr.
const PrintPoint* point_at(const RunResult& run, double time);

// One row of a table computed from a run: every column's value as printed.
std::vector<PrintedValue> computed_row(const ReferenceTable& table, const PrintPoint& p);

}  // namespace hsri3d
