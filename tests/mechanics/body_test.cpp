// The mass matrix and velocity-product terms against an independent computation of the kinetic
// energy written straight from the report: positions (2.3.10), angular velocities (2.3.5),
// energies (2.3.4) and (2.3.7). Velocities come from forward-mode differentiation (dual numbers)
// of the positions, so T(z, zd) is exact; M is read off T by polarization (T is quadratic in zd)
// and Q_T from Lagrange's equation by central differences in z.
#include "hsri3d/mechanics/body.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace hsri3d {
namespace {

struct Dual {
  double v = 0.0, d = 0.0;
};
Dual operator+(Dual a, Dual b) { return {a.v + b.v, a.d + b.d}; }
Dual operator-(Dual a, Dual b) { return {a.v - b.v, a.d - b.d}; }
Dual operator*(Dual a, Dual b) { return {a.v * b.v, a.d * b.v + a.v * b.d}; }
Dual operator*(double a, Dual b) { return {a * b.v, a * b.d}; }
Dual sin(Dual a) { return {std::sin(a.v), std::cos(a.v) * a.d}; }
Dual cos(Dual a) { return {std::cos(a.v), -std::sin(a.v) * a.d}; }

BodyGeometry sample_geometry() {
  // The report's sample dummy (Table 9).
  BodyGeometry g;
  g.rho1 = 11.5;
  g.rho2 = 6.0;
  g.rho3 = 8.375;
  g.rho4 = 11.75;
  g.mass = {0.234, 0.0408, 0.13};
  g.inertia = {Vec3(12.78, 11.5, 3.65), Vec3(0.3672, 0.442, 0.221), Vec3(1.572, 2.59, 3.54)};
  return g;
}

// Kinetic energy, independent of the engine: (2.3.10) for the positions.
double kinetic_energy_report(const BodyGeometry& g, const Vec12& z, const Vec12& zd) {
  Dual q[12];
  for (int i = 0; i < 12; ++i) q[i] = {z[i], zd[i]};
  auto k_vector = [&](int s, Dual out[3]) {  // k_n: third row of (2.3.3)
    Dual ps = q[3 + 3 * s], th = q[4 + 3 * s], ph = q[5 + 3 * s];
    out[0] = cos(ps) * sin(th) * cos(ph) + sin(ps) * sin(ph);
    out[1] = sin(ps) * sin(th) * cos(ph) - cos(ps) * sin(ph);
    out[2] = cos(th) * cos(ph);
  };
  Dual k1[3], k2[3];
  k_vector(0, k1);
  k_vector(1, k2);
  Dual ps3 = q[9], th3 = q[10];
  Dual i3[3] = {cos(ps3) * cos(th3), sin(ps3) * cos(th3), Dual{0, 0} - sin(th3)};
  Dual R[3][3];
  for (int c = 0; c < 3; ++c) {
    R[0][c] = q[c];
    R[1][c] = q[c] - g.rho1 * k1[c] - g.rho2 * k2[c];
    R[2][c] = q[c] + g.rho3 * k1[c] + g.rho4 * i3[c];
  }
  double T = 0.0;
  for (int s = 0; s < 3; ++s) {
    const double v2 = R[s][0].d * R[s][0].d + R[s][1].d * R[s][1].d + R[s][2].d * R[s][2].d;
    T += 0.5 * g.mass[s] * v2;
    // (2.3.5)
    const double th = z[4 + 3 * s], ph = z[5 + 3 * s];
    const double psd = zd[3 + 3 * s], thd = zd[4 + 3 * s], phd = zd[5 + 3 * s];
    const double a1 = phd - psd * std::sin(th);
    const double a2 = psd * std::sin(ph) * std::cos(th) + thd * std::cos(ph);
    const double a3 = psd * std::cos(ph) * std::cos(th) - thd * std::sin(ph);
    T += 0.5 * (g.inertia[s][0] * a1 * a1 + g.inertia[s][1] * a2 * a2 + g.inertia[s][2] * a3 * a3);
  }
  return T;
}

Vec12 unit(int i) {
  Vec12 e = Vec12::Zero();
  e[i] = 1.0;
  return e;
}

// p = dT/dzd, exact by polarization of the quadratic form.
Vec12 momentum(const BodyGeometry& g, const Vec12& z, const Vec12& zd) {
  Vec12 p;
  const double T0 = kinetic_energy_report(g, z, zd);
  for (int i = 0; i < 12; ++i)
    p[i] = kinetic_energy_report(g, z, zd + unit(i)) - T0 - kinetic_energy_report(g, z, unit(i));
  return p;
}

void random_state(std::mt19937& rng, Vec12& z, Vec12& zd) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 3; ++i) z[i] = 20.0 * u(rng);
  for (int i = 3; i < 12; ++i) z[i] = 1.2 * u(rng);  // pitch well away from 90 degrees
  for (int i = 0; i < 3; ++i) zd[i] = 300.0 * u(rng);
  for (int i = 3; i < 12; ++i) zd[i] = 20.0 * u(rng);
}

TEST(BodyKinematics, InitialPositionsOfTheSampleRun) {
  // Table 9: torso c.g. (19.40, 0, 18.00) pitch 20, head pitch -15, legs pitch 7 degrees give
  // head (17.02, 1.40), legs (33.93, 24.44) and the hip at (22.26, 25.87) (Table 13).
  const BodyGeometry g = sample_geometry();
  Vec12 z = Vec12::Zero();
  z.head<3>() = Vec3(19.4, 0.0, 18.0);
  z[4] = 20.0 * kDegree;
  z[7] = -15.0 * kDegree;
  z[10] = 7.0 * kDegree;
  const BodyKinematics k(g, z, Vec12::Zero());
  EXPECT_NEAR(k.cg(Segment::Head).position.x(), 17.02, 0.005);
  EXPECT_NEAR(k.cg(Segment::Head).position.z(), 1.40, 0.005);
  EXPECT_NEAR(k.cg(Segment::Legs).position.x(), 33.93, 0.005);
  EXPECT_NEAR(k.cg(Segment::Legs).position.z(), 24.44, 0.005);
  EXPECT_NEAR(k.hip().x(), 22.26, 0.005);
  EXPECT_NEAR(k.hip().z(), 25.87, 0.005);
}

TEST(BodyKinematics, MassMatrixIsTheHessianOfKineticEnergy) {
  const BodyGeometry g = sample_geometry();
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    Vec12 z, zd;
    random_state(rng, z, zd);
    const BodyKinematics k(g, z, zd);
    Mat12 M;
    Vec12 QT;
    mass_matrix_and_velocity_terms(k, M, QT);
    for (int i = 0; i < 12; ++i)
      for (int j = 0; j < 12; ++j) {
        const double Tij = kinetic_energy_report(g, z, unit(i) + unit(j));
        const double Mij =
            Tij - kinetic_energy_report(g, z, unit(i)) - kinetic_energy_report(g, z, unit(j));
        EXPECT_NEAR(M(i, j), Mij, 1e-10 * (1.0 + std::abs(Mij))) << i << "," << j;
      }
    // and the engine's own energy agrees with the report's formulas
    EXPECT_NEAR(kinetic_energy(k).total(), kinetic_energy_report(g, z, zd),
                1e-10 * kinetic_energy_report(g, z, zd));
  }
}

TEST(BodyKinematics, VelocityTermsSatisfyLagrangesEquation) {
  // d/dt(dT/dzd) - dT/dz = M zdd - Q_T; at zdd = 0:  -Q_T = (dp/dz) zd - dT/dz.
  const BodyGeometry g = sample_geometry();
  std::mt19937 rng(11);
  const double h = 1e-5;
  for (int trial = 0; trial < 10; ++trial) {
    Vec12 z, zd;
    random_state(rng, z, zd);
    const BodyKinematics k(g, z, zd);
    Mat12 M;
    Vec12 QT;
    mass_matrix_and_velocity_terms(k, M, QT);
    const Vec12 pdot = (momentum(g, z + h * zd, zd) - momentum(g, z - h * zd, zd)) / (2 * h);
    Vec12 dTdz;
    for (int i = 0; i < 12; ++i)
      dTdz[i] = (kinetic_energy_report(g, z + h * unit(i), zd) -
                 kinetic_energy_report(g, z - h * unit(i), zd)) /
                (2 * h);
    const Vec12 expected = dTdz - pdot;
    const double scale = 1.0 + expected.cwiseAbs().maxCoeff();
    for (int i = 0; i < 12; ++i) EXPECT_NEAR(QT[i], expected[i], 1e-6 * scale) << "index " << i;
  }
}

TEST(BodyKinematics, GravityIsMinusTheGradientOfPotential) {
  // V = -g sum m_n z_n (K points down).
  const BodyGeometry g = sample_geometry();
  std::mt19937 rng(3);
  Vec12 z, zd;
  random_state(rng, z, zd);
  const double gravity = 386.4, h = 1e-6;
  auto V = [&](const Vec12& zz) {
    const BodyKinematics k(g, zz, Vec12::Zero());
    double v = 0.0;
    for (int s = 0; s < 3; ++s)
      v -= gravity * g.mass[s] * k.cg(static_cast<Segment>(s)).position.z();
    return v;
  };
  const BodyKinematics k(g, z, zd);
  const Vec12 QG = gravity_force(k, gravity);
  for (int i = 0; i < 12; ++i) {
    const double dV = (V(z + h * unit(i)) - V(z - h * unit(i))) / (2 * h);
    EXPECT_NEAR(QG[i], -dV, 1e-6 * (1.0 + std::abs(dV))) << i;
  }
  // Translational rows: the total weight (156.5 lb for the sample dummy) acts along K.
  EXPECT_NEAR(QG[2], gravity * (0.234 + 0.0408 + 0.13), 1e-12);
}

TEST(BodyKinematics, PointJacobianAndBiasMatchFiniteDifferences) {
  // A point fixed in a segment: position derivative and the velocity-product acceleration.
  const BodyGeometry g = sample_geometry();
  std::mt19937 rng(5);
  Vec12 z, zd;
  random_state(rng, z, zd);
  const Vec3 r_b(1.0, -2.0, 3.0);
  const double h = 1e-5;
  for (int s = 0; s < 3; ++s) {
    const Segment seg = static_cast<Segment>(s);
    const BodyKinematics k(g, z, zd);
    const PointKinematics p = k.point(seg, r_b);
    // velocity as the derivative of the position along the motion
    const Vec3 xp = BodyKinematics(g, z + h * zd, zd).point(seg, r_b).position;
    const Vec3 xm = BodyKinematics(g, z - h * zd, zd).point(seg, r_b).position;
    EXPECT_LT((p.velocity - (xp - xm) / (2 * h)).norm(), 1e-5 * (1 + p.velocity.norm()));
    // acceleration at zdd = 0: second derivative of the position along the motion
    const Vec3 x0 = p.position;
    const Vec3 acc = (xp - 2 * x0 + xm) / (h * h);
    EXPECT_LT((p.bias_acceleration - acc).norm(), 1e-3 * (1 + p.bias_acceleration.norm()));
  }
}

TEST(BodyKinematics, ForcesSummedPerSegmentGiveTheirGeneralizedForce) {
  // Forces at points of every segment: their generalized force formed once from the sums
  // (SegmentForceSums) against the sum of J^T F point by point (add_generalized_force) and
  // against J^T F with the Jacobian of point(); the same to rounding.
  const BodyGeometry g = sample_geometry();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  Vec12 z, zd;
  random_state(rng, z, zd);
  const BodyKinematics k(g, z, zd);
  SegmentForceSums sums;
  Vec12 point_by_point = Vec12::Zero(), by_jacobian = Vec12::Zero(), summed = Vec12::Zero();
  for (int n = 0; n < 12; ++n) {
    const Segment seg = static_cast<Segment>(n % 3);
    const Vec3 r_b(u(rng), u(rng), u(rng)), F(100 * u(rng), 100 * u(rng), 100 * u(rng));
    sums.add(seg, r_b, F);
    k.add_generalized_force(seg, r_b, F, point_by_point);
    by_jacobian += k.point(seg, r_b).jacobian.transpose() * F;
  }
  sums.add_to(k, summed);
  const double scale = point_by_point.norm();
  ASSERT_GT(scale, 1e3);
  EXPECT_LT((summed - point_by_point).norm(), 1e-13 * scale);
  EXPECT_LT((summed - by_jacobian).norm(), 1e-13 * scale);
  // No force added: nothing added.
  Vec12 none = Vec12::Zero();
  SegmentForceSums{}.add_to(k, none);
  EXPECT_EQ(none, Vec12::Zero());
}

}  // namespace
}  // namespace hsri3d
