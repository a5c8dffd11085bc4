#pragma once
// What a run records: one PrintPoint per print step (the quantities of the report's printed
// pages, Tables 10-15, and of TALK3's Tables 21-22), and one StepSample per established
// integration step (the channels that injury criteria need at a finer step than the print step).
//
// Units are internal: inches, pounds, seconds, radians. Linear accelerations in in/s^2 (the
// printers divide by 386.4 for g-units), angles in radians (printers convert to degrees).

#include <array>
#include <string>
#include <vector>

#include "hsri3d/integration/statistics.h"
#include "hsri3d/mechanics/outcomes.h"
#include "hsri3d/model/model.h"

namespace hsri3d {

// Six-axis kinematics of the vehicle: x, y, z, yaw, pitch, roll (inertial).
struct SixAxis {
  std::array<double, 6> displacement{};  // in, rad
  std::array<double, 6> velocity{};      // in/s, rad/s
  std::array<double, 6> acceleration{};  // in/s^2, rad/s^2
};

// One body segment at a print time.
struct SegmentKinematics {
  Vec3 position_v = Vec3::Zero();    // c.g. relative to the vehicle system, vehicle components
  Vec3 position = Vec3::Zero();      // c.g. inertial
  Vec3 velocity = Vec3::Zero();      // inertial
  Vec3 acceleration = Vec3::Zero();  // inertial, in/s^2
  Vec3 angles = Vec3::Zero();        // yaw, pitch, roll (inertial Euler angles)
  Vec3 angle_rates = Vec3::Zero();   // Euler angle rates
  Vec3 angle_accelerations = Vec3::Zero();
  Vec3 angular_velocity_b = Vec3::Zero();      // alpha_1n..alpha_3n (2.3.5), segment components
  Vec3 angular_acceleration_b = Vec3::Zero();  // time derivative of the above
};

struct KineticEnergy {
  std::array<double, 3> translational{};  // torso, head, legs; in lb
  std::array<double, 3> rotational{};
};

struct PrintPoint {
  double time = 0.0;
  SixAxis vehicle;
  std::array<SegmentKinematics, kSegments> segments;  // torso, head, legs
  std::array<BeltState, kBeltSegments> belts;
  std::array<JointState, 2> joints;            // neck, hip
  Vec3 hip_position_v = Vec3::Zero();          // hip relative to the vehicle system
  std::vector<InteractionState> interactions;  // every interaction that touched
  KineticEnergy energy;
};

// Injury channels at every established integration step.
struct StepSample {
  double time = 0.0;
  Vec3 head_acceleration = Vec3::Zero();            // c.g., inertial, in/s^2
  Vec3 head_acceleration_b = Vec3::Zero();          // head components (i2 A-P, j2 lateral, k2 S-I)
  Vec3 chest_acceleration_b = Vec3::Zero();         // torso c.g. in torso components (SPX/SPY)
  Vec3 head_angular_acceleration_b = Vec3::Zero();  // rad/s^2, head components
  // Second derivatives of the head's inertial Euler angles (yaw, pitch, roll), rad/s^2: page 4's
  // HEAD PITCH ACCELERATION is the pitch one (docs/injury.md).
  Vec3 head_angle_accelerations = Vec3::Zero();
  double chest_force = 0.0;                              // force on the K-card chest ellipsoid, lb
  std::array<double, kMaxEllipsoids> ellipsoid_force{};  // total contact force on each, lb
  std::array<double, kBeltSegments> belt_force{};
  std::array<Vec3, 2> relative_angles{Vec3::Zero(), Vec3::Zero()};  // neck, hip
};

// A message of the run in the report's words (Table 19).
struct RunMessage {
  enum class Kind { Warning, Fatal } kind = Kind::Warning;
  double time = 0.0;
  std::string text;
};

// The integrator's counters, as the run reports them (the same type; the older name kept).
using IntegrationStatistics = IntegratorStatistics;

struct RunResult {
  Model model;
  std::vector<PrintPoint> points;
  std::vector<StepSample> steps;
  std::vector<RunMessage> messages;
  bool completed = false;   // reached T_max
  double stop_time = 0.0;   // last established time
  std::string stop_reason;  // empty when completed
  IntegrationStatistics statistics;
};

}  // namespace hsri3d
