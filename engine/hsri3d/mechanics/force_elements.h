#pragma once
// The force-producing features of report 2.4-2.7: contacts (ellipsoid against parallelogram),
// belt segments, and the neck and hip joints. Each only ADDS its share to the generalized force
// vector (2.2.4), Q_F,i = |F| d delta / d z_i (2.4.9), and reports what it did for printing.
// None knows about the others.

#include <array>
#include <vector>

#include "hsri3d/mechanics/body.h"
#include "hsri3d/mechanics/debug_sink.h"
#include "hsri3d/mechanics/load_deflection.h"
#include "hsri3d/mechanics/outcomes.h"
#include "hsri3d/mechanics/vehicle.h"

namespace hsri3d {

// What every force element sees at one evaluation.
struct ForceContext {
  double t = 0.0;
  const BodyKinematics& body;
  const VehicleState& vehicle;
  bool literal_negative_force_rule = false;
  DebugSink* debug = nullptr;  // may be null
  // Whether this evaluation may be established: then each element writes the memory to commit
  // and the records kept in lists (the contact interactions, the negative-set warnings). A trial
  // evaluation (the predictor's, the corrections' before the last) needs the forces alone; its
  // memory and those records would be thrown away, so they are not written. (The belt and joint
  // states, fixed arrays filled in place, are written either way.)
  bool record = true;
  // Whether the contacts also list their interactions (Table 14): only at print points, the
  // only ones that keep them (implies `record`). Off a print point, the pairs that came from
  // behind are then done once it is known that they still touch.
  bool list_interactions = true;
};

// ---------------------------------------------------------------------------------------------
// Contacts (2.5)

// A contact surface at time t: corners moving piecewise linearly relative to the vehicle, their
// rates ramped between levels (Figure 13), carried by the vehicle.
struct SurfacePlacement {
  std::array<Vec3, 3> corners;  // inertial: Point 1, 2, 3
  // The corners relative to the vehicle's origin (VehicleState::offset, inertial components):
  // while the vehicle's frame stays the same, a surface whose corners stay put in the vehicle
  // moves by the vehicle's translation alone (move_surfaces).
  std::array<Vec3, 3> corner_offsets;
  std::array<Vec3, 3> corner_rates_v;  // corner velocities relative to the vehicle (vehicle comps)
  Vec3 normal = Vec3::Zero();          // unit normal toward the front side, inertial
  Vec3 edge1 = Vec3::Zero(), edge2 = Vec3::Zero();  // Point 2 - Point 1, Point 3 - Point 1
  // What every pair with this surface needs, found once per placement: the metric of the oblique
  // surface axes (g11 = |edge1|^2, g12 = edge1 . edge2, g22 = |edge2|^2, det = g11 g22 - g12^2),
  // the side lengths, and whether any corner moves relative to the vehicle.
  double g11 = 0.0, g12 = 0.0, g22 = 0.0, det = 0.0;
  double inverse_det = 0.0;         // 1 / det, or 0 for a degenerate surface (X = Y = 0)
  double side1 = 0.0, side2 = 0.0;  // in
  double edge_slope = 0.0;          // 0.5 / lambda, the slope of the edge ramps
  bool corners_move = false;
};

// Corner positions (vehicle components) and rates at t. The rate is a step function between
// time points, made continuous by a linear ramp over the first `ramp_fraction` of each segment
// after a time point (report TPC; docs/mechanics.md).
void corner_motion(const ContactSurface& c, double t, std::array<Vec3, 3>& corners_v,
                   std::array<Vec3, 3>& rates_v, double ramp_fraction = 0.1);

SurfacePlacement place_surface(const ContactSurface& c, const VehicleState& v, double t);

// Edge-effectiveness factor (2.5.1)-(2.5.2) at surface coordinates (X, Y) (unit square): linear
// ramps of half-width lambda around each edge, of slope 0.5 / lambda (`slope`, found once per
// surface: the two divisions a pair made in the ramps, on the path to its force, were 6 % of
// `simulate`). Inline: every pair touching its plane needs it.
inline double edge_ramp(double u, double lambda, double slope) {
  if (u <= -lambda) return 0.0;
  if (u < lambda) return 0.5 + u * slope;
  if (u <= 1.0 - lambda) return 1.0;
  if (u < 1.0 + lambda) return 0.5 + (1.0 - u) * slope;
  return 0.0;
}
inline double edge_effectiveness(double X, double Y, double lambda, double slope) {
  return edge_ramp(X, lambda, slope) * edge_ramp(Y, lambda, slope);
}
inline double edge_effectiveness(double X, double Y, double lambda) {
  return edge_effectiveness(X, Y, lambda, 0.5 / lambda);
}

struct InteractionMemory {
  LoadDeflectionMemory law;
  bool touching = false;     // deflection > 0 at the last established point
  bool from_behind = false;  // first deflection exceeded the penetration limit (no force)
};

// The ellipsoid-contact pairs a model tests: present ellipsoid and surface, not inhibited by a W
// card (mode < 0), in the report's order (ellipsoid, then contact surface). Built once per model;
// the load-deflection memory is kept for these pairs only.
struct ContactPair {
  int ellipsoid = 0;  // index (number - 1)
  int contact = 0;    // index (number - 1)
};
struct ContactPairs {
  std::vector<ContactPair> pairs;
  std::array<int, kMaxEllipsoids + 1> first{};  // pairs of ellipsoid e: [first[e], first[e + 1])
  static ContactPairs of(const Model& m);
  std::size_t size() const { return pairs.size(); }
};

// One memory per contact pair, in the order of ContactPairs::pairs.
using InteractionMemories = std::vector<InteractionMemory>;

// Every present contact surface placed at the vehicle state (index = contact number - 1).
using SurfacePlacements = std::array<SurfacePlacement, kMaxContacts>;
void place_surfaces(const Model& m, const VehicleState& v, double t, SurfacePlacements& placed);
// The same placements when `placed` holds those of a vehicle state whose frame (orientation) is
// bit for bit that of `v` (a vehicle that does not rotate, as in most sled tests): a surface whose
// corners do not move in the vehicle keeps its plane and its corners' offsets from the vehicle's
// origin, and has only its corners moved to the origin's new place (three additions a corner);
// a moving one is placed anew. The numbers of place_surfaces.
void move_surfaces(const Model& m, const VehicleState& v, double t, SurfacePlacements& placed);

struct ContactOutcome {
  // Every pair with deflection > 0, when the evaluation lists them (ctx.list_interactions);
  // empty otherwise.
  std::vector<InteractionState> interactions;
  std::array<double, kMaxEllipsoids> ellipsoid_force{};
  std::vector<std::pair<int, int>> negative_set_warnings;  // (ellipsoid, contact)
};

// Adds Q_C for all ellipsoid-contact pairs; `next` receives the memory to commit (`last` and
// `next` hold one memory per pair). The surfaces are placed at ctx's vehicle state (`placed`).
// Without ctx.record, `next` and `out` are left as they are (Q alone is added to); without
// ctx.list_interactions, out.interactions is left empty.
void add_contact_forces(const Model& m, const ContactPairs& pairs, const SurfacePlacements& placed,
                        const ForceContext& ctx, const InteractionMemories& last,
                        InteractionMemories& next, Vec12& Q, ContactOutcome& out);
// The same, pairs and placements found here (for tests and single evaluations).
void add_contact_forces(const Model& m, const ForceContext& ctx, const InteractionMemories& last,
                        InteractionMemories& next, Vec12& Q, ContactOutcome& out);

// ---------------------------------------------------------------------------------------------
// Belts (2.6)

using BeltMemories = std::array<LoadDeflectionMemory, kBeltSegments>;

// Length of each belt segment anchor -> attachment (the belt's l(t), 2.6.5).
double belt_length(const BeltSegment& b, const BodyKinematics& body, const VehicleState& v);

// Belt angles (Table 13): the direction angles of anchor -> attachment with the inertial axes,
// from the state's anchor, attachment and length. Only printed, so found at print points only.
void set_belt_direction_angles(BeltState& st);

// Adds Q_B (direction angles left at zero: set_belt_direction_angles). `initial_length` is l(0) for
// each segment (deflection = l(t) - l(0) - slack). Without ctx.record, `next` and the warnings
// are left as they are.
void add_belt_forces(const Model& m, const ForceContext& ctx,
                     const std::array<double, kBeltSegments>& initial_length,
                     const BeltMemories& last, BeltMemories& next, Vec12& Q,
                     std::array<BeltState, kBeltSegments>& out,
                     std::vector<int>& negative_set_warnings);

// ---------------------------------------------------------------------------------------------
// Joints (2.7)

struct RelativeAngles {
  Vec3 angles = Vec3::Zero();                 // yaw, pitch, roll of segment i relative to torso
  Eigen::Matrix<double, 3, kDof> lever_arms;  // d angles / d z  (2.7.15)-(2.7.17)
};

// Relative Euler angles from A_i A_1^T (2.7.5)-(2.7.12) and their lever arms.
RelativeAngles relative_angles(const BodyKinematics& body, Segment i);

// Adds Q_J for neck (head) and hip (legs). `initial_angles` are the relative angles at t = 0.
void add_joint_forces(const Model& m, const ForceContext& ctx,
                      const std::array<Vec3, 2>& initial_angles, Vec12& Q,
                      std::array<JointState, 2>& out);

}  // namespace hsri3d
