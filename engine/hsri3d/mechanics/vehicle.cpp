#include "hsri3d/mechanics/vehicle.h"

#include <cstring>

namespace hsri3d {

VehicleMotion::VehicleMotion(const Model& m) {
  const auto& ic = m.initial;
  for (int i = 0; i < 3; ++i) {
    sigma0_[i] = ic.vehicle_position[i];
    sigma_dot0_[i] = ic.vehicle_velocity[i];
    sigma0_[3 + i] = ic.vehicle_angles[i];
    sigma_dot0_[3 + i] = ic.vehicle_rates[i];
  }
  for (int i = 0; i < 6; ++i) {
    Table& tab = tables_[i];
    // Tables 1-3 in g-units (1 g = 386.4 in/s^2), 4-6 in deg/s^2; times the U-card modifier.
    tab.scale = (i < 3 ? kStandardGravity : kDegree) * m.profile_modifiers[i];
    const auto& pts = m.acceleration_tables[i].points;
    double v = 0.0, x = 0.0;
    for (size_t k = 0; k + 1 < pts.size(); ++k) {
      Segment s;
      s.t0 = pts[k].first;
      s.t1 = pts[k + 1].first;
      s.a0 = pts[k].second;
      const double dt = s.t1 - s.t0;
      s.slope = dt > 0.0 ? (pts[k + 1].second - pts[k].second) / dt : 0.0;
      s.v0 = v;
      s.x0 = x;
      // exact integrals of a linear acceleration over the segment
      x += v * dt + s.a0 * dt * dt / 2.0 + s.slope * dt * dt * dt / 6.0;
      v += s.a0 * dt + s.slope * dt * dt / 2.0;
      tab.segments.push_back(s);
    }
    if (pts.size() == 1)
      tab.segments.push_back({pts[0].first, pts[0].first, pts[0].second, 0, 0, 0});
  }
}

void VehicleMotion::integrate(int i, double t, double& a, double& v, double& x) const {
  const Table& tab = tables_[i];
  a = v = x = 0.0;
  if (tab.segments.empty()) return;
  // Before the first point the first value holds from t = 0; beyond the last, the last value.
  const Segment* s = &tab.segments.front();
  for (const Segment& c : tab.segments) {
    if (t >= c.t0) s = &c;
  }
  double tau = t - s->t0;
  double v0 = s->v0, x0 = s->x0, a0 = s->a0, slope = s->slope;
  if (t < s->t0) {  // before the table starts (first time > 0): constant first value
    tau = t;
    v0 = x0 = 0.0;
    slope = 0.0;
  } else if (t > s->t1) {  // after the last point: hold the last value
    const double d = s->t1 - s->t0;
    x0 = s->x0 + s->v0 * d + s->a0 * d * d / 2.0 + s->slope * d * d * d / 6.0;
    v0 = s->v0 + s->a0 * d + s->slope * d * d / 2.0;
    a0 = s->a0 + s->slope * d;
    slope = 0.0;
    tau = t - s->t1;
  }
  a = (a0 + slope * tau) * tab.scale;
  v = (v0 + a0 * tau + slope * tau * tau / 2.0) * tab.scale;
  x = (x0 + v0 * tau + a0 * tau * tau / 2.0 + slope * tau * tau * tau / 6.0) * tab.scale;
}

VehicleState VehicleMotion::at(double t) const {
  VehicleState s;
  update(t, s, false);
  return s;
}

bool VehicleMotion::update(double t, VehicleState& s, bool s_is_earlier) const {
  std::array<double, 6> sigma, sigma_dot, sigma_ddot;
  for (int i = 0; i < 6; ++i) {
    double a, v, x;
    integrate(i, t, a, v, x);
    sigma_ddot[i] = a;
    sigma_dot[i] = sigma_dot0_[i] + v;
    sigma[i] = sigma0_[i] + sigma_dot0_[i] * t + x;
  }
  // Bit for bit, not ==: -0 and +0 are different inputs of the sines (and NaN is no match).
  constexpr size_t kAngular = 3 * sizeof(double);
  const bool same_rotation = s_is_earlier && std::memcmp(&sigma[3], &s.sigma[3], kAngular) == 0 &&
                             std::memcmp(&sigma_dot[3], &s.sigma_dot[3], kAngular) == 0 &&
                             std::memcmp(&sigma_ddot[3], &s.sigma_ddot[3], kAngular) == 0;
  s.sigma = sigma;
  s.sigma_dot = sigma_dot;
  s.sigma_ddot = sigma_ddot;
  s.position = Vec3(sigma[0], sigma[1], sigma[2]);
  s.velocity = Vec3(sigma_dot[0], sigma_dot[1], sigma_dot[2]);
  s.acceleration = Vec3(sigma_ddot[0], sigma_ddot[1], sigma_ddot[2]);
  if (same_rotation) return false;
  const Vec3 rates(sigma_dot[3], sigma_dot[4], sigma_dot[5]);
  const Vec3 acc(sigma_ddot[3], sigma_ddot[4], sigma_ddot[5]);
  set_euler_frame(sigma[3], sigma[4], sigma[5], s.frame);
  const Mat3 AT = s.frame.A.transpose();
  s.omega = AT * (s.frame.E * rates);
  // The rate term from the frame's sines and cosines of pitch and roll, not found again.
  s.omega_dot = AT * (s.frame.E * acc + euler_rate_bias(s.frame, rates));
  return true;
}

}  // namespace hsri3d
