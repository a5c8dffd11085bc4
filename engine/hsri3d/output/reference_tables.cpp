#include "hsri3d/output/reference_tables.h"

#include <cmath>

namespace hsri3d {

namespace {

constexpr double kToDegrees = 1.0 / kDegree;
const char* const kAxisNames[3] = {"x", "y", "z"};
const char* const kAngleNames[3] = {"yaw", "pitch", "roll"};

const SegmentKinematics& segment(const PrintPoint& p, Segment s) {
  return p.segments[static_cast<int>(s)];
}

}  // namespace

Column time_column() {
  return {"time", [](const PrintPoint& p) { return p.time; }, NumberFormat::fixed(4), "s"};
}

// Tables 10 and 11 page 1 print, for each axis, displacement, velocity and acceleration.
std::vector<Column> vehicle_linear_columns() {
  std::vector<Column> c;
  for (int a = 0; a < 3; ++a) {
    const std::string n = kAxisNames[a];
    c.push_back({n + "_disp", [a](const PrintPoint& p) { return p.vehicle.displacement[a]; },
                 NumberFormat::fixed(2), "in"});
    c.push_back({n + "_vel", [a](const PrintPoint& p) { return p.vehicle.velocity[a]; },
                 NumberFormat::fixed(2), "in/s"});
    c.push_back({n + "_accel_g",
                 [a](const PrintPoint& p) { return p.vehicle.acceleration[a] / kStandardGravity; },
                 NumberFormat::exponent(4), "g"});
  }
  return c;
}

std::vector<Column> segment_linear_columns(Segment s) {
  std::vector<Column> c;
  for (int a = 0; a < 3; ++a) {
    const std::string n = kAxisNames[a];
    c.push_back({n + "_disp", [a, s](const PrintPoint& p) { return segment(p, s).position_v[a]; },
                 NumberFormat::fixed(2), "in"});
    c.push_back({n + "_vel", [a, s](const PrintPoint& p) { return segment(p, s).velocity[a]; },
                 NumberFormat::fixed(2), "in/s"});
    c.push_back(
        {n + "_accel_g",
         [a, s](const PrintPoint& p) { return segment(p, s).acceleration[a] / kStandardGravity; },
         NumberFormat::exponent(4), "g"});
  }
  return c;
}

std::vector<Column> vehicle_angular_columns() {
  std::vector<Column> c;
  for (int a = 0; a < 3; ++a) {
    const std::string n = kAngleNames[a];
    c.push_back({n, [a](const PrintPoint& p) { return p.vehicle.displacement[3 + a] * kToDegrees; },
                 NumberFormat::fixed(2), "deg"});
    c.push_back({n + "_vel",
                 [a](const PrintPoint& p) { return p.vehicle.velocity[3 + a] * kToDegrees; },
                 NumberFormat::fixed(2), "deg/s"});
    c.push_back({n + "_accel",
                 [a](const PrintPoint& p) { return p.vehicle.acceleration[3 + a] * kToDegrees; },
                 NumberFormat::exponent(4), "deg/s^2"});
  }
  return c;
}

std::vector<Column> segment_angular_columns(Segment s) {
  std::vector<Column> c;
  for (int a = 0; a < 3; ++a) {
    const std::string n = kAngleNames[a];
    c.push_back({n, [a, s](const PrintPoint& p) { return segment(p, s).angles[a] * kToDegrees; },
                 NumberFormat::fixed(2), "deg"});
    c.push_back({n + "_vel",
                 [a, s](const PrintPoint& p) { return segment(p, s).angle_rates[a] * kToDegrees; },
                 NumberFormat::fixed(2), "deg/s"});
    c.push_back(
        {n + "_accel",
         [a, s](const PrintPoint& p) { return segment(p, s).angle_accelerations[a] * kToDegrees; },
         NumberFormat::exponent(4), "deg/s^2"});
  }
  return c;
}

std::vector<Column> belt_load_columns() {
  const char* const names[4] = {"left_shoulder", "right_shoulder", "left_lap", "right_lap"};
  std::vector<Column> c;
  for (int b = 0; b < kBeltSegments; ++b)
    c.push_back({names[b], [b](const PrintPoint& p) { return p.belts[b].force; },
                 NumberFormat::fixed(1), "lb"});
  c.push_back({"sum_shoulder",
               [](const PrintPoint& p) { return p.belts[0].force + p.belts[1].force; },
               NumberFormat::fixed(1), "lb"});
  c.push_back({"sum_lap", [](const PrintPoint& p) { return p.belts[2].force + p.belts[3].force; },
               NumberFormat::fixed(1), "lb"});
  return c;
}

std::vector<Column> belt_angle_columns() {
  const char* const prefixes[4] = {"ls", "rs", "ll", "rl"};
  std::vector<Column> c;
  for (int b = 0; b < kBeltSegments; ++b)
    for (int a = 0; a < 3; ++a)
      c.push_back(
          {std::string(prefixes[b]) + "_" + kAxisNames[a],
           [b, a](const PrintPoint& p) { return p.belts[b].direction_angles[a] * kToDegrees; },
           NumberFormat::fixed(1), "deg"});
  return c;
}

std::vector<Column> joint_moment_columns() {
  const char* const joints[2] = {"neck", "hip"};
  std::vector<Column> c;
  for (int kind = 0; kind < 2; ++kind)  // elastic, then stop
    for (int j = 0; j < 2; ++j)
      for (int a = 0; a < 3; ++a)
        c.push_back({std::string(kind == 0 ? "el_" : "st_") + joints[j] + "_" + kAngleNames[a],
                     [kind, j, a](const PrintPoint& p) {
                       return kind == 0 ? p.joints[j].elastic_moment[a]
                                        : p.joints[j].stop_moment[a];
                     },
                     NumberFormat::fixed(1), "in lb"});
  return c;
}

std::vector<Column> relative_angle_columns() {
  const char* const segments[2] = {"head", "legs"};
  std::vector<Column> c;
  for (int j = 0; j < 2; ++j)  // joint 0 (neck) carries the head, joint 1 (hip) the legs
    for (int a = 0; a < 3; ++a)
      c.push_back(
          {std::string(segments[j]) + "_" + kAngleNames[a],
           [j, a](const PrintPoint& p) { return p.joints[j].relative_angles[a] * kToDegrees; },
           NumberFormat::fixed(1), "deg"});
  for (int a = 0; a < 3; ++a)
    c.push_back({std::string("hip_") + kAxisNames[a],
                 [a](const PrintPoint& p) { return p.hip_position_v[a]; }, NumberFormat::fixed(2),
                 "in"});
  return c;
}

const InteractionState* producing_interaction(const PrintPoint& p, int ellipsoid, int contact) {
  for (const auto& i : p.interactions)
    if (i.ellipsoid == ellipsoid && i.contact == contact && i.producing_force) return &i;
  return nullptr;
}

std::vector<Column> interaction_columns(int ellipsoid, int contact, const std::string& prefix) {
  // Table 14 prints zeros where the interaction produces no force.
  auto field = [ellipsoid, contact](double InteractionState::*member) {
    return [ellipsoid, contact, member](const PrintPoint& p) {
      const InteractionState* i = producing_interaction(p, ellipsoid, contact);
      return i ? i->*member : 0.0;
    };
  };
  return {
      {prefix + "_force", field(&InteractionState::force), NumberFormat::fixed(0), "lb"},
      {prefix + "_defl", field(&InteractionState::deflection), NumberFormat::fixed(2), "in"},
      {prefix + "_rate", field(&InteractionState::rate), NumberFormat::fixed(0), "in/s"},
      {prefix + "_x", field(&InteractionState::impact_x), NumberFormat::fixed(1), "in"},
      {prefix + "_y", field(&InteractionState::impact_y), NumberFormat::fixed(1), "in"},
  };
}

std::vector<Column> kinetic_energy_columns() {
  const char* const segments[4] = {"torso", "head", "legs", "all"};
  std::vector<Column> c;
  for (int kind = 0; kind < 3; ++kind) {  // translational, rotational, total
    const char* prefix = kind == 0 ? "tr_" : kind == 1 ? "rot_" : "tot_";
    for (int s = 0; s < 4; ++s)
      c.push_back({std::string(prefix) + segments[s],
                   [kind, s](const PrintPoint& p) {
                     double sum = 0.0;
                     for (int n = 0; n < kSegments; ++n) {
                       if (s < 3 && n != s) continue;  // s == 3: all segments
                       if (kind != 1) sum += p.energy.translational[n];
                       if (kind != 0) sum += p.energy.rotational[n];
                     }
                     return sum;
                   },
                   NumberFormat::fixed(0), "in lb"});
  }
  return c;
}

namespace {

ReferenceTable make_table(std::string name, std::vector<Column> columns) {
  ReferenceTable t{std::move(name), {time_column()}};
  for (auto& c : columns) t.columns.push_back(std::move(c));
  return t;
}

// contacts.csv: the four interactions of Table 14, less the columns the scan lost (NOTES.md:
// no deflection rate for hip at cushion, no impact X/Y for right side at cushion).
std::vector<Column> reference_contact_columns() {
  std::vector<Column> c;
  auto add = [&c](int ellipsoid, int contact, const std::string& prefix, bool rate, bool xy) {
    for (auto& col : interaction_columns(ellipsoid, contact, prefix)) {
      const bool is_rate = col.name == prefix + "_rate";
      const bool is_xy = col.name == prefix + "_x" || col.name == prefix + "_y";
      if ((is_rate && !rate) || (is_xy && !xy)) continue;
      c.push_back(std::move(col));
    }
  };
  add(2, 2, "hip_cushion", false, true);
  add(3, 2, "knee_cushion", true, true);
  add(3, 3, "knee_panedge", true, true);
  add(5, 2, "rside_cushion", true, false);
  return c;
}

}  // namespace

const std::vector<ReferenceTable>& reference_tables() {
  static const std::vector<ReferenceTable> tables = {
      make_table("vehicle_linear", vehicle_linear_columns()),
      make_table("vehicle_angular", vehicle_angular_columns()),
      make_table("torso_linear", segment_linear_columns(Segment::Torso)),
      make_table("torso_angular", segment_angular_columns(Segment::Torso)),
      make_table("belt_loads", belt_load_columns()),
      make_table("belt_angles", belt_angle_columns()),
      make_table("joint_torques", joint_moment_columns()),
      make_table("relative_angles", relative_angle_columns()),
      make_table("contacts", reference_contact_columns()),
      make_table("kinetic_energy", kinetic_energy_columns()),
  };
  return tables;
}

const ReferenceTable* find_reference_table(std::string_view name) {
  for (const auto& t : reference_tables())
    if (t.name == name) return &t;
  return nullptr;
}

const PrintPoint* point_at(const RunResult& run, double time) {
  for (const auto& p : run.points)
    if (std::abs(p.time - time) <= 0.5e-4) return &p;
  return nullptr;
}

std::vector<PrintedValue> computed_row(const ReferenceTable& table, const PrintPoint& p) {
  std::vector<PrintedValue> row;
  row.reserve(table.columns.size());
  for (const auto& c : table.columns) row.push_back(c.printed_value(p));
  return row;
}

}  // namespace hsri3d
