#include "hsri3d/output/reference_tables.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace hsri3d {
namespace {

std::string csv_header(const std::string& name) {
  std::ifstream in(std::string(HSRI3D_REFERENCE_DIR) + "/" + name + ".csv");
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();  // the CSVs have CRLF line ends
  return line;
}

TEST(ReferenceTables, OneTableForEachCsvWithItsColumnsInOrder) {
  const auto& tables = reference_tables();
  ASSERT_EQ(tables.size(), 10u);
  for (const auto& t : tables) {
    std::string header;
    for (const auto& c : t.columns) header += (header.empty() ? "" : ",") + c.name;
    EXPECT_EQ(header, csv_header(t.name)) << t.name;
  }
  EXPECT_NE(find_reference_table("contacts"), nullptr);
  EXPECT_EQ(find_reference_table("slips"), nullptr);
}

TEST(ReferenceTables, EveryColumnNamesItsPrintedUnit) {
  auto unit = [](const std::string& table, const std::string& column) {
    for (const auto& c : find_reference_table(table)->columns)
      if (c.name == column) return c.unit;
    return std::string("(no column)");
  };
  for (const auto& t : reference_tables())
    for (const auto& c : t.columns) EXPECT_FALSE(c.unit.empty()) << t.name << " " << c.name;
  EXPECT_EQ(unit("torso_linear", "time"), "s");
  EXPECT_EQ(unit("torso_linear", "x_disp"), "in");
  EXPECT_EQ(unit("torso_linear", "z_vel"), "in/s");
  EXPECT_EQ(unit("vehicle_linear", "x_accel_g"), "g");
  EXPECT_EQ(unit("torso_angular", "pitch"), "deg");
  EXPECT_EQ(unit("torso_angular", "roll_vel"), "deg/s");
  EXPECT_EQ(unit("vehicle_angular", "yaw_accel"), "deg/s^2");
  EXPECT_EQ(unit("belt_loads", "sum_lap"), "lb");
  EXPECT_EQ(unit("belt_angles", "rl_z"), "deg");
  EXPECT_EQ(unit("joint_torques", "st_neck_pitch"), "in lb");
  EXPECT_EQ(unit("relative_angles", "legs_pitch"), "deg");
  EXPECT_EQ(unit("relative_angles", "hip_x"), "in");
  EXPECT_EQ(unit("contacts", "knee_cushion_force"), "lb");
  EXPECT_EQ(unit("contacts", "knee_cushion_defl"), "in");
  EXPECT_EQ(unit("contacts", "knee_cushion_rate"), "in/s");
  EXPECT_EQ(unit("contacts", "hip_cushion_y"), "in");
  EXPECT_EQ(unit("kinetic_energy", "tot_all"), "in lb");
}

PrintPoint point() {
  PrintPoint p;
  p.time = 0.085;
  p.segments[0].acceleration = Vec3(-29.2449, 0.0, 0.0) * kStandardGravity;
  p.segments[0].angle_accelerations = Vec3(0.0, -45880.4 * kDegree, 0.0);
  p.belts[2].force = 1307.54;
  p.belts[3].force = 1287.3;
  p.joints[0].stop_moment = Vec3(0.0, 12251.14, 0.0);
  p.joints[1].relative_angles = Vec3(0.0, -13.04 * kDegree, 0.0);
  InteractionState hip;
  hip.ellipsoid = 2;
  hip.contact = 2;
  hip.force = 835.3;
  hip.deflection = 3.794;
  hip.rate = 9.2;
  hip.impact_x = 12.38;
  hip.impact_y = 21.6;
  hip.producing_force = true;
  InteractionState rside = hip;
  rside.ellipsoid = 5;
  rside.force = 473.0;
  rside.producing_force = false;  // touching, no force: printed as zeros
  p.interactions = {hip, rside};
  p.energy.translational = {244.4, 75.2, 158.1};
  p.energy.rotational = {43.3, 64.0, 9.2};
  return p;
}

double printed(const std::string& table, const std::string& column, const PrintPoint& p,
               double* unit = nullptr) {
  const ReferenceTable* t = find_reference_table(table);
  for (const auto& c : t->columns)
    if (c.name == column) {
      const PrintedValue v = c.printed_value(p);
      if (unit) *unit = v.last_digit_unit;
      return v.value;
    }
  ADD_FAILURE() << table << "." << column;
  return 0.0;
}

TEST(ReferenceTables, ValuesInPrintedUnitsRoundedAsPrinted) {
  const PrintPoint p = point();
  double unit = 0.0;
  EXPECT_DOUBLE_EQ(printed("torso_linear", "time", p, &unit), 0.085);
  EXPECT_DOUBLE_EQ(unit, 1e-4);
  EXPECT_DOUBLE_EQ(printed("torso_linear", "x_accel_g", p, &unit), -29.24);
  EXPECT_NEAR(unit, 0.01, 1e-15);
  EXPECT_DOUBLE_EQ(printed("torso_angular", "pitch_accel", p, &unit), -45880.0);
  EXPECT_NEAR(unit, 10.0, 1e-12);
  EXPECT_DOUBLE_EQ(printed("belt_loads", "left_lap", p, &unit), 1307.5);
  EXPECT_DOUBLE_EQ(unit, 0.1);
  EXPECT_DOUBLE_EQ(printed("belt_loads", "sum_lap", p), 2594.8);
  EXPECT_DOUBLE_EQ(printed("joint_torques", "st_neck_pitch", p), 12251.1);
  EXPECT_DOUBLE_EQ(printed("relative_angles", "legs_pitch", p), -13.0);
  EXPECT_DOUBLE_EQ(printed("kinetic_energy", "tr_all", p, &unit), 478.0);
  EXPECT_DOUBLE_EQ(unit, 1.0);
  EXPECT_DOUBLE_EQ(printed("kinetic_energy", "rot_head", p), 64.0);
  EXPECT_DOUBLE_EQ(printed("kinetic_energy", "tot_torso", p), 288.0);
  EXPECT_DOUBLE_EQ(printed("kinetic_energy", "tot_all", p), 594.0);
}

TEST(ReferenceTables, ContactColumnsMapToTheirInteractions) {
  const PrintPoint p = point();
  EXPECT_DOUBLE_EQ(printed("contacts", "hip_cushion_force", p), 835.0);
  EXPECT_DOUBLE_EQ(printed("contacts", "hip_cushion_defl", p), 3.79);
  EXPECT_DOUBLE_EQ(printed("contacts", "hip_cushion_x", p), 12.4);
  EXPECT_DOUBLE_EQ(printed("contacts", "hip_cushion_y", p), 21.6);
  // Right side at the cushion touches without force: zeros, as Table 14 prints.
  EXPECT_DOUBLE_EQ(printed("contacts", "rside_cushion_force", p), 0.0);
  EXPECT_DOUBLE_EQ(printed("contacts", "rside_cushion_rate", p), 0.0);
  // Knee at the cushion (3, 2) is absent: zeros.
  EXPECT_DOUBLE_EQ(printed("contacts", "knee_cushion_force", p), 0.0);
}

TEST(ReferenceTables, ComputedRowFollowsTheColumns) {
  const PrintPoint p = point();
  const ReferenceTable& t = *find_reference_table("belt_loads");
  const auto row = computed_row(t, p);
  ASSERT_EQ(row.size(), t.columns.size());
  const double expected[7] = {0.085, 0.0, 0.0, 1307.5, 1287.3, 0.0, 2594.8};
  for (int i = 0; i < 7; ++i) EXPECT_DOUBLE_EQ(row[i].value, expected[i]) << i;
}

TEST(ReferenceTables, PointAtAPrintTime) {
  RunResult run;
  for (int i = 0; i < 3; ++i) {
    PrintPoint p;
    p.time = 0.005 * i;
    run.points.push_back(p);
  }
  ASSERT_NE(point_at(run, 0.0100), nullptr);
  EXPECT_DOUBLE_EQ(point_at(run, 0.0100)->time, 0.01);
  EXPECT_EQ(point_at(run, 0.0075), nullptr);
  EXPECT_EQ(point_at(run, 0.02), nullptr);
}

}  // namespace
}  // namespace hsri3d
