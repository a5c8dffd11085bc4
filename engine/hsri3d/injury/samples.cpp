#include <algorithm>
#include <cmath>

#include "hsri3d/injury/injury.h"
#include "hsri3d/injury/sample_channels.h"
#include "hsri3d/mechanics/rotation.h"

namespace hsri3d {

namespace injury {

Series channel(const std::vector<StepSample>& s, const Extract& f) {
  Series out;
  out.t.reserve(s.size());
  out.x.reserve(s.size());
  for (const auto& p : s) {
    out.t.push_back(p.time);
    out.x.push_back(f(p));
  }
  return out;
}

Series resultant(const std::vector<StepSample>& s, const std::function<Vec3(const StepSample&)>& v,
                 double scale, int cfc, double step) {
  std::array<Series, 3> c;
  for (int i = 0; i < 3; ++i) {
    c[i] = channel(s, [&](const StepSample& p) { return v(p)[i] * scale; });
    // The three components share their times, so their uniform step too: found once.
    if (i == 0 && cfc != 0 && step == 0.0 && c[0].size() >= 2) step = uniform_step(c[0], cfc);
    c[i] = injury::filter_series(c[i], cfc, step);
  }
  Series r;
  r.t = c[0].t;
  r.x.resize(r.t.size());
  for (std::size_t k = 0; k < r.t.size(); ++k)
    r.x[k] = std::sqrt(c[0].x[k] * c[0].x[k] + c[1].x[k] * c[1].x[k] + c[2].x[k] * c[2].x[k]);
  return r;
}

Series scalar(const std::vector<StepSample>& s, const Extract& f, int cfc, double step) {
  return injury::filter_series(channel(s, f), cfc, step);
}

std::string belt_label(int b) {
  const std::string n = belt_name(b);
  return n.size() >= 4 && n.compare(n.size() - 4, 4, "BELT") == 0 ? n : n + " BELT";
}

}  // namespace injury

StepSample sample_from_print_point(const Model& model, const PrintPoint& p) {
  StepSample s;
  s.time = p.time;
  const auto& torso = p.segments[static_cast<int>(Segment::Torso)];
  const auto& head = p.segments[static_cast<int>(Segment::Head)];
  s.head_acceleration = head.acceleration;
  s.head_acceleration_b = euler_matrix(head.angles) * head.acceleration;
  s.chest_acceleration_b = euler_matrix(torso.angles) * torso.acceleration;
  s.head_angular_acceleration_b = head.angular_acceleration_b;
  s.head_angle_accelerations = head.angle_accelerations;
  for (const auto& i : p.interactions)
    if (i.ellipsoid >= 1 && i.ellipsoid <= kMaxEllipsoids)
      s.ellipsoid_force[i.ellipsoid - 1] += i.force;
  const int chest = model.designations.chest;
  s.chest_force = chest >= 1 && chest <= kMaxEllipsoids ? s.ellipsoid_force[chest - 1] : 0.0;
  for (int b = 0; b < kBeltSegments; ++b) s.belt_force[b] = p.belts[b].force;
  for (int j = 0; j < 2; ++j) s.relative_angles[j] = p.joints[j].relative_angles;
  return s;
}

std::vector<StepSample> injury_samples(const RunResult& run, InjuryBasis basis) {
  std::vector<StepSample> made;
  const std::vector<StepSample>& s = injury_samples(run, basis, made);
  if (&s == &made) return made;
  return s;
}

const std::vector<StepSample>& injury_samples(const RunResult& run, InjuryBasis basis,
                                              std::vector<StepSample>& out) {
  if (basis == InjuryBasis::Steps && !run.steps.empty()) return run.steps;
  out.clear();
  out.reserve(run.points.size());
  for (const auto& p : run.points) {
    // the step sample recorded at this print time, when the run has one
    auto it = std::lower_bound(run.steps.begin(), run.steps.end(), p.time - 1e-9,
                               [](const StepSample& s, double t) { return s.time < t; });
    if (it != run.steps.end() && std::abs(it->time - p.time) <= 1e-9)
      out.push_back(*it);
    else
      out.push_back(sample_from_print_point(run.model, p));
  }
  return out;
}

}  // namespace hsri3d
