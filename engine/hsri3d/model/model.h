#pragma once
// The Model: everything a data deck says, validated and in internal units, never written during
// a run (MuJoCo's mjModel, Pinocchio's Model). Built by deck/compiler from card records.
//
// Internal units: inches, pounds, seconds, RADIANS. Decks and printed pages use degrees; the
// compiler converts on the way in, the printers on the way out. Linear vehicle accelerations are
// stored in in/s^2 (the N card gives g-units, 1 g = 386.4 in/s^2, report ESG).
//
// Frames (report 2.3): inertial e (I forward, J right, K down); torso e1, head e2, legs e3,
// vehicle e4. A vector "_v" is in vehicle components, "_b" in the segment's own components,
// otherwise inertial.
//
// Every struct compares member by member (operator==): two ways of building a Model, a deck and
// its scenario or a study's run from its text and from the base's cards, are tested equal.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hsri3d {

using Vec3 = Eigen::Vector3d;

inline constexpr double kStandardGravity = 386.4;  // in/s^2 (report: ESG = 386.4)
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegree = kPi / 180.0;

// Report limits (4.1, Table 7).
inline constexpr int kMaxEllipsoids = 10;
inline constexpr int kMaxContacts = 25;
inline constexpr int kMaxContactTimePoints = 300;  // all contacts together
inline constexpr int kMaxTablePoints = 100;        // per acceleration table
inline constexpr int kMaxReportedInteractions = 40;
// S card field 3: halvings of the maximum time step; the integrator's time grid has 20 levels
// (integration TimeGrid::kFinestLevel, asserted equal in tests/regression/report_limits_test).
inline constexpr int kMaxSubdivisions = 20;
inline constexpr int kBeltSegments = 4;

// Where a value came from: file, line and columns of its card (1-based columns).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column_begin = 0;
  int column_end = 0;
  bool operator==(const SourceLocation&) const = default;
};

enum class Segment : int { Torso = 0, Head = 1, Legs = 2 };
inline constexpr int kSegments = 3;
inline const char* segment_name(Segment s) {
  switch (s) {
    case Segment::Torso:
      return "TORSO";
    case Segment::Head:
      return "HEAD";
    case Segment::Legs:
      return "LEGS";
  }
  return "?";
}

// A card: body segment mass properties and joint distances (Table 7, Fig. 4).
struct SegmentProperties {
  double mass = 0.0;                     // lb s^2/in
  Vec3 inertia = Vec3::Zero();           // about i_n, j_n, k_n, lb in s^2
  bool inertia_from_dimensions = false;  // A field 1 negative: fields 3-5 were body dimensions
  Vec3 dimensions = Vec3::Zero();        // thickness t, length h, width w (in) when so given
  double lower_joint = 0.0;  // A field 6: torso rho3 (to hip), head rho2 (to neck), legs rho5
  double upper_joint = 0.0;  // A field 7: torso rho1 (to neck), head (to top), legs rho4 (to hip)
  bool operator==(const SegmentProperties&) const = default;
};

// B card: contact ellipsoid fixed in a segment, axes parallel to the segment's (Fig. 9).
struct Ellipsoid {
  bool present = false;
  int number = 0;  // 1..10
  std::string name;
  Segment segment = Segment::Torso;
  Vec3 center_b = Vec3::Zero();  // x_em, y_em, z_em
  Vec3 semiaxes = Vec3::Zero();  // a_m, b_m, c_m
  SourceLocation where;
  bool operator==(const Ellipsoid&) const = default;
};

// The load-deflection law of 2.4 (2.4.11)-(2.4.12) for one feature.
struct LoadDeflectionLaw {
  double k1 = 0.0, k2 = 0.0, k3 = 0.0;  // lb/in, lb/in^2, lb/in^3 (lb/rad... for angles)
  double damping = 0.0;                 // lb s/in
  double fmax = 0.0;                    // saturation force; 0 = none (infinite)
  double unloading_slope = 0.0;         // D, lb/in
  double damping_full_on = 1.0;         // delta_0: one inch (0.1 rad for angles)
  bool saturates() const { return fmax > 0.0; }
  bool operator==(const LoadDeflectionLaw&) const = default;
};

// One time point of a contact surface's three corners, vehicle components (J special cards).
// corners[0] is Point 1 (the middle one of three consecutive corners), corners[1] Point 2,
// corners[2] Point 3; surface coordinates X along 1->2, Y along 1->3.
struct CornerKeyframe {
  double time = 0.0;
  std::array<Vec3, 3> corners_v{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  bool operator==(const CornerKeyframe&) const = default;
};

// J card: a parallelogram contact surface attached to the vehicle (2.5).
struct ContactSurface {
  bool present = false;
  int number = 0;  // 1..25
  std::string name;
  bool origin_in_front = false;  // J field 3 > 0: the origin lies in front of this surface
  LoadDeflectionLaw law;
  double penetration_limit = 0.0;         // in
  double edge_constant = 0.5;             // lambda, 0 < lambda <= 0.5
  std::vector<CornerKeyframe> keyframes;  // ascending time, first at t = 0
  SourceLocation where;
  bool operator==(const ContactSurface&) const = default;
};

// L and M cards: one belt segment (2.6). Index 0 left shoulder, 1 right shoulder,
// 2 left lap, 3 right lap (Table 1).
struct BeltSegment {
  bool defined = false;              // an L card was read
  bool used = false;                 // defined and M field 7 = 0
  Vec3 anchor_v = Vec3::Zero();      // lambda, mu, nu (vehicle)
  Vec3 attachment_b = Vec3::Zero();  // r, s, t (torso)
  LoadDeflectionLaw law;
  double slack = 0.0;      // Delta_n; negative preloads
  double tolerance = 0.0;  // M field 8, lb (injury)
  SourceLocation where;
  bool operator==(const BeltSegment&) const = default;
};
inline const char* belt_name(int i) {
  static const char* names[] = {"LEFT SHOULDER", "RIGHT SHOULDER", "LEFT SEAT BELT",
                                "RIGHT SEAT BELT"};
  return (i >= 0 && i < 4) ? names[i] : "?";
}

// C and D cards: neck (0) or hip (1) joint (2.7). Angles in radians, constants in in lb/rad.
struct JointProperties {
  Vec3 elastic = Vec3::Zero();                               // yaw, pitch, roll spring constants
  double yaw_stop_k = 0.0, yaw_stop_angle = 0.0;             // symmetric: |dpsi| > angle
  double roll_stop_k = 0.0, roll_stop_angle = 0.0;           // symmetric: |dphi| > angle
  double pitch_upper_stop_k = 0.0, pitch_upper_angle = 0.0;  // dtheta > upper angle
  double pitch_lower_stop_k = 0.0, pitch_lower_angle = 0.0;  // dtheta < -lower angle (D field 6)
  Vec3 damping = Vec3::Zero();  // yaw (C8), pitch (D7), roll (D8), in lb s/rad
  bool operator==(const JointProperties&) const = default;
};
inline const char* joint_name(int j) { return j == 0 ? "NECK" : "HIP"; }

// E-I cards: initial conditions as given (relative to the vehicle when T field 5 != 0).
// Angles and rates in radians, rad/s.
struct InitialConditions {
  Vec3 torso_position = Vec3::Zero();
  Vec3 torso_velocity = Vec3::Zero();
  // [segment][yaw, pitch, roll]
  std::array<Vec3, kSegments> angles{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  std::array<Vec3, kSegments> rates{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  Vec3 vehicle_position = Vec3::Zero();
  Vec3 vehicle_velocity = Vec3::Zero();
  Vec3 vehicle_angles = Vec3::Zero();  // yaw, pitch, roll
  Vec3 vehicle_rates = Vec3::Zero();
  bool operator==(const InitialConditions&) const = default;
};

// N cards: one vehicle acceleration table, piecewise linear. Values as the deck gives them
// (g-units for tables 1-3, deg/s^2 for 4-6); ModelVehicle scales them.
struct AccelerationTable {
  std::vector<std::pair<double, double>> points;  // (time, value), ascending time
  bool operator==(const AccelerationTable&) const = default;
};

// P cards: a hexadecimal debug control word taking effect after its time (4.3).
struct DebugWord {
  double time = 0.0;
  std::uint32_t word = 0;
  // Level of switch s (1..16): two bits from the left.
  int level(int s) const { return static_cast<int>((word >> (2 * (16 - s))) & 3u); }
  bool operator==(const DebugWord&) const = default;
};

// R and S cards (4.4).
struct IntegrationControls {
  double dt_max = 0.0005;
  double dt_print = 0.005;
  int starter = 1;                   // R3: 0 Euler/trapezoid/Simpson, 1 Ralston RK, 2 classical RK
  int predictor_corrector = 1;       // R4: 0 Adams-Moulton, 1 Milne-Hamming
  double accel_min_magnitude = 0.0;  // R5
  int recording = 0;                 // R6: 0 none, 1 movie, 2 summary, 3 both
  double velocity_change_limit = 0.0;       // R7, Delta V_lim (4.4.10); 0 skips the test
  double extrapolation_change_limit = 0.0;  // R8, Delta zdd_lim (4.4.9); 0 skips the test
  double velocity_convergence = 0.005;      // S1, epsilon_v (4.4.5)
  double time_epsilon = 1e-6;               // S2 as given
  int max_subdivisions = 10;                // S3, N_max
  double execution_time_limit_min = 0.0;    // S4, minutes; 0 = none
  std::array<double, 12> weights{};         // S special card, normalized to sum 1
  bool operator==(const IntegrationControls&) const = default;
};

// T card.
struct RunSwitches {
  double t_max = 0.0;
  double gravity = kStandardGravity;  // in/s^2 (deck: ft/s^2, negative means 32.2)
  bool list_input = true;             // T3 == 0
  int summary_inhibition = 0;         // T4: 0..3
  bool initial_relative = false;      // T5 != 0
  bool energy = false;                // T6 != 0
  bool operator==(const RunSwitches&) const = default;
};

// K card.
struct Designations {
  int seat_back = 0;     // contact number, 0 none
  int seat_cushion = 0;  // contact number
  int chest = 0;         // ellipsoid number
  int knee = 0;          // ellipsoid number
  std::vector<int> forward_contacts;
  bool operator==(const Designations&) const = default;
};

// X card (both forms) with the report's defaults.
// The X card's default angular limits of the neck and hip (Table 7), degrees:
// [joint neck=0/hip=1][yaw, pitch, roll], for a stiff and a flexible torso (X form 1, field 8).
// The one place these numbers live (deck compiler, injury data and the Model's defaults use them).
using JointAngleLimits = std::array<std::array<double, 3>, 2>;
inline constexpr JointAngleLimits kStiffTorsoAngleLower{{{-70, -60, -40}, {-30, -90, 0}}};
inline constexpr JointAngleLimits kStiffTorsoAngleUpper{{{70, 60, 40}, {30, 30, 0}}};
inline constexpr JointAngleLimits kFlexibleTorsoAngleLower{{{-87, -100, -57}, {-47, -120, -17}}};
inline constexpr JointAngleLimits kFlexibleTorsoAngleUpper{{{87, 90, 57}, {47, 50, 17}}};

struct InjuryTolerances {
  double severity_index = 1000.0;
  double pitch_concussion = 2000.0;  // rad/s^2
  double head_side_accel = 46.0;     // g
  double chest_force = 1800.0;       // lb
  double knee_force = 1500.0;        // lb
  double chest_ap_accel = 45.0;      // g
  double chest_si_accel = 25.0;      // g
  bool flexible_torso = false;       // X form 1, field 8
  // [joint neck=0/hip=1][yaw, pitch, roll] lower and upper limits, degrees
  std::array<std::array<double, 3>, 2> angle_lower = kStiffTorsoAngleLower;
  std::array<std::array<double, 3>, 2> angle_upper = kStiffTorsoAngleUpper;
  bool angles_given = false;
  bool operator==(const InjuryTolerances&) const = default;
};

// W card: ellipsoid-contact inhibition.
struct Inhibition {
  int ellipsoid = 0;
  int contact = 0;
  int mode = 0;  // <0 no interaction, >0 interaction without printing
  bool operator==(const Inhibition&) const = default;
};

// Y card.
struct EventProbabilities {
  bool given = false;
  std::array<double, 3> p{0.0, 0.0, 0.0};
  std::array<std::string, 3> names;
  bool operator==(const EventProbabilities&) const = default;
};

struct Model {
  std::string title;    // V card
  std::string source;   // deck file
  int deck_number = 1;  // position of this deck in its file (several decks, each ended by Z)
  // The scenario (YAML, docs/scenario.md) of the whole file this deck belongs to, its run
  // `deck_number`: what the results carry so that they can be run again. "" when unknown.
  std::string scenario;

  std::array<SegmentProperties, kSegments> segments;
  std::array<Ellipsoid, kMaxEllipsoids> ellipsoids;   // index = number - 1
  std::array<ContactSurface, kMaxContacts> contacts;  // index = number - 1
  std::array<BeltSegment, kBeltSegments> belts;
  std::array<JointProperties, 2> joints;

  InitialConditions initial_given;  // as on the cards
  InitialConditions initial;        // inertial (converted when switches.initial_relative)

  std::array<AccelerationTable, 6> acceleration_tables;
  std::array<double, 6> profile_modifiers{1, 1, 1, 1, 1, 1};  // U card
  std::vector<DebugWord> debug_words;                         // P cards (table 7)

  IntegrationControls controls;
  RunSwitches switches;
  Designations designations;
  InjuryTolerances tolerances;
  std::vector<Inhibition> inhibitions;
  EventProbabilities probabilities;

  // Derived: the printed "TIME EPSILON" (NOTES.md: dt_max / (10 * 2^N_max)).
  double effective_time_epsilon() const;

  const Ellipsoid* ellipsoid(int number) const {
    return (number >= 1 && number <= kMaxEllipsoids && ellipsoids[number - 1].present)
               ? &ellipsoids[number - 1]
               : nullptr;
  }
  const ContactSurface* contact(int number) const {
    return (number >= 1 && number <= kMaxContacts && contacts[number - 1].present)
               ? &contacts[number - 1]
               : nullptr;
  }
  // W-card mode for a pair (0 when none).
  int inhibition(int ellipsoid, int contact) const {
    for (const auto& w : inhibitions)
      if (w.ellipsoid == ellipsoid && w.contact == contact) return w.mode;
    return 0;
  }
  bool operator==(const Model&) const = default;
};

inline double Model::effective_time_epsilon() const {
  double e = controls.dt_max / 10.0;
  for (int i = 0; i < controls.max_subdivisions; ++i) e /= 2.0;
  return e;
}

}  // namespace hsri3d
