#include "hsri3d/mechanics/body.h"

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
    const Vec3 angles = z.segment<3>(i);
    const Vec3 rates = zd.segment<3>(i);
    SegmentFrame& f = frames_[s];
    f.euler = euler_frame(angles);
    f.alpha = f.euler.E * rates;
    f.omega = f.euler.A.transpose() * f.alpha;
    f.alpha_bias = euler_rate_bias(f.euler, rates);
    f.omega_bias = f.euler.A.transpose() * f.alpha_bias;
  }
  cg_[0] = chain_point(Segment::Torso);
  cg_[1] = chain_point(Segment::Head);
  cg_[2] = chain_point(Segment::Legs);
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
  // The c.g.'s terms are added in the same order as chain_point() adds them, so the result is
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
  const int i = static_cast<int>(s);
  Q.noalias() += cg_[i].jacobian.transpose() * F;
  const SegmentFrame& f = frames_[i];
  const int c = angle_index(s);
  for (int j = 0; j < 3; ++j) Q[c + j] += (f.euler.dA[j].transpose() * r_b).dot(F);
}

PointKinematics BodyKinematics::chain_point(Segment s) const {
  PointKinematics p;
  p.position = z_.head<3>();
  p.jacobian.block<3, 3>(0, 0).setIdentity();
  // (2.3.9): the chain from the torso c.g. to the segment's c.g.
  switch (s) {
    case Segment::Torso:
      break;
    case Segment::Head:
      add_term(p, Segment::Torso, Vec3(0, 0, -g_.rho1));
      add_term(p, Segment::Head, Vec3(0, 0, -g_.rho2));
      break;
    case Segment::Legs:
      add_term(p, Segment::Torso, Vec3(0, 0, g_.rho3));
      add_term(p, Segment::Legs, Vec3(g_.rho4, 0, 0));
      break;
  }
  p.velocity = p.jacobian * zd_;
  return p;
}

Vec3 BodyKinematics::neck() const {
  return z_.head<3>() + to_inertial(Segment::Torso, Vec3(0, 0, -g_.rho1));
}

Vec3 BodyKinematics::hip() const {
  return z_.head<3>() + to_inertial(Segment::Torso, Vec3(0, 0, g_.rho3));
}

namespace {

// The columns of z a segment's c.g. depends on (2.3.9): the torso position and angles, and the
// segment's own angles (head, legs). The other columns of its Jacobian are zero.
struct Columns {
  std::array<int, 9> index{};
  int count = 0;
};
Columns cg_columns(Segment s) {
  Columns c;
  for (int i = 0; i < 6; ++i) c.index[c.count++] = i;
  if (s != Segment::Torso)
    for (int j = 0; j < 3; ++j) c.index[c.count++] = angle_index(s) + j;
  return c;
}

}  // namespace

void mass_matrix_and_velocity_terms(const BodyKinematics& k, Mat12& M, Vec12& QT) {
  M.setZero();
  QT.setZero();
  const BodyGeometry& g = k.geometry();
  for (int s = 0; s < kSegments; ++s) {
    const Segment seg = static_cast<Segment>(s);
    const PointKinematics& c = k.cg(seg);
    const double m = g.mass[s];
    // translational part of T (2.3.7): m J^T J and -m J^T b over the columns J has (a product
    // of the 3 x 12 Jacobian with itself would be mostly zeros).
    const Columns cols = cg_columns(seg);
    for (int a = 0; a < cols.count; ++a) {
      const int i = cols.index[a];
      const Vec3 ji = m * c.jacobian.col(i);
      for (int b = 0; b <= a; ++b) {
        const int j = cols.index[b];
        const double v = ji.dot(c.jacobian.col(j));
        M(i, j) += v;
        if (i != j) M(j, i) += v;
      }
      QT[i] -= ji.dot(c.bias_acceleration);
    }
    // rotational part of T (2.3.4): alpha = E * rates
    const SegmentFrame& f = k.frame(seg);
    const Mat3 I = g.inertia[s].asDiagonal();
    const int a = angle_index(seg);
    M.block<3, 3>(a, a).noalias() += f.euler.E.transpose() * I * f.euler.E;
    const Vec3 euler_eq = I * f.alpha_bias + f.alpha.cross(I * f.alpha);
    QT.segment<3>(a).noalias() -= f.euler.E.transpose() * euler_eq;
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
