#pragma once
// Vehicle motion (report CARTIN, 2.1, N/O/U cards): six piecewise-linear acceleration tables
// (x, y, z in g-units, yaw, pitch, roll in deg/s^2) times the U-card profile modifiers,
// integrated exactly segment by segment from the H/I-card initial conditions.
// The angular tables give the second derivatives of the vehicle's Euler angles sigma_4..6.

#include <array>
#include <vector>

#include "hsri3d/mechanics/rotation.h"
#include "hsri3d/model/model.h"

namespace hsri3d {

struct VehicleState {
  std::array<double, 6> sigma{};       // x4 y4 z4 psi4 theta4 phi4 (in, rad)
  std::array<double, 6> sigma_dot{};   // in/s, rad/s
  std::array<double, 6> sigma_ddot{};  // in/s^2, rad/s^2
  EulerFrame frame;                    // A4 and its derivatives
  Vec3 position = Vec3::Zero();        // R4
  Vec3 velocity = Vec3::Zero();
  Vec3 acceleration = Vec3::Zero();
  Vec3 omega = Vec3::Zero();      // inertial angular velocity
  Vec3 omega_dot = Vec3::Zero();  // inertial angular acceleration
  // Inertial position of a vehicle-fixed point with vehicle components p_v.
  Vec3 point(const Vec3& p_v) const { return position + offset(p_v); }
  // Its place relative to the vehicle's origin, inertial components: A^T p_v, the part of
  // point() that depends on the rotation alone.
  Vec3 offset(const Vec3& p_v) const { return frame.A.transpose() * p_v; }
  // Inertial velocity of the vehicle-fixed point at inertial position x.
  Vec3 point_velocity(const Vec3& x) const { return plus_cross(velocity, omega, x - position); }
  // Vehicle components of an inertial point.
  Vec3 to_vehicle(const Vec3& x) const { return frame.A * (x - position); }
};

class VehicleMotion {
 public:
  explicit VehicleMotion(const Model& m);
  VehicleState at(double t) const;
  // The state at t written into `s`. With `s_is_earlier` (s holds a state this motion gave
  // before), its rotation (frame, omega, omega_dot) is kept when the nine angular values (angles,
  // their rates and accelerations) are bit for bit the ones it was found from: it is a function
  // of those nine alone. A vehicle that does not rotate (every sled test) has its frame, with
  // its three sines and cosines, found once. Returns whether the rotation was found again.
  bool update(double t, VehicleState& s, bool s_is_earlier) const;

 private:
  struct Segment {
    double t0, t1;  // interval
    double a0, slope;
    double v0, x0;  // velocity and displacement integral at t0 (from zero initial values)
  };
  struct Table {
    std::vector<Segment> segments;
    double scale = 1.0;
  };
  // a(t), the integral v(t) and double integral x(t) of table i (zero initial conditions).
  void integrate(int i, double t, double& a, double& v, double& x) const;

  std::array<Table, 6> tables_;
  std::array<double, 6> sigma0_{};
  std::array<double, 6> sigma_dot0_{};
};

}  // namespace hsri3d
