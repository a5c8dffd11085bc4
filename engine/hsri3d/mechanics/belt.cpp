// Belt segments of report 2.6: anchored to the vehicle, pinned to the torso.
#include <algorithm>
#include <cmath>

#include "hsri3d/mechanics/force_elements.h"

namespace hsri3d {

double belt_length(const BeltSegment& b, const BodyKinematics& body, const VehicleState& v) {
  // (2.6.3)-(2.6.5)
  const Vec3 anchor = v.point(b.anchor_v);
  const Vec3 attach = body.point(Segment::Torso, b.attachment_b).position;
  return (attach - anchor).norm();
}

void set_belt_direction_angles(BeltState& st) {
  if (!st.used || st.length <= 0.0) return;
  const Vec3 u = (st.attachment - st.anchor) / st.length;
  for (int i = 0; i < 3; ++i) st.direction_angles[i] = std::acos(std::clamp(u[i], -1.0, 1.0));
}

void add_belt_forces(const Model& m, const ForceContext& ctx,
                     const std::array<double, kBeltSegments>& initial_length,
                     const BeltMemories& last, BeltMemories& next, Vec12& Q,
                     std::array<BeltState, kBeltSegments>& out,
                     std::vector<int>& negative_set_warnings) {
  const bool record = ctx.record;
  if (record) {
    next = last;
    negative_set_warnings.clear();
  }
  DebugSink* dbg = ctx.debug;
  Vec12 QB = Vec12::Zero();
  for (int n = 0; n < kBeltSegments; ++n) {
    const BeltSegment& b = m.belts[n];
    BeltState& st = out[n];
    st = BeltState{};
    if (!b.used) continue;
    st.used = true;
    st.anchor = ctx.vehicle.point(b.anchor_v);
    // The attachment's position and velocity; its Jacobian is not formed (Q below is J^T F).
    const BodyKinematics::Motion p = ctx.body.motion(Segment::Torso, b.attachment_b);
    st.attachment = p.position;
    const Vec3 d = p.position - st.anchor;
    st.length = d.norm();
    if (st.length <= 0.0) continue;
    const Vec3 u = d / st.length;
    // (2.6.1) with the slack lengthening the effective belt: delta = l(t) - l(0) - slack
    // (NOTES.md: a positive slack delays loading, a negative one preloads).
    st.deflection = st.length - initial_length[n] - b.slack;
    // (2.6.10): body motion through the lever arms plus the anchor's motion with the vehicle.
    st.rate = u.dot(p.velocity - ctx.vehicle.point_velocity(st.anchor));
    const LoadDeflectionResult r =
        load_deflection(b.law, last[n], st.deflection, st.rate, ctx.literal_negative_force_rule);
    if (record) {
      next[n] = r.next;
      if (r.negative_permanent_deformation) negative_set_warnings.push_back(n + 1);
    }
    st.force = r.force;
    // The belt pulls the attachment toward the anchor: Q = -F d l / d z, d l / dz = u^T J (2.6.6).
    if (st.force != 0.0)
      ctx.body.add_generalized_force(Segment::Torso, b.attachment_b, -st.force * u, QB);
    if (dbg && dbg->on(1, 1))
      dbg->line(1, n + 1,
                {p.position.x(), p.position.y(), p.position.z(), st.anchor.x(), st.anchor.y(),
                 st.anchor.z()});
    if (dbg && dbg->on(1, 2)) {
      // BX BY BZ BXD BYD BZD: components of anchor -> attachment and their rates
      const Vec3 dd = p.velocity - ctx.vehicle.point_velocity(st.anchor);
      dbg->line(1, n + 1, {d.x(), d.y(), d.z(), dd.x(), dd.y(), dd.z()});
    }
    if (dbg) {
      const Vec12 lever =  // d l / d z (2.6.6)
          ctx.body.point(Segment::Torso, b.attachment_b).jacobian.transpose() * u;
      if (dbg->on(1, 3)) dbg->line(1, n + 1, lever.data(), kDof);
      if (dbg->on(2, 1)) dbg->line(2, n + 1, {st.deflection, st.rate, st.force});
      if (dbg->on(2, 3)) dbg->line(2, n + 1, lever.data(), 6);  // PDB(J,1..6)
    }
  }
  Q += QB;
  if (dbg && dbg->on(2, 2)) dbg->line(2, -1, QB.data(), kDof);
}

}  // namespace hsri3d
