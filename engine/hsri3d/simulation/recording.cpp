#include "hsri3d/simulation/recording.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace hsri3d {

PrintPoint print_point(const ThreeSegmentOccupant& occupant, const Evaluation& ev) {
  PrintPoint p;
  p.time = ev.t;
  const VehicleState& v = ev.vehicle;
  p.vehicle.displacement = v.sigma;
  p.vehicle.velocity = v.sigma_dot;
  p.vehicle.acceleration = v.sigma_ddot;
  const BodyKinematics body(occupant.geometry(), ev.z, ev.zd);
  for (int s = 0; s < kSegments; ++s) {
    const Segment seg = static_cast<Segment>(s);
    const PointKinematics& c = body.cg(seg);
    SegmentKinematics& k = p.segments[s];
    k.position = c.position;
    k.position_v = v.to_vehicle(c.position);
    k.velocity = c.velocity;
    k.acceleration = ev.cg_acceleration[s];
    const int a = angle_index(seg);
    k.angles = ev.z.segment<3>(a);
    k.angle_rates = ev.zd.segment<3>(a);
    k.angle_accelerations = ev.zdd.segment<3>(a);
    const SegmentFrame& f = body.frame(seg);
    k.angular_velocity_b = f.alpha;
    k.angular_acceleration_b = ev.angular_acceleration_b[s];
  }
  p.belts = ev.belts;
  for (auto& b : p.belts) set_belt_direction_angles(b);
  p.joints = ev.joints;
  p.hip_position_v = v.to_vehicle(body.hip());
  p.interactions = ev.contacts.interactions;
  const SegmentEnergy e = kinetic_energy(body);
  p.energy.translational = e.translational;
  p.energy.rotational = e.rotational;
  return p;
}

StepSample step_sample(const ThreeSegmentOccupant& occupant, const Evaluation& ev) {
  StepSample s;
  s.time = ev.t;
  // Everything from the evaluation itself: at every established step the body's kinematics
  // would otherwise be built again.
  const int head = static_cast<int>(Segment::Head), torso = static_cast<int>(Segment::Torso);
  s.head_acceleration = ev.cg_acceleration[head];
  s.head_acceleration_b = ev.orientation[head] * s.head_acceleration;
  s.chest_acceleration_b = ev.orientation[torso] * ev.cg_acceleration[torso];
  s.head_angular_acceleration_b = ev.angular_acceleration_b[head];
  s.head_angle_accelerations = ev.zdd.segment<3>(angle_index(Segment::Head));
  s.ellipsoid_force = ev.contacts.ellipsoid_force;
  const int chest_ellipsoid = occupant.model().designations.chest;
  s.chest_force = (chest_ellipsoid >= 1 && chest_ellipsoid <= kMaxEllipsoids)
                      ? ev.contacts.ellipsoid_force[chest_ellipsoid - 1]
                      : 0.0;
  for (int n = 0; n < kBeltSegments; ++n) s.belt_force[n] = ev.belts[n].force;
  s.relative_angles[0] = ev.joints[0].relative_angles;
  s.relative_angles[1] = ev.joints[1].relative_angles;
  return s;
}

void take_new_warnings(const Evaluation& ev, OccupantState& state,
                       std::vector<RunMessage>& messages) {
  // Warnings in the report's words, once per interaction.
  for (const auto& [e, c] : ev.contacts.negative_set_warnings) {
    if (std::find(state.warned_interactions.begin(), state.warned_interactions.end(),
                  std::make_pair(e, c)) != state.warned_interactions.end())
      continue;
    state.warned_interactions.emplace_back(e, c);
    messages.push_back({RunMessage::Kind::Warning, ev.t,
                        fmt::format("NEGATIVE PERMANENT DEFORMATION PREDICTED. CHECK INPUT FOR "
                                    "INDEX {:5d}{:5d}",
                                    e, c)});
  }
  for (int b : ev.belt_warnings) {
    if (std::find(state.warned_belts.begin(), state.warned_belts.end(), b) !=
        state.warned_belts.end())
      continue;
    state.warned_belts.push_back(b);
    messages.push_back({RunMessage::Kind::Warning, ev.t,
                        fmt::format("NEGATIVE PERMANENT DEFORMATION PREDICTED. CHECK INPUT FOR "
                                    "INDEX {:5d}{:5d}",
                                    b, 26)});
  }
}

}  // namespace hsri3d
