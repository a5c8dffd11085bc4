#include "hsri3d/output/channels.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>

#include "hsri3d/mechanics/rotation.h"

namespace hsri3d::channels {
namespace {

// Table 21 numbers 1-72 follow one rule: axis (X, Y, Z, Yaw, Pitch, Roll) outermost, then
// quantity (Disp, Vel, Accel), then body (Vehicle, Head, Torso, Legs):
//   number = 1 + 12 axis + 4 quantity + body.
// Table 22 confirms it for every entry (e.g. 17 Vehicle Y-Vel, 51 Torso Pitch-Disp).
constexpr const char* kBodies[4] = {"Vehicle", "Head", "Torso", "Legs"};
constexpr const char* kAxes[6] = {"X", "Y", "Z", "Yaw", "Pitch", "Roll"};
constexpr const char* kQuantities[3] = {"Disp", "Vel", "Accel"};
constexpr const char* kQuantityKeys[3] = {"disp", "vel", "accel"};

// Belts in Table 21's order (73-76, 77-99 odd): the Model's belt order.
constexpr const char* kBeltNames[4] = {"L. Shoulder", "R. Shoulder", "Left Seat", "Right Seat"};
constexpr const char* kBeltKeys[4] = {"left_shoulder", "right_shoulder", "left_seat", "right_seat"};
constexpr const char* kJointKeys[2] = {"neck", "hip"};
constexpr const char* kJointNames[2] = {"Neck", "Hip"};
constexpr const char* kAngleKeys[3] = {"yaw", "pitch", "roll"};
constexpr const char* kAngleNames[3] = {"Yaw", "Pitch", "Roll"};

// Kinds of Table 21 entries beyond 72, for channel_value.
enum TableSlot : int {
  kBeltLoad = 1,
  kBeltAngle,
  kJointElastic,
  kJointStop,
  kRelativeAngle,
  kHipPosition,
};

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

Channel table_channel(long number, std::string key, std::string unit, std::string group,
                      std::string name) {
  Channel c;
  c.number = number;
  c.kind = Kind::Table;
  c.key = std::move(key);
  c.unit = std::move(unit);
  c.group = std::move(group);
  c.name = std::move(name);
  return c;
}

std::vector<Channel> build_table() {
  std::vector<Channel> t(kTableVariables);
  for (int axis = 0; axis < 6; ++axis)
    for (int q = 0; q < 3; ++q)
      for (int body = 0; body < 4; ++body) {
        long n = 1 + 12 * axis + 4 * q + body;
        bool angular = axis >= 3;
        static constexpr const char* kLinearUnits[3] = {"in", "in/s", "g"};
        static constexpr const char* kAngularUnits[3] = {"deg", "deg/s", "deg/s^2"};
        t[n - 1] = table_channel(
            n, lower(kBodies[body]) + "_" + lower(kAxes[axis]) + "_" + kQuantityKeys[q],
            angular ? kAngularUnits[q] : kLinearUnits[q], kBodies[body],
            std::string(kAxes[axis]) + "-" + kQuantities[q]);
      }
  // 73-76: belt loads.
  for (int b = 0; b < 4; ++b)
    t[72 + b] = table_channel(73 + b, std::string("belt_load_") + kBeltKeys[b], "lb", "Belt Load",
                              kBeltNames[b]);
  // 77-99 odd: belt direction angles X, Y, Z of each belt; 78-88 even: joint elastic moments,
  // 90-100 even: joint stop moments (neck yaw, pitch, roll, hip yaw, pitch, roll).
  for (int b = 0; b < 4; ++b)
    for (int a = 0; a < 3; ++a) {
      long n = 77 + 2 * (3 * b + a);
      t[n - 1] = table_channel(n, std::string("belt_angle_") + kBeltKeys[b] + "_" + "xyz"[a], "deg",
                               "Belt Angles", std::string(kBeltNames[b]) + "-" + "XYZ"[a]);
    }
  for (int j = 0; j < 2; ++j)
    for (int a = 0; a < 3; ++a) {
      long ne = 78 + 2 * (3 * j + a);
      long ns = 90 + 2 * (3 * j + a);
      std::string what = std::string(kJointNames[j]) + " " + kAngleNames[a];
      t[ne - 1] =
          table_channel(ne, std::string("joint_elastic_") + kJointKeys[j] + "_" + kAngleKeys[a],
                        "in-lb", "Joint Elast.", what);
      t[ns - 1] =
          table_channel(ns, std::string("joint_stop_") + kJointKeys[j] + "_" + kAngleKeys[a],
                        "in-lb", "Joint Stop", what);
    }
  // 101-106: relative Euler angles of head (to torso, at the neck) and legs (at the hip).
  static constexpr const char* kRelBodies[2] = {"head", "legs"};
  static constexpr const char* kRelNames[2] = {"Head", "Legs"};
  for (int j = 0; j < 2; ++j)
    for (int a = 0; a < 3; ++a) {
      long n = 101 + 3 * j + a;
      t[n - 1] =
          table_channel(n, std::string("relative_") + kRelBodies[j] + "_" + kAngleKeys[a], "deg",
                        "Euler Angle", std::string(kRelNames[j]) + " " + kAngleNames[a]);
    }
  // 107-109: hip position relative to the vehicle system.
  for (int a = 0; a < 3; ++a)
    t[106 + a] = table_channel(107 + a, std::string("hip_position_") + "xyz"[a], "in",
                               "Hip Position", std::string(1, "XYZ"[a]));
  return t;
}

Channel extra_channel(long number, Kind kind, std::string key, std::string unit, std::string group,
                      std::string name) {
  Channel c =
      table_channel(number, std::move(key), std::move(unit), std::move(group), std::move(name));
  c.kind = kind;
  return c;
}

std::vector<Channel> build_injury() {
  return {
      extra_channel(201, Kind::Injury, "head_resultant_accel", "g", "Injury",
                    "Head resultant accel"),
      extra_channel(202, Kind::Injury, "head_ap_accel", "g", "Injury", "Head A-P accel (i2)"),
      extra_channel(203, Kind::Injury, "head_lateral_accel", "g", "Injury",
                    "Head lateral accel (j2)"),
      extra_channel(204, Kind::Injury, "head_si_accel", "g", "Injury", "Head S-I accel (k2)"),
      // The report states this tolerance in rad/s^2 (X card, Table 15 page 2): the one channel
      // not in degrees, labelled so.
      extra_channel(205, Kind::Injury, "head_pitch_angular_accel", "rad/s^2", "Injury",
                    "Head pitch angular accel (about j2)"),
      extra_channel(206, Kind::Injury, "chest_resultant_accel", "g", "Injury",
                    "Chest (torso c.g.) resultant accel"),
      extra_channel(207, Kind::Injury, "chest_ap_accel", "g", "Injury", "Chest A-P accel (i1)"),
      extra_channel(208, Kind::Injury, "chest_lateral_accel", "g", "Injury",
                    "Chest lateral accel (j1)"),
      extra_channel(209, Kind::Injury, "chest_si_accel", "g", "Injury", "Chest S-I accel (k1)"),
      extra_channel(210, Kind::Injury, "chest_force", "lb", "Injury",
                    "Contact force on the K-card chest ellipsoid"),
      extra_channel(211, Kind::Injury, "knee_force", "lb", "Injury",
                    "Contact force on the K-card knee ellipsoid"),
      extra_channel(212, Kind::Injury, "shoulder_belt_sum", "lb", "Injury",
                    "Sum of shoulder restraints"),
      extra_channel(213, Kind::Injury, "lap_belt_sum", "lb", "Injury", "Sum of seat belts"),
  };
}

std::vector<Channel> build_energy() {
  std::vector<Channel> e;
  static constexpr const char* kSegKeys[3] = {"torso", "head", "legs"};
  static constexpr const char* kSegNames[3] = {"Torso", "Head", "Legs"};
  for (int kind = 0; kind < 2; ++kind)
    for (int s = 0; s < 3; ++s)
      e.push_back(extra_channel(
          301 + 3 * kind + s, Kind::Energy,
          std::string(kind == 0 ? "kinetic_translational_" : "kinetic_rotational_") + kSegKeys[s],
          "in-lb", "Kinetic Energy",
          std::string(kind == 0 ? "Translational " : "Rotational ") + kSegNames[s]));
  return e;
}

constexpr const char* kContactKeys[5] = {"force", "deflection", "deflection_rate", "impact_x",
                                         "impact_y"};
constexpr const char* kContactNames[5] = {"Force", "Deflection Value", "Deflection Rate",
                                          "X-Impact", "Y-Impact"};
constexpr const char* kContactUnits[5] = {"lb", "in", "in/s", "in", "in"};

const InteractionState* find_interaction(const PrintPoint& p, int contact, int ellipsoid) {
  for (const auto& i : p.interactions)
    if (i.contact == contact && i.ellipsoid == ellipsoid) return &i;
  return nullptr;
}

double ellipsoid_force(const PrintPoint& p, int ellipsoid) {
  if (ellipsoid <= 0) return 0.0;
  double f = 0.0;
  for (const auto& i : p.interactions)
    if (i.ellipsoid == ellipsoid) f += i.force;
  return f;
}

double table_value(long n, const PrintPoint& p) {
  if (n <= 72) {
    int k = static_cast<int>(n - 1);
    int axis = k / 12, q = (k % 12) / 4, body = k % 4;
    if (body == 0) {
      const auto& v =
          q == 0 ? p.vehicle.displacement : (q == 1 ? p.vehicle.velocity : p.vehicle.acceleration);
      double x = v[axis];
      if (axis >= 3) return x / kDegree;
      return q == 2 ? x / kStandardGravity : x;
    }
    // Table 21 bodies Head, Torso, Legs -> PrintPoint segments (torso 0, head 1, legs 2).
    static constexpr int kSegmentOf[4] = {-1, 1, 0, 2};
    const SegmentKinematics& s = p.segments[kSegmentOf[body]];
    if (axis < 3) {
      // Table 11: displacements relative to the vehicle system, velocities and accelerations
      // inertial.
      if (q == 0) return s.position_v[axis];
      if (q == 1) return s.velocity[axis];
      return s.acceleration[axis] / kStandardGravity;
    }
    const Vec3& a = q == 0 ? s.angles : (q == 1 ? s.angle_rates : s.angle_accelerations);
    return a[axis - 3] / kDegree;
  }
  if (n <= 76) return p.belts[n - 73].force;
  if (n <= 100) {
    long k = n - 77;
    if (k % 2 == 0) {
      long i = k / 2;  // belt-major, X Y Z
      return p.belts[i / 3].direction_angles[i % 3] / kDegree;
    }
    long i = (n - 78) / 2;  // 0..11: elastic neck y p r, hip y p r, then stop ...
    if (i < 6) return p.joints[i / 3].elastic_moment[i % 3];
    i -= 6;
    return p.joints[i / 3].stop_moment[i % 3];
  }
  if (n <= 106) {
    long i = n - 101;
    return p.joints[i / 3].relative_angles[i % 3] / kDegree;
  }
  return p.hip_position_v[n - 107];
}

double injury_value(long n, const PrintPoint& p, const Model& m) {
  const SegmentKinematics& head = p.segments[static_cast<int>(Segment::Head)];
  const SegmentKinematics& torso = p.segments[static_cast<int>(Segment::Torso)];
  switch (n) {
    case 201:
      return head.acceleration.norm() / kStandardGravity;
    case 202:
    case 203:
    case 204:
      // Kinematic acceleration of the head c.g. in head components (i2 A-P, j2 lateral, k2 S-I).
      return (euler_matrix(head.angles) * head.acceleration)[n - 202] / kStandardGravity;
    case 205:
      return head.angular_acceleration_b[1];
    case 206:
      return torso.acceleration.norm() / kStandardGravity;
    case 207:
    case 208:
    case 209:
      return (euler_matrix(torso.angles) * torso.acceleration)[n - 207] / kStandardGravity;
    case 210:
      return ellipsoid_force(p, m.designations.chest);
    case 211:
      return ellipsoid_force(p, m.designations.knee);
    case 212:
      return p.belts[0].force + p.belts[1].force;
    case 213:
      return p.belts[2].force + p.belts[3].force;
  }
  return 0.0;
}

}  // namespace

std::string Channel::label() const {
  if (kind == Kind::Contact)
    return fmt::format("{} contact {} ellipsoid {} {} [{}]", number, contact, ellipsoid, name,
                       unit);
  return fmt::format("{} {} {} [{}]", number, group, name, unit);
}

const std::vector<Channel>& table_channels() {
  static const std::vector<Channel> t = build_table();
  return t;
}
const std::vector<Channel>& injury_channels() {
  static const std::vector<Channel> t = build_injury();
  return t;
}
const std::vector<Channel>& energy_channels() {
  static const std::vector<Channel> t = build_energy();
  return t;
}

Channel contact_channel(int contact, int ellipsoid, ContactQuantity q) {
  int qi = static_cast<int>(q) - 1;
  Channel c;
  c.number = contact_code(contact, ellipsoid, q);
  c.kind = Kind::Contact;
  c.key = fmt::format("contact_{}_ellipsoid_{}_{}", contact, ellipsoid, kContactKeys[qi]);
  c.unit = kContactUnits[qi];
  c.group = "Contact";
  c.name = kContactNames[qi];
  c.contact = contact;
  c.ellipsoid = ellipsoid;
  c.quantity = q;
  return c;
}

std::string why_not_a_channel(long n) {
  if (n >= 1 && n <= kTableVariables) return "";
  if (n >= 201 && n < 201 + static_cast<long>(injury_channels().size())) return "";
  if (n >= 301 && n < 301 + static_cast<long>(energy_channels().size())) return "";
  if (n >= kFirstContactCode && n <= kLastContactCode) {
    long cc = (n / 1000) % 100, ee = (n / 10) % 100, q = n % 10;
    if (cc < 1 || cc > kMaxContacts)
      return fmt::format(
          "contact code {} has contact number {:02}: digits 2-3 must name one contact (01-{}); "
          "zero is not allowed in a code",
          n, cc, kMaxContacts);
    if (ee < 1 || ee > kMaxEllipsoids)
      return fmt::format(
          "contact code {} has ellipsoid number {:02}: digits 4-5 must name one ellipsoid "
          "(01-{}); zero is not allowed in a code",
          n, ee, kMaxEllipsoids);
    if (q < 1 || q > 5)
      return fmt::format(
          "contact code {} has quantity digit {}: digit 6 must be 1 force, 2 deflection value, "
          "3 deflection rate, 4 impact X or 5 impact Y",
          n, q);
    return "";
  }
  return fmt::format(
      "{} is not a variable number: use 1-{} (report Tables 21-22), a contact code 1CCEEQ "
      "(e.g. 105043), injury channels 201-{} or kinetic energies 301-{}",
      n, kTableVariables, 200 + injury_channels().size(), 300 + energy_channels().size());
}

std::optional<Channel> find_channel(long n) {
  if (!why_not_a_channel(n).empty()) return std::nullopt;
  if (n <= kTableVariables) return table_channels()[n - 1];
  if (n < 300) return injury_channels()[n - 201];
  if (n < kFirstContactCode) return energy_channels()[n - 301];
  return contact_channel(static_cast<int>((n / 1000) % 100), static_cast<int>((n / 10) % 100),
                         static_cast<ContactQuantity>(n % 10));
}

std::optional<Channel> find_channel(std::string_view key) {
  // Accept "key" or "key [unit]".
  auto bracket = key.find(" [");
  if (bracket != std::string_view::npos) key = key.substr(0, bracket);
  for (const auto* list : {&table_channels(), &injury_channels(), &energy_channels()})
    for (const auto& c : *list)
      if (c.key == key) return c;
  // contact_<c>_ellipsoid_<e>_<quantity>
  int contact = 0, ellipsoid = 0, used = 0;
  std::string k(key);
  if (std::sscanf(k.c_str(), "contact_%d_ellipsoid_%d_%n", &contact, &ellipsoid, &used) == 2 &&
      used > 0 && contact >= 1 && contact <= kMaxContacts && ellipsoid >= 1 &&
      ellipsoid <= kMaxEllipsoids) {
    std::string rest = k.substr(static_cast<size_t>(used));
    for (int q = 0; q < 5; ++q)
      if (rest == kContactKeys[q]) {
        Channel c = contact_channel(contact, ellipsoid, static_cast<ContactQuantity>(q + 1));
        if (c.key == k) return c;  // rejects forms such as contact_05_...
      }
  }
  return std::nullopt;
}

double channel_value(const Channel& c, const PrintPoint& p, const Model& m) {
  switch (c.kind) {
    case Kind::Table:
      return table_value(c.number, p);
    case Kind::Injury:
      return injury_value(c.number, p, m);
    case Kind::Energy: {
      long i = c.number - 301;
      return i < 3 ? p.energy.translational[i] : p.energy.rotational[i - 3];
    }
    case Kind::Contact: {
      const InteractionState* s = find_interaction(p, c.contact, c.ellipsoid);
      if (!s) return 0.0;
      switch (c.quantity) {
        case ContactQuantity::Force:
          return s->force;
        case ContactQuantity::Deflection:
          return s->deflection;
        case ContactQuantity::Rate:
          return s->rate;
        case ContactQuantity::ImpactX:
          return s->impact_x;
        case ContactQuantity::ImpactY:
          return s->impact_y;
      }
    }
  }
  return 0.0;
}

std::vector<std::pair<int, int>> run_interactions(const std::vector<PrintPoint>& points) {
  std::vector<std::pair<int, int>> order;
  std::set<std::pair<int, int>> seen;
  for (const auto& p : points)
    for (const auto& i : p.interactions) {
      // A pair outside the report's limits has no contact code (1CCEEQ); none is recorded.
      if (i.contact < 1 || i.contact > kMaxContacts || i.ellipsoid < 1 ||
          i.ellipsoid > kMaxEllipsoids)
        continue;
      if (seen.insert({i.contact, i.ellipsoid}).second) order.push_back({i.contact, i.ellipsoid});
    }
  return order;
}

std::vector<Channel> fixed_channels(const Model& model) {
  std::vector<Channel> cols = table_channels();
  cols.insert(cols.end(), injury_channels().begin(), injury_channels().end());
  if (model.switches.energy)
    cols.insert(cols.end(), energy_channels().begin(), energy_channels().end());
  return cols;
}

std::vector<Channel> run_channels(const RunResult& run) {
  std::vector<Channel> cols = fixed_channels(run.model);
  for (auto [contact, ellipsoid] : run_interactions(run.points))
    for (int q = 1; q <= 5; ++q)
      cols.push_back(contact_channel(contact, ellipsoid, static_cast<ContactQuantity>(q)));
  return cols;
}

}  // namespace hsri3d::channels
