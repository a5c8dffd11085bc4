#pragma once
// What the force elements report of one evaluation, besides their share of Q: a belt segment's
// force and geometry (Table 13), a joint's relative angles and moments (Tables 12, 15), an
// ellipsoid-contact interaction's force, deflection and point (Table 14). The run records them
// at print points (simulation/time_history.h).
//
// Units are internal: inches, pounds, seconds, radians.

#include "hsri3d/model/model.h"

namespace hsri3d {

struct BeltState {
  bool used = false;
  double force = 0.0;                    // lb
  double deflection = 0.0;               // in: l(t) - l(0) - slack
  double rate = 0.0;                     // in/s
  double length = 0.0;                   // in, anchor to attachment
  Vec3 direction_angles = Vec3::Zero();  // angles of anchor->attachment with I, J, K (rad)
  Vec3 anchor = Vec3::Zero();            // inertial
  Vec3 attachment = Vec3::Zero();        // inertial
};

struct JointState {
  Vec3 relative_angles = Vec3::Zero();  // yaw, pitch, roll of segment relative to torso
  Vec3 relative_rates = Vec3::Zero();
  Vec3 elastic_moment = Vec3::Zero();  // restoring moments of the joint springs, in lb
  Vec3 stop_moment = Vec3::Zero();     // restoring moments of the stops (damping included)
};

// One ellipsoid-contact interaction at a print time (Table 14).
struct InteractionState {
  int ellipsoid = 0;
  int contact = 0;
  double force = 0.0;       // lb, after the edge effectiveness factor
  double deflection = 0.0;  // in
  double rate = 0.0;        // in/s
  double impact_x = 0.0;    // in, along Point 1 -> Point 2
  double impact_y = 0.0;    // in, along Point 1 -> Point 3
  double effectiveness = 0.0;
  bool producing_force = false;
  Vec3 point = Vec3::Zero();   // point of maximum impingement, inertial
  Vec3 normal = Vec3::Zero();  // unit normal toward the surface's front side, inertial
};

}  // namespace hsri3d
