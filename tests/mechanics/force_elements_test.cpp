// Each force element against a hand-computed case, and the vehicle motion against exact
// integrals of its piecewise-linear pulse.
#include "hsri3d/mechanics/force_elements.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "hsri3d/mechanics/body.h"
#include "hsri3d/mechanics/load_deflection.h"
#include "hsri3d/mechanics/vehicle.h"

namespace hsri3d {
namespace {

using Phase = LoadDeflectionMemory::Phase;

LoadDeflectionLaw law(double k1, double k2 = 0, double k3 = 0, double c = 0, double fmax = 0,
                      double D = 0) {
  LoadDeflectionLaw l;
  l.k1 = k1;
  l.k2 = k2;
  l.k3 = k3;
  l.damping = c;
  l.fmax = fmax;
  l.unloading_slope = D;
  return l;
}

TEST(LoadDeflection, CubicSpringOfTheSeatCushion) {
  // Seat cushion of the sample deck at the hip's initial deflection (Table 14: 38 lb at 0.15):
  // 250*0.15 + 5.31*0.15^2 + 1.57*0.15^3 = 37.5 + 0.119475 + 0.00529875 = 37.62477375 lb.
  const auto r = load_deflection(law(250, 5.31, 1.57, 1.0), {}, 0.15, 0.0, false);
  EXPECT_NEAR(r.force, 37.62477375, 1e-12);
}

TEST(LoadDeflection, DampingRampsInOverTheFirstInch) {
  // c = 2 lb s/in at 10 in/s: K = 0.25 at 0.25 in (damping 5 lb), 1 beyond one inch (20 lb).
  EXPECT_NEAR(load_deflection(law(0, 0, 0, 2.0), {}, 0.25, 10.0, false).force, 5.0, 1e-12);
  EXPECT_NEAR(load_deflection(law(0, 0, 0, 2.0), {}, 1.5, 10.0, false).force, 20.0, 1e-12);
  // delta_0 = 0.1 rad for angular features
  auto a = law(0, 0, 0, 2.0);
  a.damping_full_on = 0.1;
  EXPECT_NEAR(load_deflection(a, {}, 0.05, 10.0, false).force, 10.0, 1e-12);
}

TEST(LoadDeflection, NegativeForceIsClippedAndTheSetKeptByDefault) {
  // k1 = 0.1 and c = 1 (the sample deck's edge surfaces): at 18 in unloading at 5 in/s the
  // sum 1.8 - 5 < 0 is clipped to zero.
  const auto def = load_deflection(law(0.1, 0, 0, 1.0), {}, 18.0, -5.0, false);
  EXPECT_EQ(def.force, 0.0);
  EXPECT_EQ(def.next.permanent_set, 0.0);
  // The literal rule of 2.4 adds the deflection to the permanent set ...
  const auto lit = load_deflection(law(0.1, 0, 0, 1.0), {}, 18.0, -5.0, true);
  EXPECT_EQ(lit.force, 0.0);
  EXPECT_EQ(lit.next.permanent_set, 18.0);
  // ... and the deflection must then exceed it before any force is computed.
  EXPECT_EQ(load_deflection(law(0.1, 0, 0, 1.0), lit.next, 17.0, 0.0, true).force, 0.0);
  EXPECT_NEAR(load_deflection(law(0.1, 0, 0, 1.0), lit.next, 19.0, 0.0, true).force, 0.1, 1e-12);
}

TEST(LoadDeflection, SaturationUnloadingAndPermanentSet) {
  // The right shoulder belt of the sample: k1 = 350, F_max = 500, D = 350.
  const auto L = law(350, 0, 0, 0, 500, 350);
  auto r = load_deflection(L, {}, 1.0, 1.0, false);  // 350 lb: below F_max
  EXPECT_NEAR(r.force, 350.0, 1e-12);
  EXPECT_EQ(r.next.phase, Phase::Loading);
  r = load_deflection(L, r.next, 2.0, 1.0, false);  // 700 > 500: saturates
  EXPECT_EQ(r.force, 500.0);
  EXPECT_EQ(r.next.phase, Phase::Saturated);
  r = load_deflection(L, r.next, 2.5, 1.0, false);  // held while the deflection grows
  EXPECT_EQ(r.force, 500.0);
  // unloading from omega = 2.5: eps' = 2.5 - 500/350; F = 350 (2.4 - eps')
  r = load_deflection(L, r.next, 2.4, -1.0, false);
  const double eps = 2.5 - 500.0 / 350.0;
  EXPECT_NEAR(r.force, 350.0 * (2.4 - eps), 1e-9);
  EXPECT_EQ(r.next.phase, Phase::Unloading);
  // complete unloading adds eps' to the permanent set
  r = load_deflection(L, r.next, 1.0, -1.0, false);
  EXPECT_EQ(r.force, 0.0);
  EXPECT_NEAR(r.next.permanent_set, eps, 1e-12);
  // reloading by the ordinary law from the new origin
  r = load_deflection(L, r.next, 1.5, 1.0, false);
  EXPECT_NEAR(r.force, 350.0 * (1.5 - eps), 1e-9);
}

TEST(LoadDeflection, ReloadingFromPartialUnloadingIncludesDamping) {
  const auto L = law(350, 0, 0, 1.0, 500, 350);
  LoadDeflectionMemory m;
  m.phase = Phase::Unloading;
  m.unloading_zero = 1.0;
  m.turning_point = 1.0 + 500.0 / 350.0;
  // rate turns positive at 2.0: ordinary law from 1.0 with damping K = 1 (1 in beyond origin)
  const auto r = load_deflection(L, m, 2.0, 30.0, false);
  EXPECT_NEAR(r.force, 350.0 * 1.0 + 30.0, 1e-9);
  EXPECT_NEAR(r.next.permanent_set, 1.0, 1e-12);
}

TEST(LoadDeflection, NegativePermanentDeformationIsPredicted) {
  // Too shallow an unloading slope: eps' = 0.6 - 500/100 < 0 (warning of Table 19).
  const auto L = law(1000, 0, 0, 0, 500, 100);
  auto r = load_deflection(L, {}, 0.6, 1.0, false);
  ASSERT_EQ(r.next.phase, Phase::Saturated);
  r = load_deflection(L, r.next, 0.59, -1.0, false);
  EXPECT_TRUE(r.negative_permanent_deformation);
  EXPECT_EQ(r.next.unloading_zero, 0.0);
}

TEST(Contact, EdgeEffectivenessFactor) {
  // (2.5.2): 1 in the middle, 1/2 on an edge, 0 beyond lambda outside, linear between.
  EXPECT_EQ(edge_effectiveness(0.5, 0.5, 0.3), 1.0);
  EXPECT_EQ(edge_effectiveness(0.0, 0.5, 0.3), 0.5);
  EXPECT_EQ(edge_effectiveness(1.0, 1.0, 0.3), 0.25);
  EXPECT_EQ(edge_effectiveness(-0.3, 0.5, 0.3), 0.0);
  EXPECT_NEAR(edge_effectiveness(0.15, 0.5, 0.3), 0.75, 1e-15);
  EXPECT_NEAR(edge_effectiveness(1.15, 0.85, 0.3), 0.25 * 0.75, 1e-15);
}

// A body for the contact and belt cases: only the torso carries anything.
BodyGeometry simple_geometry() {
  BodyGeometry g;
  g.rho1 = 10;
  g.rho2 = 5;
  g.rho3 = 8;
  g.rho4 = 10;
  g.mass = {1, 1, 1};
  g.inertia = {Vec3(1, 1, 1), Vec3(1, 1, 1), Vec3(1, 1, 1)};
  return g;
}

Model floor_model(Vec3 center_b) {
  // A horizontal floor at z = 10 (vehicle system; z points down), seen from the origin above
  // it (J field 3 > 0), and a sphere of radius 2 on the torso.
  Model m;
  auto& c = m.contacts[0];
  c.present = true;
  c.number = 1;
  c.origin_in_front = true;
  c.law = law(100, 0, 0, 2.0);
  c.penetration_limit = 5.0;
  c.edge_constant = 0.25;
  CornerKeyframe kf;
  kf.corners_v = {Vec3(-50, -50, 10), Vec3(50, -50, 10), Vec3(-50, 50, 10)};
  c.keyframes.push_back(kf);
  auto& e = m.ellipsoids[0];
  e.present = true;
  e.number = 1;
  e.segment = Segment::Torso;
  e.center_b = center_b;
  e.semiaxes = Vec3(2, 2, 2);
  return m;
}

TEST(Contact, SphereOnAFloorHandComputed) {
  // Sphere centre 3 in forward of the torso c.g. at (0, 0, 8.5): lowest point z = 10.5, so
  // delta = 0.5 in; moving down at 10 in/s: rate 10 in/s, damping K = 0.5 -> 0.5*2*10 = 10 lb;
  // force 100*0.5 + 10 = 60 lb upward (-z). Generalized forces: Q_z = -60; for the torso pitch
  // the point (3,0,0) moves by d(3 i1)/dtheta = (0,0,-3) at theta = 0: Q_theta = (-60)(-3) = 180.
  const Model m = floor_model(Vec3(3, 0, 0));
  const BodyGeometry g = simple_geometry();
  Vec12 z = Vec12::Zero(), zd = Vec12::Zero();
  z[2] = 8.5;
  zd[2] = 10.0;
  const BodyKinematics body(g, z, zd);
  const VehicleMotion vm(m);
  const VehicleState v = vm.at(0.0);
  const ForceContext ctx{0.0, body, v, false, nullptr};
  InteractionMemories last(1), next(1);
  Vec12 Q = Vec12::Zero();
  ContactOutcome out;
  add_contact_forces(m, ctx, last, next, Q, out);
  ASSERT_EQ(out.interactions.size(), 1u);
  const auto& i = out.interactions[0];
  EXPECT_NEAR(i.deflection, 0.5, 1e-12);
  EXPECT_NEAR(i.rate, 10.0, 1e-12);
  EXPECT_NEAR(i.force, 60.0, 1e-12);
  EXPECT_NEAR(i.impact_x, 53.0, 1e-9);  // 3 in forward of the corner's x = -50
  EXPECT_NEAR(i.impact_y, 50.0, 1e-9);
  EXPECT_NEAR(Q[2], -60.0, 1e-9);
  EXPECT_NEAR(Q[4], 180.0, 1e-9);
  EXPECT_NEAR(Q[0], 0.0, 1e-12);
  EXPECT_TRUE(next[0].touching);
  EXPECT_FALSE(next[0].from_behind);
}

TEST(Contact, FirstDeflectionBeyondThePenetrationLimitMeansFromBehind) {
  // Centre 3 in below the floor: delta = 5.0 + ... = 2 + 3 = 5 > limit 4.9 -> no force.
  Model m = floor_model(Vec3::Zero());
  m.contacts[0].penetration_limit = 4.9;
  const BodyGeometry g = simple_geometry();
  Vec12 z = Vec12::Zero();
  z[2] = 13.0;
  const BodyKinematics body(g, z, Vec12::Zero());
  const VehicleState v = VehicleMotion(m).at(0.0);
  const ForceContext ctx{0.0, body, v, false, nullptr};
  InteractionMemories last(1), next(1);
  Vec12 Q = Vec12::Zero();
  ContactOutcome out;
  add_contact_forces(m, ctx, last, next, Q, out);
  ASSERT_EQ(out.interactions.size(), 1u);
  EXPECT_NEAR(out.interactions[0].deflection, 5.0, 1e-12);
  EXPECT_EQ(out.interactions[0].force, 0.0);
  EXPECT_TRUE(next[0].from_behind);
  EXPECT_EQ(Q.norm(), 0.0);
  // the same deflection reached gradually (touching before) produces force
  last[0].touching = true;
  add_contact_forces(m, ctx, last, next, Q, out);
  EXPECT_NEAR(out.interactions[0].force, 500.0, 1e-9);
}

TEST(Contact, CornerMotionIsPiecewiseLinearWithRampedRates) {
  ContactSurface c;
  CornerKeyframe a, b, d;
  a.time = 0.0;
  a.corners_v = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  b = a;
  b.time = 0.1;
  for (auto& p : b.corners_v) p += Vec3(1, 0, 0);  // 10 in/s forward
  d = b;
  d.time = 0.2;  // then at rest
  c.keyframes = {a, b, d};
  std::array<Vec3, 3> pos, rate;
  corner_motion(c, 0.05, pos, rate, 0.1);
  EXPECT_NEAR(pos[0].x(), 0.5, 1e-12);
  EXPECT_NEAR(rate[0].x(), 10.0, 1e-12);
  // 0.105: a quarter... halfway into the 0.01 s ramp from 10 to 0 in/s
  corner_motion(c, 0.105, pos, rate, 0.1);
  EXPECT_NEAR(pos[0].x(), 1.0, 1e-12);
  EXPECT_NEAR(rate[0].x(), 5.0, 1e-9);
  corner_motion(c, 0.15, pos, rate, 0.1);
  EXPECT_NEAR(rate[0].x(), 0.0, 1e-12);
}

// A vehicle that does not rotate keeps its frame bit for bit, so a placement made at one time is
// moved to another (move_surfaces): the same numbers, to the bit, as a placement made anew, for
// a surface fixed in the vehicle and for one whose corners move (placed anew).
TEST(Contact, SurfacesMovedWithTheVehicleAreThosePlacedAnew) {
  Model m = floor_model(Vec3::Zero());
  m.initial.vehicle_velocity = Vec3(536.1, 0, 0);
  m.acceleration_tables[0].points = {{0, 0}, {0.01, -30}, {0.1, -20}, {0.2, 0}};
  auto& moving = m.contacts[1];
  moving = m.contacts[0];
  moving.number = 2;
  CornerKeyframe later = moving.keyframes.front();
  later.time = 0.05;
  for (auto& p : later.corners_v) p += Vec3(2, 0, -1);
  moving.keyframes.push_back(later);
  const VehicleMotion vm(m);
  const VehicleState v0 = vm.at(0.013), v1 = vm.at(0.0371);
  ASSERT_EQ(v0.frame.A, v1.frame.A);
  ASSERT_NE(v0.position, v1.position);
  SurfacePlacements moved, anew;
  place_surfaces(m, v0, 0.013, moved);
  move_surfaces(m, v1, 0.0371, moved);
  place_surfaces(m, v1, 0.0371, anew);
  for (int k : {0, 1}) {
    const SurfacePlacement &a = moved[k], &b = anew[k];
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(a.corners[i], b.corners[i]) << k;
      EXPECT_EQ(a.corner_offsets[i], b.corner_offsets[i]) << k;
      EXPECT_EQ(a.corner_rates_v[i], b.corner_rates_v[i]) << k;
    }
    EXPECT_EQ(a.normal, b.normal);
    EXPECT_EQ(a.edge1, b.edge1);
    EXPECT_EQ(a.edge2, b.edge2);
    EXPECT_EQ(a.g11, b.g11);
    EXPECT_EQ(a.g12, b.g12);
    EXPECT_EQ(a.g22, b.g22);
    EXPECT_EQ(a.inverse_det, b.inverse_det);
    EXPECT_EQ(a.side1, b.side1);
    EXPECT_EQ(a.corners_move, b.corners_move);
  }
  EXPECT_TRUE(anew[1].corners_move);
  EXPECT_NE(anew[1].corners[0], anew[0].corners[0]);  // the moving one has moved
}

TEST(Belt, StretchedSegmentHandComputed) {
  // Anchor at the vehicle origin, attachment at the torso c.g.; the belt was 9 in long at t = 0
  // and is 10 in now with slack 0.5: delta = 10 - 9 - 0.5 = 0.5 in, rate 2 in/s, damping
  // K = 0.5 -> 0.5*1*2 = 1 lb; force 100*0.5 + 1 = 51 lb pulling the torso back: Q_x = -51.
  Model m;
  auto& b = m.belts[0];
  b.defined = b.used = true;
  b.anchor_v = Vec3::Zero();
  b.attachment_b = Vec3::Zero();
  b.law = law(100, 0, 0, 1.0);
  b.slack = 0.5;
  const BodyGeometry g = simple_geometry();
  Vec12 z = Vec12::Zero(), zd = Vec12::Zero();
  z[0] = 10.0;
  zd[0] = 2.0;
  const BodyKinematics body(g, z, zd);
  const VehicleState v = VehicleMotion(m).at(0.0);
  const ForceContext ctx{0.0, body, v, false, nullptr};
  BeltMemories last{}, next{};
  std::array<BeltState, kBeltSegments> out;
  std::vector<int> warn;
  Vec12 Q = Vec12::Zero();
  add_belt_forces(m, ctx, {9.0, 0, 0, 0}, last, next, Q, out, warn);
  EXPECT_NEAR(out[0].deflection, 0.5, 1e-12);
  EXPECT_NEAR(out[0].rate, 2.0, 1e-12);
  EXPECT_NEAR(out[0].force, 51.0, 1e-12);
  EXPECT_NEAR(Q[0], -51.0, 1e-12);
  EXPECT_EQ(out[0].direction_angles[1], 0.0);  // found at print points only
  set_belt_direction_angles(out[0]);
  EXPECT_NEAR(out[0].direction_angles[0], 0.0, 1e-7);
  EXPECT_NEAR(out[0].direction_angles[1], kPi / 2, 1e-12);
  EXPECT_FALSE(out[1].used);
}

TEST(Joint, RelativeAnglesAndLeverArms) {
  // Relative angles of head and legs to the torso, and their lever arms against central
  // differences of the angles.
  const BodyGeometry g = simple_geometry();
  Vec12 z;
  z << 1, 2, 3, 0.2, 0.3, -0.1, 0.5, -0.4, 0.2, -0.3, 0.6, 0.1;
  const double h = 1e-6;
  for (Segment s : {Segment::Head, Segment::Legs}) {
    const RelativeAngles ra = relative_angles(BodyKinematics(g, z, Vec12::Zero()), s);
    for (int k = 0; k < kDof; ++k) {
      Vec12 zp = z, zm = z;
      zp[k] += h;
      zm[k] -= h;
      const Vec3 d = (relative_angles(BodyKinematics(g, zp, Vec12::Zero()), s).angles -
                      relative_angles(BodyKinematics(g, zm, Vec12::Zero()), s).angles) /
                     (2 * h);
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(ra.lever_arms(j, k), d[j], 1e-7) << k;
    }
  }
  // In pure pitch the relative pitch is the difference of pitches (Table 13: -35 = -15 - 20).
  Vec12 p = Vec12::Zero();
  p[4] = 20 * kDegree;
  p[7] = -15 * kDegree;
  EXPECT_NEAR(relative_angles(BodyKinematics(g, p, Vec12::Zero()), Segment::Head).angles[1],
              -35 * kDegree, 1e-12);
}

TEST(Joint, ElasticAndStopMomentsHandComputed) {
  // Head pitched forward 80 degrees relative to the torso, lower stop at 70 degrees:
  // elastic moment 600 * (80 - 35) deg = 600 * 0.785398 = 471.24 in lb (restoring, positive);
  // stop moment 150000 * 10 deg = 26179.94 in lb (no damping at rest).
  Model m;
  m.joints[0].elastic = Vec3(600, 600, 600);
  m.joints[0].pitch_lower_stop_k = 150000;
  m.joints[0].pitch_lower_angle = 70 * kDegree;
  m.joints[0].pitch_upper_stop_k = 150000;
  m.joints[0].pitch_upper_angle = 70 * kDegree;
  m.joints[0].damping = Vec3(2, 2, 2);
  const BodyGeometry g = simple_geometry();
  Vec12 z = Vec12::Zero();
  z[7] = -80 * kDegree;
  const BodyKinematics body(g, z, Vec12::Zero());
  const VehicleState v = VehicleMotion(m).at(0.0);
  const ForceContext ctx{0.0, body, v, false, nullptr};
  std::array<JointState, 2> out;
  Vec12 Q = Vec12::Zero();
  add_joint_forces(m, ctx, {Vec3(0, -35 * kDegree, 0), Vec3::Zero()}, Q, out);
  EXPECT_NEAR(out[0].elastic_moment[1], 600 * 45 * kDegree, 1e-9);
  EXPECT_NEAR(out[0].stop_moment[1], 150000 * 10 * kDegree, 1e-7);
  // The generalized force on the head pitch is the total moment times d(dtheta)/d(theta2) = 1,
  // and the torso pitch feels the reaction.
  const double total = 600 * 45 * kDegree + 150000 * 10 * kDegree;
  EXPECT_NEAR(Q[7], total, 1e-6);
  EXPECT_NEAR(Q[4], -total, 1e-6);
  // Opening the joint (rate away from the stop) with damping: never pulls.
  Vec12 zd = Vec12::Zero();
  zd[7] = 1e5;  // huge rate back toward the stop angle
  const BodyKinematics moving(g, z, zd);
  const ForceContext ctx2{0.0, moving, v, false, nullptr};
  add_joint_forces(m, ctx2, {Vec3(0, -35 * kDegree, 0), Vec3::Zero()}, Q, out);
  EXPECT_EQ(out[0].stop_moment[1], 0.0);
}

TEST(Vehicle, ExactIntegrationOfTheSamplePulse) {
  // Table 1 of the sample deck; Table 10 prints x and velocity. Over each linear segment the
  // displacement is a cubic: at 0.0025 s (first ramp to -30.021 g):
  // v = 536.1 + 0.5 * (-30.021 * 386.4) * 0.0025 = 536.1 - 14.50..., x = 536.1 t + a t^2 / 6.
  Model m;
  m.initial.vehicle_velocity = Vec3(536.1, 0, 0);
  m.acceleration_tables[0].points = {
      {0, 0},         {.0025, -30.021}, {.005, -10},    {.01, -40.114}, {.015, -10}, {.02, 0},
      {.025, -12.94}, {.07, -14.959},   {.09, -22.981}, {.1, 0},        {.5, 0}};
  const VehicleMotion vm(m);
  const double a1 = -30.021 * 386.4, t1 = 0.0025;
  VehicleState s = vm.at(t1);
  EXPECT_NEAR(s.sigma_dot[0], 536.1 + 0.5 * a1 * t1, 1e-9);
  EXPECT_NEAR(s.sigma[0], 536.1 * t1 + a1 * t1 * t1 / 6.0, 1e-12);
  // Table 10 as printed
  EXPECT_NEAR(vm.at(0.005).sigma_dot[0], 502.27, 0.005);
  EXPECT_NEAR(vm.at(0.005).sigma[0], 2.60, 0.005);
  EXPECT_NEAR(vm.at(0.05).sigma_dot[0], 252.87, 0.005);
  EXPECT_NEAR(vm.at(0.1).sigma_dot[0], -50.26, 0.005);
  EXPECT_NEAR(vm.at(0.2).sigma[0], 19.09, 0.005);
  EXPECT_NEAR(vm.at(0.01).sigma_ddot[0] / 386.4, -40.114, 1e-12);
  // the U-card modifier scales the table (a modifier of 0 zeroes it)
  m.profile_modifiers[0] = 0.5;
  EXPECT_NEAR(VehicleMotion(m).at(0.01).sigma_ddot[0] / 386.4, -20.057, 1e-12);
}

TEST(Vehicle, AngularTablesGiveEulerAngleAccelerations) {
  // A constant yaw acceleration of 100 deg/s^2: yaw = 50 t^2 deg; the vehicle's inertial
  // angular velocity is about K.
  Model m;
  m.acceleration_tables[3].points = {{0, 100}, {1, 100}};
  const VehicleState s = VehicleMotion(m).at(0.5);
  EXPECT_NEAR(s.sigma[3], 50 * 0.25 * kDegree, 1e-12);
  EXPECT_NEAR(s.omega.z(), 50 * kDegree, 1e-12);
  EXPECT_NEAR(s.omega_dot.z(), 100 * kDegree, 1e-12);
}

// Every member of two vehicle states, bit for bit (a VehicleState is doubles alone, without
// padding: one memcmp sees them all, the signs of zeros included).
void expect_same_bits(const VehicleState& a, const VehicleState& b) {
  static_assert(sizeof(VehicleState) % sizeof(double) == 0);
  EXPECT_EQ(0, std::memcmp(&a, &b, sizeof(VehicleState)))
      << "sigma[4] " << a.sigma[4] << " " << b.sigma[4] << ", A(0,0) " << a.frame.A(0, 0) << " "
      << b.frame.A(0, 0);
}

// VehicleMotion::update keeps an earlier state's rotation when the nine angular values are the
// same: for a vehicle that translates only (tilted at a fixed angle, with the sample pulse), the
// state updated from one time to the next is bit for bit the state found anew.
TEST(Vehicle, UpdateKeepsTheRotationOfAVehicleThatDoesNotRotate) {
  Model m;
  m.initial.vehicle_velocity = Vec3(536.1, 0, 0);
  m.initial.vehicle_angles = Vec3(0.1, -0.2, 0.3);
  m.acceleration_tables[0].points = {{0, 0}, {.0025, -30.021}, {.1, 0}};
  m.acceleration_tables[4].points = {{0, 0}, {1, 0}};
  m.profile_modifiers[4] = -1.0;  // a zero table times a negative modifier: -0, every time
  const VehicleMotion vm(m);
  VehicleState s = vm.at(0.0);
  for (double t : {0.001, 0.0025, 0.05, 0.3}) {
    EXPECT_FALSE(vm.update(t, s, true)) << t;
    expect_same_bits(s, vm.at(t));
  }
  // Not an earlier state: the rotation is found, whatever `s` held.
  VehicleState fresh;
  EXPECT_TRUE(vm.update(0.05, fresh, false));
  expect_same_bits(fresh, vm.at(0.05));
}

// A vehicle that rotates has its rotation found again at every new time, and an angle that
// changes only from +0 to -0 (a different input of the sines) counts as a change.
TEST(Vehicle, UpdateFindsTheRotationOfAVehicleThatRotates) {
  Model m;
  m.acceleration_tables[3].points = {{0, 100}, {1, 100}};
  const VehicleMotion vm(m);
  VehicleState s = vm.at(0.1);
  for (double t : {0.2, 0.25, 0.7}) {
    EXPECT_TRUE(vm.update(t, s, true)) << t;
    expect_same_bits(s, vm.at(t));
  }
  VehicleState zero = VehicleMotion(Model{}).at(0.0);
  ASSERT_FALSE(std::signbit(zero.sigma[4]));
  zero.sigma[4] = -0.0;
  EXPECT_TRUE(VehicleMotion(Model{}).update(0.0, zero, true));
  EXPECT_FALSE(std::signbit(zero.sigma[4]));
}

}  // namespace
}  // namespace hsri3d
