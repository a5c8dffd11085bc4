#pragma once
// ACCEL of the report (4.6, Table 23) for its three-segment occupant: given time, generalized
// coordinates and velocities and the load-deflection memory of the last established point, the
// generalized accelerations  zdd = m^-1 Q  (2.2.3) with Q = Q_G + Q_T + Q_C + Q_J + Q_B (2.2.4),
// and the memory to commit should the point be established. The stages run in the report's
// order: vehicle (CARTIN) -> body kinematics -> contacts, belts, joints -> mass matrix and solve.
//
// A ThreeSegmentOccupant is constant once made from a Model: it holds what is derived from the
// Model alone (segment geometry, the vehicle's motion, the contact pairs, the belt lengths and
// joint angles at t = 0). Everything that changes during a run is passed in: the memory (the
// run's State, simulation/state.h) and a workspace of cached surface placements. The run puts it
// behind the integrators' contract (simulation/occupant_system.h); a many-segment occupant can sit
// beside it the same way.

#include <array>
#include <limits>
#include <vector>

#include "hsri3d/mechanics/body.h"
#include "hsri3d/mechanics/debug_sink.h"
#include "hsri3d/mechanics/force_elements.h"
#include "hsri3d/mechanics/vehicle.h"

namespace hsri3d {

// The load-deflection memory of every contact pair and belt segment (report commons ULP/ULT):
// what an established point leaves to the next.
struct ForceMemory {
  InteractionMemories interactions;  // one per contact pair, in ContactPairs order
  BeltMemories belts{};
};

// Everything one evaluation found, kept for recording the established point.
struct Evaluation {
  double t = 0.0;
  Vec12 z = Vec12::Zero(), zd = Vec12::Zero(), zdd = Vec12::Zero();
  VehicleState vehicle;
  Vec12 QG = Vec12::Zero(), QT = Vec12::Zero(), QC = Vec12::Zero(), QB = Vec12::Zero(),
        QJ = Vec12::Zero();
  ContactOutcome contacts;
  std::array<BeltState, kBeltSegments> belts;
  std::array<JointState, 2> joints;
  std::vector<int> belt_warnings;  // belt segments predicting a negative permanent set
  // Of each segment (torso, head, legs): the c.g. acceleration J zdd + b (inertial, in/s^2), the
  // angular acceleration E angle_accel + Edot rates (segment axes, rad/s^2) and the rotation
  // matrix A (2.3.3): what the recording of a step needs, without the body's kinematics again.
  // These and `vehicle` are not written by a trial (EvaluationPurpose::Trial) without a debug
  // printout.
  std::array<Vec3, kSegments> cg_acceleration;
  std::array<Vec3, kSegments> angular_acceleration_b;
  std::array<Mat3, kSegments> orientation;
};

// What an evaluation is for, which decides what it writes besides the accelerations and the Q's.
enum class EvaluationPurpose {
  // One the integrator will not establish (the predictor's, the corrections' before the last,
  // the starter's stages): nothing else.
  Trial,
  // An established point: also the memory to commit, the contact force of each ellipsoid, the
  // belts' and joints' states and the warnings (what every step records, STASH).
  Established,
  // An established point on a print time: also the contact interactions (Table 14), which only
  // the printed points keep.
  Printed,
};

// The vehicle and the contact surfaces placed at one time: the same for every evaluation at that
// time (the predictor and the corrections of one step), so placed once per time. A cache: its
// content follows from the time alone.
struct OccupantWorkspace {
  double placed_time = std::numeric_limits<double>::quiet_NaN();
  VehicleState placed_vehicle;
  SurfacePlacements placed;
};

class ThreeSegmentOccupant {
 public:
  // literal_negative_force_rule: the report's literal rule for negative force (add the
  // deflection to the permanent set); off by default (docs/mechanics.md).
  explicit ThreeSegmentOccupant(const Model& model, bool literal_negative_force_rule = false);

  static constexpr int size() { return kDof; }

  // Generalized coordinates and velocities at t = 0 from the model's (inertial) initial
  // conditions, in the report's order, and the memory before any contact or belt load.
  Vec12 initial_z() const;
  Vec12 initial_zd() const;
  ForceMemory initial_memory() const;

  // Gives `ev` room for every pair touching at once, so that evaluating into it never allocates.
  void reserve(Evaluation& ev) const;

  // One evaluation at (t, z, zd) from the committed memory `last`: fills `ev` and writes into
  // `next` the memory to commit if this point is established (`next` is written whole). Prints to
  // `debug` (may be null). Throws SimulationError on the fatal conditions of Table 19 (an angle
  // beyond ten radians, the Euler singularity, a mass matrix not positive definite) and
  // NonFiniteStateError when a force is not finite.
  // `purpose` says what else it writes. A trial (no debug sink) finds the accelerations (ev.zdd,
  // the Q's, the segments' accelerations) and leaves `next`, the contact interactions, the belts'
  // memories and the warnings of `ev` as they were, since they would be thrown away. An
  // established point off the print times leaves the contact interactions empty. With a debug
  // sink every evaluation writes everything, so that its printout is that of every evaluation.
  void evaluate(double t, const Vec12& z, const Vec12& zd, const ForceMemory& last,
                ForceMemory& next, Evaluation& ev, OccupantWorkspace& ws,
                DebugSink* debug = nullptr,
                EvaluationPurpose purpose = EvaluationPurpose::Printed) const;

  const Model& model() const { return model_; }
  const BodyGeometry& geometry() const { return geometry_; }
  const VehicleMotion& vehicle() const { return vehicle_; }
  const ContactPairs& pairs() const { return pairs_; }

 private:
  const VehicleState& vehicle_at(double t, OccupantWorkspace& ws) const;

  const Model& model_;
  BodyGeometry geometry_;
  VehicleMotion vehicle_;
  bool literal_negative_force_rule_;
  ContactPairs pairs_;
  std::array<double, kBeltSegments> belt_initial_length_{};
  std::array<Vec3, 2> joint_initial_angles_{};
};

}  // namespace hsri3d
