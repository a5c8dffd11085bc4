#pragma once
// Numbers that cannot become NaN or infinite unnoticed (docs/reliability.md). Every established
// step is checked here before it is recorded: the generalized coordinates, velocities and
// accelerations, and every quantity the step's StepSample and PrintPoint carry into the outputs.
// The first one that is not finite stops the run with the fatal error STATE NOT FINITE
// (model/run_error.h) at the step where it happened; the run keeps what it established before
// (run.h), so no output file is ever given a NaN or an infinity. The right-hand side checks its
// own result (require_finite_accelerations, model/run_error.h), so that a trial evaluation that
// overflows names the force element at fault.

#include <fmt/format.h>

#include <cmath>
#include <type_traits>

#include "hsri3d/model/run_error.h"
#include "hsri3d/simulation/time_history.h"

namespace hsri3d {

namespace finite_check {

// The check of a step that passes, which is nearly every step: v * 0 summed over every value
// is 0 when all are finite and NaN as soon as one is not (inf * 0 and NaN * 0 are NaN, and NaN
// stays NaN in a sum), with no branch per value. Only a step that fails is looked at again
// with a Finder, for the name of its first quantity that is not finite. A fifth of what the
// Finder costs a step (about 2000 instructions, most of them branches at print points).
class AllFinite {
 public:
  bool found() const { return false; }
  void value(double v, std::string_view = {}, std::string_view = {}, int = 0) { sum_ += v * 0.0; }
  template <typename V>
  void vector(const V& v, std::string_view = {}, std::string_view = {}) {
    for (int i = 0; i < static_cast<int>(v.size()); ++i) sum_ += v[i] * 0.0;
  }
  bool all_finite() const { return sum_ == 0.0; }

 private:
  double sum_ = 0.0;
};

// add(f, ...) visits every quantity of a step sample or a print point in the order of their
// names, for a Finder (the first that is not finite, named) or an AllFinite (whether all are).
template <typename F>
void add(F& f, const StepSample& s) {
  f.value(s.time, "STEP TIME");
  f.vector(s.head_acceleration, "HEAD ACCELERATION");
  f.vector(s.head_acceleration_b, "HEAD ACCELERATION (HEAD AXES)");
  f.vector(s.chest_acceleration_b, "CHEST ACCELERATION (TORSO AXES)");
  f.vector(s.head_angular_acceleration_b, "HEAD ANGULAR ACCELERATION");
  f.vector(s.head_angle_accelerations, "HEAD EULER ANGLE ACCELERATION");
  f.value(s.chest_force, "CHEST FORCE");
  f.vector(s.ellipsoid_force, "ELLIPSOID FORCE");
  f.vector(s.belt_force, "BELT FORCE");
  f.vector(s.relative_angles[0], "NECK RELATIVE ANGLE");
  f.vector(s.relative_angles[1], "HIP RELATIVE ANGLE");
}

template <typename F>
void add(F& f, const PrintPoint& p) {
  f.value(p.time, "PRINT TIME");
  f.vector(p.vehicle.displacement, "VEHICLE DISPLACEMENT");
  f.vector(p.vehicle.velocity, "VEHICLE VELOCITY");
  f.vector(p.vehicle.acceleration, "VEHICLE ACCELERATION");
  for (int s = 0; s < kSegments && !f.found(); ++s) {
    const SegmentKinematics& k = p.segments[s];
    const char* seg = segment_name(static_cast<Segment>(s));
    f.vector(k.position_v, seg, " POSITION (VEHICLE)");
    f.vector(k.position, seg, " POSITION");
    f.vector(k.velocity, seg, " VELOCITY");
    f.vector(k.acceleration, seg, " ACCELERATION");
    f.vector(k.angles, seg, " ANGLE");
    f.vector(k.angle_rates, seg, " ANGLE RATE");
    f.vector(k.angle_accelerations, seg, " ANGLE ACCELERATION");
    f.vector(k.angular_velocity_b, seg, " ANGULAR VELOCITY");
    f.vector(k.angular_acceleration_b, seg, " ANGULAR ACCELERATION");
  }
  for (int b = 0; b < kBeltSegments && !f.found(); ++b) {
    const BeltState& s = p.belts[b];
    static constexpr const char* belt_names[kBeltSegments] = {"BELT 1", "BELT 2", "BELT 3",
                                                              "BELT 4"};
    const char* belt = belt_names[b];
    f.value(s.force, belt, " FORCE");
    f.value(s.deflection, belt, " DEFLECTION");
    f.value(s.rate, belt, " RATE");
    f.value(s.length, belt, " LENGTH");
    f.vector(s.direction_angles, belt, " DIRECTION ANGLE");
    f.vector(s.anchor, belt, " ANCHOR");
    f.vector(s.attachment, belt, " ATTACHMENT");
  }
  for (int j = 0; j < 2 && !f.found(); ++j) {
    const JointState& s = p.joints[j];
    const char* joint = j == 0 ? "NECK" : "HIP";
    f.vector(s.relative_angles, joint, " RELATIVE ANGLE");
    f.vector(s.relative_rates, joint, " RELATIVE RATE");
    f.vector(s.elastic_moment, joint, " ELASTIC MOMENT");
    f.vector(s.stop_moment, joint, " STOP MOMENT");
  }
  f.vector(p.hip_position_v, "HIP POSITION (VEHICLE)");
  for (const InteractionState& i : p.interactions) {
    const double values[] = {i.force,     i.deflection,    i.rate,       i.impact_x,
                             i.impact_y,  i.effectiveness, i.point.x(),  i.point.y(),
                             i.point.z(), i.normal.x(),    i.normal.y(), i.normal.z()};
    if constexpr (std::is_same_v<F, Finder>) {
      for (double v : values)
        if (!std::isfinite(v)) {
          f.value(v, fmt::format("ELLIPSOID {} CONTACT {} INTERACTION", i.ellipsoid, i.contact));
          return;
        }
    } else {
      for (double v : values) f.value(v);
    }
  }
  f.vector(p.energy.translational, "TRANSLATIONAL KINETIC ENERGY");
  f.vector(p.energy.rotational, "ROTATIONAL KINETIC ENERGY");
}

}  // namespace finite_check

// The check of one established step, before anything of it is recorded: its state (z, zd, zdd)
// and what it gives the outputs (the step sample; the print point when the step is on a print
// time, else nullptr). Throws NonFiniteStateError naming the first quantity that is not finite.
template <typename V>
void require_finite_step(double t, const V& z, const V& zd, const V& zdd, const StepSample& sample,
                         const PrintPoint* point) {
  auto visit = [&](auto& f) {
    f.value(t, "TIME");
    f.vector(z, "GENERALIZED COORDINATE");
    f.vector(zd, "GENERALIZED VELOCITY");
    f.vector(zdd, "GENERALIZED ACCELERATION");
    finite_check::add(f, sample);
    if (point) finite_check::add(f, *point);
  };
  finite_check::AllFinite all;
  visit(all);
  if (all.all_finite()) return;
  finite_check::Finder f;
  visit(f);
  if (f.found()) throw NonFiniteStateError(t, f.first());
}

}  // namespace hsri3d
