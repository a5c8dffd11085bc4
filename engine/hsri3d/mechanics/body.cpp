#include "hsri3d/mechanics/body.h"

#include <array>

namespace hsri3d {

BodyGeometry BodyGeometry::from(const Model& m) {
  BodyGeometry g;
  const auto& torso = m.segments[0];
  const auto& head = m.segments[1];
  const auto& legs = m.segments[2];
  g.rho1 = torso.upper_joint;
  g.rho3 = torso.lower_joint;
  g.rho2 = head.lower_joint;
  g.rho4 = legs.upper_joint;
  for (int i = 0; i < kSegments; ++i) {
    g.mass[i] = m.segments[i].mass;
    g.inertia[i] = m.segments[i].inertia;
  }
  return g;
}

BodyKinematics::BodyKinematics(const BodyGeometry& g, const Vec12& z, const Vec12& zd)
    : g_(g), z_(z), zd_(zd) {
  for (int s = 0; s < kSegments; ++s) {
    const int i = 3 + 3 * s;
    const Vec3 rates = zd.segment<3>(i);
    SegmentFrame& f = frames_[s];
    set_euler_frame(z[i], z[i + 1], z[i + 2], f.euler);
    f.alpha = f.euler.E * rates;
    f.omega = f.euler.A.transpose() * f.alpha;
    f.alpha_bias = euler_rate_bias(f.euler, rates);
    f.omega_bias = f.euler.A.transpose() * f.alpha_bias;
  }
  // (2.3.9): the torso c.g. is R1 itself; the head and legs c.g.s are R1 plus one vector fixed
  // in the torso and one fixed in their own segment, each along one segment axis.
  // Each starts as the torso's: R1, its velocity, the identity in the translation columns.
  for (PointKinematics& p : cg_) {
    p.position = z_.head<3>();
    p.velocity = zd_.head<3>();
    p.bias_acceleration.setZero();
    // Column blocks of 72 bytes, which the compiler stores directly; the whole 288 bytes it
    // clears with `rep stos`, whose start-up costs more than the stores.
    p.jacobian.middleCols<3>(0).setIdentity();
    p.jacobian.middleCols<3>(3).setZero();
    p.jacobian.middleCols<3>(6).setZero();
    p.jacobian.middleCols<3>(9).setZero();
  }
  add_axis_term(cg_[1], Segment::Torso, 2, -g_.rho1);
  add_axis_term(cg_[1], Segment::Head, 2, -g_.rho2);
  add_axis_term(cg_[2], Segment::Torso, 2, g_.rho3);
  add_axis_term(cg_[2], Segment::Legs, 0, g_.rho4);
  // velocity = J zd over the columns J has: translation, torso angles, own angles
  for (const Segment s : {Segment::Head, Segment::Legs}) {
    PointKinematics& p = cg_[static_cast<int>(s)];
    const int own = angle_index(s);
    p.velocity = zd_.head<3>() + p.jacobian.middleCols<3>(3) * zd_.segment<3>(3) +
                 p.jacobian.middleCols<3>(own) * zd_.segment<3>(own);
  }
}

void BodyKinematics::add_axis_term(PointKinematics& p, Segment k, int axis, double length) const {
  // add_term for w_b = length * (unit vector `axis`): A_k^T w is `length` times row `axis` of A_k
  // and the Jacobian columns are `length` times that row of dA_k/dangle (the same numbers as the
  // general product, whose other terms are exact zeros).
  const SegmentFrame& f = frames_[static_cast<int>(k)];
  const Vec3 r = length * f.euler.A.row(axis).transpose();
  p.position += r;
  const int c = angle_index(k);
  for (int j = 0; j < 3; ++j) p.jacobian.col(c + j) += length * f.euler.dA[j].row(axis).transpose();
  p.bias_acceleration += f.omega_bias.cross(r) + f.omega.cross(f.omega.cross(r));
}

void BodyKinematics::add_term(PointKinematics& p, Segment k, const Vec3& w_b) const {
  // One term A_k^T w of p = R1 + sum_k A_k^T w_k: position, Jacobian columns of segment k's
  // angles, and the velocity-product acceleration of a vector fixed in segment k.
  const SegmentFrame& f = frames_[static_cast<int>(k)];
  const Vec3 r = f.euler.A.transpose() * w_b;
  p.position += r;
  const int c = angle_index(k);
  for (int j = 0; j < 3; ++j) p.jacobian.col(c + j) += f.euler.dA[j].transpose() * w_b;
  p.bias_acceleration += f.omega_bias.cross(r) + f.omega.cross(f.omega.cross(r));
}

PointKinematics BodyKinematics::point(Segment s, const Vec3& r_b) const {
  // The c.g.'s terms are added in the same order as the constructor adds them, so the result is
  // the same as building the chain again with r_b at its end.
  PointKinematics p = cg_[static_cast<int>(s)];
  if (!r_b.isZero(0.0)) {
    add_term(p, s, r_b);
    p.velocity = p.jacobian * zd_;
  }
  return p;
}

void BodyKinematics::add_generalized_force(Segment s, const Vec3& r_b, const Vec3& F,
                                           Vec12& Q) const {
  // One point: the sums of SegmentForceSums for a single force.
  add_generalized_force_sum(s, F, r_b * F.transpose(), Q);
}

void BodyKinematics::add_generalized_force_sum(Segment s, const Vec3& F, const Mat3& G,
                                               Vec12& Q) const {
  // J = (the c.g.'s Jacobian) + (the term of r_b in the segment's own angle columns). The c.g.'s
  // Jacobian has the identity in the translation columns and, for the head and the legs, the
  // torso's angle columns and their own (2.3.9); its other columns are zero. The term of r_b in
  // own angle column j is dA_j^T r_b, and (dA_j^T r_b) . F = <dA_j, r_b F^T>: summed over the
  // points, <dA_j, G>.
  const int i = static_cast<int>(s);
  const Jac& J = cg_[i].jacobian;
  const int c = angle_index(s);
  Q.head<3>() += F;
  if (s != Segment::Torso)
    for (int k = 0; k < 3; ++k) {
      Q[3 + k] += J.col(3 + k).dot(F);
      Q[c + k] += J.col(c + k).dot(F);
    }
  const SegmentFrame& f = frames_[i];
  for (int j = 0; j < 3; ++j) Q[c + j] += f.euler.dA[j].cwiseProduct(G).sum();
}

Vec3 BodyKinematics::neck() const {
  return z_.head<3>() + to_inertial(Segment::Torso, Vec3(0, 0, -g_.rho1));
}

Vec3 BodyKinematics::hip() const {
  return z_.head<3>() + to_inertial(Segment::Torso, Vec3(0, 0, g_.rho3));
}

void mass_matrix_and_velocity_terms(const BodyKinematics& k, Mat12& M, Vec12& QT) {
  M.setZero();
  QT.setZero();
  const BodyGeometry& g = k.geometry();
  // Rotational part of T (2.3.4), alpha = E * rates, added after the segment's translational
  // part (the torso's has no angle column).
  auto add_rotational = [&](int s) {
    const SegmentFrame& f = k.frame(static_cast<Segment>(s));
    // The principal moments as a diagonal: the products with a full 3 x 3 I added terms that are
    // exact zeros (the same sums, a third of the multiplications).
    const Vec3& I = g.inertia[s];
    const int a = angle_index(static_cast<Segment>(s));
    const Mat3 EtI = f.euler.E.transpose() * I.asDiagonal();
    M.block<3, 3>(a, a).noalias() += EtI * f.euler.E;
    const Vec3 euler_eq =
        plus_cross(I.cwiseProduct(f.alpha_bias), f.alpha, I.cwiseProduct(f.alpha));
    QT.segment<3>(a).noalias() -= f.euler.E.transpose() * euler_eq;
  };
  // Translational part of T (2.3.7): m J^T J and -m J^T b over the columns J has. Every c.g.'s
  // Jacobian starts with the identity (2.3.9); the torso c.g. is R1 and has no other column; the
  // head and legs c.g.s have the torso's angle columns and their own. The entries with a
  // translation column are m and m J(i, c), the products with the unit columns written out
  // (the same numbers: the other terms of those dot products are exact zeros).
  for (int i = 0; i < 3; ++i) M(i, i) = g.mass[0] + g.mass[1] + g.mass[2];
  add_rotational(0);
  for (int s = 1; s < kSegments; ++s) {
    const Segment seg = static_cast<Segment>(s);
    const PointKinematics& c = k.cg(seg);
    const double m = g.mass[s];
    const int own = angle_index(seg);
    const std::array<int, 6> cols = {3, 4, 5, own, own + 1, own + 2};
    for (int i = 0; i < 3; ++i) {
      for (int col : cols) {
        const double v = m * c.jacobian(i, col);
        M(i, col) += v;
        M(col, i) += v;
      }
      QT[i] -= m * c.bias_acceleration[i];
    }
    for (int a = 0; a < 6; ++a) {
      const int i = cols[a];
      const Vec3 ji = m * c.jacobian.col(i);
      for (int b = 0; b <= a; ++b) {
        const int j = cols[b];
        const double v = ji.dot(c.jacobian.col(j));
        M(i, j) += v;
        if (i != j) M(j, i) += v;
      }
      QT[i] -= ji.dot(c.bias_acceleration);
    }
    add_rotational(s);
  }
}

Vec12 gravity_force(const BodyKinematics& k, double gravity) {
  Vec12 Q = Vec12::Zero();
  const BodyGeometry& g = k.geometry();
  for (int s = 0; s < kSegments; ++s)
    Q.noalias() += g.mass[s] * gravity * k.cg(static_cast<Segment>(s)).jacobian.row(2).transpose();
  return Q;
}

double SegmentEnergy::total() const {
  double t = 0.0;
  for (int s = 0; s < kSegments; ++s) t += translational[s] + rotational[s];
  return t;
}

SegmentEnergy kinetic_energy(const BodyKinematics& k) {
  SegmentEnergy e;
  const BodyGeometry& g = k.geometry();
  for (int s = 0; s < kSegments; ++s) {
    const Segment seg = static_cast<Segment>(s);
    e.translational[s] = 0.5 * g.mass[s] * k.cg(seg).velocity.squaredNorm();
    const Vec3& a = k.frame(seg).alpha;
    e.rotational[s] = 0.5 * a.dot(g.inertia[s].asDiagonal() * a);
  }
  return e;
}

}  // namespace hsri3d
