#pragma once
// A hand-built run for the injury tests: every channel is a sum of triangles whose knots fall on
// the 0.5 ms step grid, so the piecewise-linear channel is the triangle itself and crossings
// follow from similar triangles. Used by tests/injury and by the printed pages' test in
// tests/output.

#include "hsri3d/simulation/time_history.h"

namespace hsri3d::injury_test {

inline constexpr double g = kStandardGravity;

// Triangle of height A on [t0, t1] peaking at tp.
inline double tri(double t, double t0, double tp, double t1, double A) {
  if (t <= t0 || t >= t1) return 0.0;
  return t <= tp ? A * (t - t0) / (tp - t0) : A * (t1 - t) / (t1 - tp);
}

inline Model test_model() {
  Model m;
  m.title = "INJURY TEST RUN";
  m.ellipsoids[0].present = true;
  m.ellipsoids[0].number = 1;
  m.ellipsoids[0].name = "CHEST";
  m.ellipsoids[2].present = true;
  m.ellipsoids[2].number = 3;
  m.ellipsoids[2].name = "KNEE";
  m.ellipsoids[2].segment = Segment::Legs;
  for (int c = 0; c < 2; ++c) {
    m.contacts[c].present = true;
    m.contacts[c].number = c + 1;
  }
  m.designations.seat_back = 1;
  m.designations.seat_cushion = 2;
  m.designations.chest = 1;
  m.designations.knee = 3;
  for (auto& b : m.belts) b.defined = b.used = true;
  m.belts[3].tolerance = 800.0;  // right lap belt: its own M field 8 tolerance
  m.tolerances.severity_index = 100.0;
  m.probabilities.given = true;
  m.probabilities.p = {0.39, 0.292, 0.046};
  m.probabilities.names = {"    FRONT COLLISION     ", " RIGHT FRONT PASSENGER  ",
                           "SHOULDER & LAP BELT USE "};
  return m;
}

// Steps every 0.5 ms from 0 to 0.1 s; print points every 5 ms (copied from the steps).
inline RunResult test_run() {
  RunResult r;
  r.model = test_model();
  for (int k = 0; k <= 200; ++k) {
    const double t = 0.0005 * k;
    StepSample s;
    s.time = t;
    // head lateral: 60 g at 20 ms (10-30 ms) and 50 g at 55 ms (50-60 ms)
    const double side = tri(t, 0.010, 0.020, 0.030, 60.0) + tri(t, 0.050, 0.055, 0.060, 50.0);
    s.head_acceleration_b = Vec3(0.0, side * g, 0.0);
    s.head_acceleration = s.head_acceleration_b;
    // chest: -30 g A-P throughout, S-I 30 g at 70 ms (65-75 ms)
    s.chest_acceleration_b = Vec3(-30.0 * g, 0.0, tri(t, 0.065, 0.070, 0.075, 30.0) * g);
    // knee 1600 lb from 80 to 90 ms with 0.5 ms ramps
    s.ellipsoid_force[2] = tri(t, 0.0795, 0.080, 0.0805, 1600.0) +
                           (t >= 0.0805 && t <= 0.0895 ? 1600.0 : 0.0) +
                           tri(t, 0.0895, 0.090, 0.0905, 1600.0);
    s.belt_force = {tri(t, 0.03, 0.05, 0.07, 1000.0), tri(t, 0.03, 0.05, 0.07, 900.0),
                    tri(t, 0.03, 0.05, 0.07, 1000.0), tri(t, 0.03, 0.05, 0.07, 1000.0)};
    // (StepSample::relative_angles is not zeroed by its initializer: Eigen leaves Vec3 unset)
    s.relative_angles = {Vec3::Zero(), Vec3::Zero()};
    // neck pitch -35 deg, down to -75 deg at 40 ms (30-50 ms)
    s.relative_angles[0] = Vec3(0.0, (-35.0 - tri(t, 0.030, 0.040, 0.050, 40.0)) * kDegree, 0.0);
    r.steps.push_back(s);
    if (k % 10 == 0) {
      PrintPoint p;
      p.time = t;
      r.points.push_back(p);
    }
  }
  r.completed = true;
  r.stop_time = 0.1;
  return r;
}

}  // namespace hsri3d::injury_test
