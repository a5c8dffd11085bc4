#pragma once
// Euler angles of the report (2.3.3), (2.3.5): yaw psi, pitch theta, roll phi applied in that
// order to a system initially parallel to the inertial one.
//
//   e_n = A(psi, theta, phi) e      (rows of A are the segment axes i_n, j_n, k_n in inertial
//                                    components; a vector's segment components are A x)
//   alpha_n = E(theta, phi) (psid, thetad, phid)   segment components of the angular velocity

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace hsri3d {

using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;

// a + w x r, each component written out. The same numbers as `a + w.cross(r)` (the cross
// product's terms in Eigen's order), without its temporary: Eigen's cross() stores its three
// components one by one and the sum reads two of them back as one 16-byte packet, which the
// processor cannot forward from the two 8-byte stores. That store-forwarding stall (a dozen
// cycles or more each time) held a ninth of the contacts' samples and a fifth of the belts',
// 5 % of `simulate`'s (docs/performance.md, tenth round).
inline Vec3 plus_cross(const Vec3& a, const Vec3& w, const Vec3& r) {
  const double c0 = w.y() * r.z() - w.z() * r.y();
  const double c1 = w.z() * r.x() - w.x() * r.z();
  const double c2 = w.x() * r.y() - w.y() * r.x();
  return Vec3(a.x() + c0, a.y() + c1, a.z() + c2);
}

struct EulerFrame {
  Mat3 A;      // (2.3.3)
  Mat3 dA[3];  // dA/dpsi, dA/dtheta, dA/dphi
  Mat3 E;      // (2.3.5): alpha = E * angle rates
  double cos_theta = 1.0;
  // sin and cos of pitch and roll, kept for euler_rate_bias (one sin/cos per angle)
  double sin_theta = 0.0, cos_phi = 1.0, sin_phi = 0.0;
};

// A, its partial derivatives and E at (psi, theta, phi).
EulerFrame euler_frame(const Vec3& angles);
// The same written into `f` (one sin/cos per angle; no temporary frame to copy).
void set_euler_frame(double psi, double theta, double phi, EulerFrame& f);

// The rotation matrix alone.
Mat3 euler_matrix(const Vec3& angles);

// Yaw, pitch, roll of a rotation matrix of the form (2.3.3) (the inverse of euler_matrix),
// as the report extracts relative angles (2.7.7)-(2.7.12): psi = atan2(A01, A00),
// theta = -asin(A02), phi = atan2(A12, A22).
Vec3 euler_angles(const Mat3& A);
// The same from the five elements it reads: A00, A01, A02, A12, A22 (inline: the joints use it
// at every evaluation).
inline Vec3 euler_angles(double a00, double a01, double a02, double a12, double a22) {
  return Vec3(std::atan2(a01, a00), std::asin(std::clamp(-a02, -1.0, 1.0)), std::atan2(a12, a22));
}

// d/dt(E) * rates: the part of the segment-frame angular acceleration that does not contain the
// angle accelerations (alpha_dot = E * angle_accel + edot_rates), from the frame's sines and
// cosines of pitch and roll (no trigonometric function evaluated again).
Vec3 euler_rate_bias(const EulerFrame& f, const Vec3& rates);

}  // namespace hsri3d
