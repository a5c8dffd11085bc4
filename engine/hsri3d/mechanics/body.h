#pragma once
// The three-segment body of report 2.3: kinematics (2.3.3)-(2.3.10), and the mass matrix and
// velocity-product ("centrifugal and Coriolis") generalized force derived from the kinetic
// energy (2.3.4)-(2.3.7) from first principles (not transcribed from the scanned (2.3.11),
// (2.3.13); docs/mechanics.md).
//
// Generalized coordinates z (report order): x1 y1 z1  psi1 theta1 phi1  psi2 theta2 phi2
// psi3 theta3 phi3 (torso c.g. position, torso, head and legs Euler angles; inertial).
//
// Segment chain (2.3.9): R2 = R1 - rho1 k1 - rho2 k2 ;  R3 = R1 + rho3 k1 + rho4 i3.
//
// Derivation used here. Every segment point is  p = R1 + sum_k A_k^T w_k  (w_k fixed in segment
// k), so p_dot = J zd with J linear in zd, and its acceleration is J zdd + b with the
// velocity-product part b = sum_k [ wdot_k x (A_k^T w_k) + omega_k x (omega_k x A_k^T w_k) ],
// omega_k = A_k^T alpha_k (inertial angular velocity), wdot_k = A_k^T (Edot zd)_k. The kinetic
// energy T = 1/2 sum m_n |J_n zd|^2 + 1/2 sum alpha_n^T I_n alpha_n with alpha_n = E_n zd_n gives
// Lagrange's equations  M zdd = Q  with
//   M   = sum_n m_n J_n^T J_n + sum_n E_n^T I_n E_n
//   Q_T = -sum_n m_n J_n^T b_n - sum_n E_n^T ( I_n (Edot zd)_n + alpha_n x I_n alpha_n ).
// (The rotational part is Euler's equations projected on the partial angular velocities, the
// columns of E_n.) tests/mechanics check M against the Hessian of T in zd and Q_T against
// d/dt(dT/dzd) - dT/dz computed numerically.

#include <Eigen/Core>
#include <array>

#include "hsri3d/mechanics/rotation.h"
#include "hsri3d/model/model.h"

namespace hsri3d {

inline constexpr int kDof = 12;
using Vec12 = Eigen::Matrix<double, kDof, 1>;
using Mat12 = Eigen::Matrix<double, kDof, kDof>;
using Jac = Eigen::Matrix<double, 3, kDof>;

// First generalized coordinate of a segment's Euler angles.
inline constexpr int angle_index(Segment s) { return 3 + 3 * static_cast<int>(s); }

// Joint distances and mass properties in the form the mechanics needs.
struct BodyGeometry {
  double rho1 = 0.0;  // torso c.g. to neck (torso A field 7)
  double rho2 = 0.0;  // neck to head c.g. (head A field 6)
  double rho3 = 0.0;  // torso c.g. to hip (torso A field 6)
  double rho4 = 0.0;  // hip to legs c.g. (legs A field 7)
  std::array<double, kSegments> mass{};
  std::array<Vec3, kSegments> inertia{};  // principal moments about i, j, k
  static BodyGeometry from(const Model& m);
};

// Kinematics of one segment's frame.
struct SegmentFrame {
  EulerFrame euler;
  Vec3 alpha = Vec3::Zero();       // angular velocity, segment components (2.3.5)
  Vec3 omega = Vec3::Zero();       // angular velocity, inertial
  Vec3 alpha_bias = Vec3::Zero();  // Edot * rates (segment components)
  Vec3 omega_bias = Vec3::Zero();  // inertial components of the above
};

// A point fixed in a segment: where it is, how it moves, and how it depends on z. No default
// values: BodyKinematics writes every field once (its three c.g.s zeroed at construction and
// again when set were a twentieth of `simulate`, by `rep stos`).
struct PointKinematics {
  Vec3 position;
  Vec3 velocity;
  Vec3 bias_acceleration;  // acceleration at zdd = 0
  Jac jacobian;            // d position / d z
};

// Positions, velocities and Jacobians of the whole body at (z, zd).
class BodyKinematics {
 public:
  BodyKinematics(const BodyGeometry& g, const Vec12& z, const Vec12& zd);

  const SegmentFrame& frame(Segment s) const { return frames_[static_cast<int>(s)]; }
  const PointKinematics& cg(Segment s) const { return cg_[static_cast<int>(s)]; }
  // A point with segment components r_b relative to the segment's c.g.: the c.g.'s kinematics
  // (the chain of (2.3.9), found once per evaluation) plus the term of r_b.
  PointKinematics point(Segment s, const Vec3& r_b) const;
  // Its position and velocity alone, without the Jacobian: p = R_s + A_s^T r_b and
  // p_dot = R_s_dot + omega_s x (A_s^T r_b), the same motion as point() (to rounding).
  struct Motion {
    Vec3 position, velocity;
  };
  Motion motion(Segment s, const Vec3& r_b) const {
    const int i = static_cast<int>(s);
    const Vec3 r = frames_[i].euler.A.transpose() * r_b;
    return {cg_[i].position + r, plus_cross(cg_[i].velocity, frames_[i].omega, r)};
  }
  // Adds J^T F to Q, J the Jacobian of the point r_b of segment s: the generalized force of an
  // inertial force F applied there (2.4.9), without forming J.
  void add_generalized_force(Segment s, const Vec3& r_b, const Vec3& F, Vec12& Q) const;
  // The same for forces at several points of segment s, given by their sum F and the sum G of
  // r_b F^T (SegmentForceSums).
  void add_generalized_force_sum(Segment s, const Vec3& F, const Mat3& G, Vec12& Q) const;
  // Its position alone (the same value as point(s, r_b).position, without the Jacobian).
  Vec3 position(Segment s, const Vec3& r_b) const {
    Vec3 p = cg_[static_cast<int>(s)].position;
    if (!r_b.isZero(0.0)) p += frames_[static_cast<int>(s)].euler.A.transpose() * r_b;
    return p;
  }
  // Inertial components of a segment-fixed vector.
  Vec3 to_inertial(Segment s, const Vec3& v_b) const {
    return frames_[static_cast<int>(s)].euler.A.transpose() * v_b;
  }
  const Vec12& z() const { return z_; }
  const Vec12& zd() const { return zd_; }
  const BodyGeometry& geometry() const { return g_; }

  // Neck and hip joint centres (inertial).
  Vec3 neck() const;
  Vec3 hip() const;

 private:
  void add_term(PointKinematics& p, Segment k, const Vec3& w_b) const;
  void add_axis_term(PointKinematics& p, Segment k, int axis, double length) const;

  const BodyGeometry& g_;
  Vec12 z_, zd_;
  std::array<SegmentFrame, kSegments> frames_;
  std::array<PointKinematics, kSegments> cg_;
};

// The mass matrix m of (2.2.2) and the velocity-product generalized force Q_T.
void mass_matrix_and_velocity_terms(const BodyKinematics& k, Mat12& M, Vec12& QT);

// Gravity (2.3.14): Q_G = g sum_n m_n J_n^T K (K points down, potential -g sum m_n z_n).
Vec12 gravity_force(const BodyKinematics& k, double g);

// Forces applied at points of the segments, summed per segment, so that their generalized force
// is formed once an evaluation: J^T F summed over the points of a segment is J_cg^T (the sum of
// F) plus, in the segment's own angle columns, the sum over a, b of dA_j(a, b) G(a, b), with
// G the sum of r_b F^T (column j of a point's J is dA_j^T r_b, and (dA_j^T r_b) . F is
// r_b^T dA_j F). Twelve multiply-adds a force instead of about sixty (the contact forces: 28
// touching pairs at the mid-crash state).
class SegmentForceSums {
 public:
  void add(Segment s, const Vec3& r_b, const Vec3& F) {
    const int i = static_cast<int>(s);
    force_[i] += F;
    moment_[i].noalias() += r_b * F.transpose();
    any_[i] = true;
  }
  // Adds the generalized force of every force added so far to Q.
  void add_to(const BodyKinematics& body, Vec12& Q) const {
    for (int i = 0; i < kSegments; ++i)
      if (any_[i])
        body.add_generalized_force_sum(static_cast<Segment>(i), force_[i], moment_[i], Q);
  }

 private:
  std::array<Vec3, kSegments> force_{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  std::array<Mat3, kSegments> moment_{Mat3::Zero(), Mat3::Zero(), Mat3::Zero()};
  std::array<bool, kSegments> any_{};
};

// Kinetic energy of each segment (2.3.4), (2.3.7): translational and rotational.
struct SegmentEnergy {
  std::array<double, kSegments> translational{};
  std::array<double, kSegments> rotational{};
  double total() const;
};
SegmentEnergy kinetic_energy(const BodyKinematics& k);

}  // namespace hsri3d
