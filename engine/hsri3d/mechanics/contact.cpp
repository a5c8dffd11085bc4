// Contacts of report 2.5: each ellipsoid against each parallelogram contact surface.
#include <algorithm>
#include <cmath>
#include <utility>

#include "hsri3d/mechanics/force_elements.h"

namespace hsri3d {

void corner_motion(const ContactSurface& c, double t, std::array<Vec3, 3>& corners_v,
                   std::array<Vec3, 3>& rates_v, double ramp_fraction) {
  const auto& kf = c.keyframes;
  for (auto& r : rates_v) r.setZero();
  if (kf.empty()) {
    for (auto& p : corners_v) p.setZero();
    return;
  }
  if (kf.size() == 1 || t <= kf.front().time) {
    corners_v = kf.front().corners_v;
    return;
  }
  if (t >= kf.back().time) {
    corners_v = kf.back().corners_v;
    return;
  }
  size_t k = 0;
  while (k + 2 < kf.size() && t >= kf[k + 1].time) ++k;
  const double t0 = kf[k].time, t1 = kf[k + 1].time;
  const double f = (t - t0) / (t1 - t0);
  // Each of the nine corner coordinates is piecewise linear in time (Figure 13).
  for (int i = 0; i < 3; ++i) {
    corners_v[i] = kf[k].corners_v[i] + f * (kf[k + 1].corners_v[i] - kf[k].corners_v[i]);
    const Vec3 rate = (kf[k + 1].corners_v[i] - kf[k].corners_v[i]) / (t1 - t0);
    Vec3 prev = Vec3::Zero();
    if (k > 0) prev = (kf[k].corners_v[i] - kf[k - 1].corners_v[i]) / (kf[k].time - kf[k - 1].time);
    // The rate steps at each time point; a ramp over the first part of the segment makes it
    // continuous (the report's TPC).
    const double ramp = ramp_fraction * (t1 - t0);
    const double w = ramp > 0.0 ? std::min(1.0, (t - t0) / ramp) : 1.0;
    rates_v[i] = prev + w * (rate - prev);
  }
}

SurfacePlacement place_surface(const ContactSurface& c, const VehicleState& v, double t) {
  SurfacePlacement s;
  std::array<Vec3, 3> corners_v;
  corner_motion(c, t, corners_v, s.corner_rates_v);
  for (int i = 0; i < 3; ++i) {
    s.corner_offsets[i] = v.offset(corners_v[i]);
    s.corners[i] = v.position + s.corner_offsets[i];  // v.point(corners_v[i])
  }
  // Plane coefficients in the vehicle system (2.5.8): normal (p, q, r) = (P2-P1) x (P3-P1).
  const Vec3 e1v = corners_v[1] - corners_v[0];
  const Vec3 e2v = corners_v[2] - corners_v[0];
  Vec3 nv = e1v.cross(e2v);
  const double len = nv.norm();
  if (len > 0.0) nv /= len;
  // Front side: the user says whether the origin lies in front of (J field 3 > 0) or behind
  // the surface. The side is judged in the vehicle system, from the vehicle origin (at t = 0 of
  // the usual deck the vehicle and inertial origins coincide); docs/mechanics.md.
  const double origin_side = -nv.dot(corners_v[0]);  // signed distance of the origin
  if ((origin_side > 0.0) != c.origin_in_front) nv = -nv;
  const Mat3 AT = v.frame.A.transpose();
  s.normal = AT * nv;
  s.edge1 = AT * e1v;
  s.edge2 = AT * e2v;
  s.g11 = s.edge1.squaredNorm();
  s.g12 = s.edge1.dot(s.edge2);
  s.g22 = s.edge2.squaredNorm();
  s.det = s.g11 * s.g22 - s.g12 * s.g12;
  s.inverse_det = s.det != 0.0 ? 1.0 / s.det : 0.0;  // a degenerate surface: X = Y = 0
  s.side1 = std::sqrt(s.g11);
  s.side2 = std::sqrt(s.g22);
  s.edge_slope = 0.5 / c.edge_constant;
  s.corners_move = false;
  for (const Vec3& r : s.corner_rates_v) s.corners_move = s.corners_move || !r.isZero(0.0);
  return s;
}

ContactPairs ContactPairs::of(const Model& m) {
  ContactPairs p;
  for (int e = 0; e < kMaxEllipsoids; ++e) {
    p.first[e] = static_cast<int>(p.pairs.size());
    if (!m.ellipsoids[e].present) continue;
    for (int k = 0; k < kMaxContacts; ++k)
      if (m.contacts[k].present && m.inhibition(e + 1, k + 1) >= 0) p.pairs.push_back({e, k});
  }
  p.first[kMaxEllipsoids] = static_cast<int>(p.pairs.size());
  return p;
}

void place_surfaces(const Model& m, const VehicleState& v, double t, SurfacePlacements& placed) {
  for (int k = 0; k < kMaxContacts; ++k)
    if (m.contacts[k].present) placed[k] = place_surface(m.contacts[k], v, t);
}

void move_surfaces(const Model& m, const VehicleState& v, double t, SurfacePlacements& placed) {
  for (int k = 0; k < kMaxContacts; ++k) {
    const ContactSurface& c = m.contacts[k];
    if (!c.present) continue;
    if (c.keyframes.size() > 1) {
      placed[k] = place_surface(c, v, t);
      continue;
    }
    // One time point (or none): the same corners in the vehicle at every time, rates zero; the
    // plane's normal, edges and metric follow from them and the vehicle's frame, which is the
    // same, and so do the corners' offsets from the vehicle's origin. Only the corners' inertial
    // places move, with the vehicle's origin.
    SurfacePlacement& s = placed[k];
    for (int i = 0; i < 3; ++i) s.corners[i] = v.position + s.corner_offsets[i];
  }
}

void add_contact_forces(const Model& m, const ForceContext& ctx, const InteractionMemories& last,
                        InteractionMemories& next, Vec12& Q, ContactOutcome& out) {
  const ContactPairs pairs = ContactPairs::of(m);
  SurfacePlacements placed;
  place_surfaces(m, ctx.vehicle, ctx.t, placed);
  InteractionMemories sized = last;  // a memory for every pair, fresh where `last` has none
  sized.resize(pairs.size());
  add_contact_forces(m, pairs, placed, ctx, sized, next, Q, out);
}

namespace {

// Debug switches 5 and 15 (Table 17): each contact surface's corners and normal, its plane
// coefficients, and its corner rates relative to the vehicle, as placed at this evaluation.
void print_surfaces(const Model& m, const SurfacePlacements& placed, DebugSink& dbg) {
  for (int k = 0; k < kMaxContacts; ++k) {
    if (!m.contacts[k].present) continue;
    if (dbg.on(5, 1)) {
      const auto& p = placed[k];
      dbg.line(5, k + 1,
               {p.corners[0].x(), p.corners[0].y(), p.corners[0].z(), p.corners[1].x(),
                p.corners[1].y(), p.corners[1].z(), p.corners[2].x(), p.corners[2].y(),
                p.corners[2].z(), p.normal.x(), p.normal.y(), p.normal.z()});
    }
    if (dbg.on(5, 2)) {
      // plane coefficients: unit normal and constant, A x + B y + C z + D = 0 (inertial)
      const auto& p = placed[k];
      dbg.line(5, k + 1, {p.normal.x(), p.normal.y(), p.normal.z(), -p.normal.dot(p.corners[0])});
    }
    if (dbg.on(15, 3)) {
      const auto& r = placed[k].corner_rates_v;  // corner rates relative to the vehicle
      dbg.line(15, k + 1,
               {r[0].x(), r[0].y(), r[0].z(), r[1].x(), r[1].y(), r[1].z(), r[2].x(), r[2].y(),
                r[2].z()});
    }
  }
}

// Debug switch 6: an ellipsoid's centre (inertial), its quadratic form, its centre and squared
// semiaxes in segment components.
void print_ellipsoid(int e, const Ellipsoid& el, const Mat3& A, const Vec3& center, const Vec3& D2,
                     DebugSink& dbg) {
  if (dbg.on(6, 1)) dbg.line(6, e + 1, {center.x(), center.y(), center.z()});
  if (dbg.on(6, 2)) {
    // mu_1..mu_6 of (2.5.6): the ellipsoid's quadratic form A^T D^2 A / 2 (inertial)
    const Mat3 mu = 0.5 * A.transpose() * D2.asDiagonal() * A;
    dbg.line(6, e + 1, {mu(0, 1), mu(0, 0), mu(0, 2), mu(1, 1), mu(1, 2), mu(2, 2)});
  }
  if (dbg.on(6, 3))
    dbg.line(6, e + 1, {el.center_b.x(), el.center_b.y(), el.center_b.z(), D2.x(), D2.y(), D2.z()});
}

// One ellipsoid as placed at this evaluation: what each of its pairs needs.
struct PlacedEllipsoid {
  int index;  // ellipsoid number - 1
  const Ellipsoid& ellipsoid;
  const Mat3& A;            // its segment's rotation
  Vec3 center;              // inertial (its Jacobian is not needed)
  Vec3 D2;                  // squared semiaxes, segment components
  double largest_semiaxis;  // the cheap bound below
  bool bounded;             // every semiaxis > 0
};

// Surface coordinates (X, Y) of a point's projection on a surface, oblique axes along the
// edges (Point 1 -> 2, Point 1 -> 3; the unit square is the parallelogram).
std::pair<double, double> surface_coordinates(const SurfacePlacement& s, const Vec3& point) {
  const Vec3 d = point - s.corners[0];
  const double b1 = s.edge1.dot(d), b2 = s.edge2.dot(d);
  return {(s.g22 * b1 - s.g12 * b2) * s.inverse_det, (s.g11 * b2 - s.g12 * b1) * s.inverse_det};
}

// The surface's velocity (inertial) at its point `point` of surface coordinates (X, Y): the
// vehicle's motion there plus the corners' motion relative to the vehicle, interpolated at the
// same coordinates. `relative` receives that corner part (vehicle components), zero for a
// surface whose corners stay put relative to the vehicle (it moves with the vehicle alone).
Vec3 surface_velocity(const VehicleState& v, const SurfacePlacement& s, const Vec3& point, double X,
                      double Y, Vec3& relative) {
  Vec3 velocity = v.point_velocity(point);
  relative.setZero();
  if (s.corners_move) {
    const auto& rv = s.corner_rates_v;
    relative = rv[0] + X * (rv[1] - rv[0]) + Y * (rv[2] - rv[0]);
    velocity += v.frame.A.transpose() * relative;
  }
  return velocity;
}

// Debug switch 5 level 3: the parts of a touching pair's deflection rate.
void print_deflection_rate(int id, const ForceContext& ctx, const Vec3& normal,
                           const BodyKinematics::Motion& p, const Vec3& rel_v) {
  // DDC: vehicle contribution to the rate; DMC: the point's velocity; DDS: surface motion
  const double ddc = normal.dot(ctx.vehicle.point_velocity(p.position));
  const double dds = normal.dot(ctx.vehicle.frame.A.transpose() * rel_v);
  ctx.debug->line(5, id, {ddc, p.velocity.x(), p.velocity.y(), p.velocity.z(), dds});
}

// Debug switch 7 level 3: XZ YZ ZZ ETA, the point of maximum impingement and the deflection;
// DD, the lever arms; QS, the generalized force built up so far.
void print_lever_arms(int id, Segment segment, const ForceContext& ctx, const Vec3& normal,
                      const Vec3& r0_b, const Vec3& point, double delta, const Vec12& QS) {
  ctx.debug->line(7, id, {point.x(), point.y(), point.z(), delta});
  Vec12 dd = Vec12::Zero();
  ctx.body.add_generalized_force(segment, r0_b, -normal, dd);
  ctx.debug->line(7, id, dd.data(), kDof);
  ctx.debug->line(7, id, QS.data(), kDof);
}

// What a pair writes besides its force, read once per evaluation from the ForceContext. Read
// from ctx inside the pair's function, these would be read again for every pair, since the
// writes to the memory and to the records may alias ctx for all the compiler knows (0.3 M more
// instructions in the sample run).
struct PairWrites {
  bool memory;       // ctx.record: the memory to commit, the ellipsoid's force, the warnings
  bool interaction;  // ctx.record and ctx.list_interactions: its interaction (Table 14)
  DebugSink* debug;  // ctx.debug
};

// A pair whose ellipsoid reaches behind its surface's plane, as the first stage finds it: its
// deepest point and deflection, and whether it came from behind.
struct PairSupport {
  int q;             // index in ContactPairs::pairs (and in the memories)
  int k;             // contact surface number - 1
  Vec3 r0_b;         // the deepest point, segment components
  double delta;      // deflection, > 0
  bool from_behind;  // the penetration-limit test (2.5.3)
};

// The first stage of a pair, (2.5.3)-(2.5.5): does the ellipsoid reach behind the plane, and if
// so where its deepest point is. True when the pair goes on to the second stage with `sup`;
// false when it is done, having written what `w` says (the memory it leaves to the next point).
//
// Why two stages: a pair is one chain of dependent steps (the support point's square root and
// division, then the point's motion, its surface coordinates, the law), longer than the
// processor can look ahead, so pair after pair ran at the latency of the chain. The first stage
// runs over all of an ellipsoid's pairs before the second, a short loop in which the square roots
// and divisions of neighbouring pairs overlap. The same operations in the same order per pair,
// and the second stage takes the pairs in their order: the same numbers, bit for bit, and the
// same debug lines in the same order (the second stage prints them all). A third stage (the
// point's motion, surface coordinates and deflection rate for all pairs before any law) gained
// nothing measurable.
bool pair_support(const Model& m, PairWrites w, const PlacedEllipsoid& pe, int q, int k,
                  const SurfacePlacement& s, const InteractionMemory& mem, InteractionMemory& next,
                  PairSupport& sup) {
  const bool record = w.memory;
  const ContactSurface& c = m.contacts[k];
  // What this pair leaves to the next point if this one is established: untouched memory
  // unless it touches (written only when the evaluation records).
  auto not_touching = [&] {
    if (!record) return false;
    next = mem;
    next.touching = false;
    next.from_behind = false;
    return false;
  };
  // A trial needs the forces alone. A pair that came from behind and touched at the last
  // established point has none whether it still touches or not (no force until it is wholly
  // in front again), so it needs nothing more.
  if (!record && mem.touching && mem.from_behind) return false;
  // A centre farther in front of the plane than the largest semiaxis cannot touch it: the
  // same outcome as delta <= 0 below, without the support point.
  const double center_distance = s.normal.dot(pe.center - s.corners[0]);
  if (pe.bounded && center_distance > pe.largest_semiaxis * (1.0 + 1e-12)) return not_touching();

  // Deepest point of the ellipsoid behind the plane (2.5.3)-(2.5.5): the support point in
  // the direction -n. In segment components nb = A n; the extent of the ellipsoid along
  // -n is h = |D nb| and the support point is c - A^T D^2 nb / h.
  const Vec3 nb = pe.A * s.normal;
  const double h = std::sqrt(nb.dot(pe.D2.cwiseProduct(nb)));
  if (h <= 0.0) {
    if (record) next = mem;
    return false;
  }
  const double delta = h - center_distance;
  if (delta <= 0.0) return not_touching();
  // The penetration-limit test on first contact: a first deflection deeper than the limit
  // means the ellipsoid came from behind; no force until it is wholly in front again.
  const bool from_behind = mem.touching ? mem.from_behind : (delta > c.penetration_limit);
  // A pair that came from behind has no force. A trial needs the force alone; an established
  // point off the print times needs this pair's memory alone: it touches, from behind, its law
  // as it was (what the second stage leaves for it).
  if (from_behind && !w.interaction) {
    if (record) next = InteractionMemory{mem.law, true, true};
    return false;
  }
  sup.q = q;
  sup.k = k;
  sup.r0_b = pe.ellipsoid.center_b - pe.D2.cwiseProduct(nb) * (1.0 / h);
  sup.delta = delta;
  sup.from_behind = from_behind;
  return true;
}

// The second stage of a pair whose ellipsoid reaches behind the plane, (2.5.6)-(2.5.23): adds
// its force to `forces` (and, for the debug printout of switch 7 level 3, its generalized force
// to *debug_QS), and writes what `w` says: the memory this pair leaves to the next point
// (`next`), its share of the ellipsoid's force and its warning, its interaction (`out`). Its
// steps (the point's motion and surface coordinates, the law, the records) are read against
// the report in this order, each returns early for what a trial or an established point does
// not need, and the later ones use nearly everything the earlier ones found (delta, its rate,
// X, Y, the effectiveness, the law's result). The debug printouts, which stand alone, are
// functions.
void add_pair_force(const Model& m, const ForceContext& ctx, PairWrites w,
                    const PlacedEllipsoid& pe, const PairSupport& sup, const SurfacePlacement& s,
                    const InteractionMemory& mem, InteractionMemory& next, SegmentForceSums& forces,
                    Vec12* debug_QS, ContactOutcome& out) {
  const bool record = w.memory;
  DebugSink* dbg = w.debug;
  const int e = pe.index, k = sup.k;
  const Ellipsoid& el = pe.ellipsoid;
  const ContactSurface& c = m.contacts[k];
  const Vec3& r0_b = sup.r0_b;
  const double delta = sup.delta;
  const bool from_behind = sup.from_behind;

  // Position and velocity of the material point; its Jacobian only where a force acts.
  const BodyKinematics::Motion p = ctx.body.motion(el.segment, r0_b);

  const auto [X, Y] = surface_coordinates(s, p.position);
  // Even where the edge effectiveness is 0 the force is found: 0 times a force that is
  // not finite must stop the run (STATE NOT FINITE) in a trial as in an established point.
  const double effectiveness = edge_effectiveness(X, Y, c.edge_constant, s.edge_slope);

  // Deflection rate (2.5.23): the body point's velocity against the surface's at that point.
  Vec3 rel_v;
  const double delta_dot =
      -s.normal.dot(p.velocity - surface_velocity(ctx.vehicle, s, p.position, X, Y, rel_v));
  if (dbg && dbg->on(5, 3)) print_deflection_rate(100 * (e + 1) + k + 1, ctx, s.normal, p, rel_v);

  double force = 0.0;
  LoadDeflectionMemory law_next = mem.law;
  if (!from_behind) {
    const LoadDeflectionResult r =
        load_deflection(c.law, mem.law, delta, delta_dot, ctx.literal_negative_force_rule);
    law_next = r.next;
    if (record && r.negative_permanent_deformation)
      out.negative_set_warnings.emplace_back(e + 1, k + 1);
    // The effectiveness factor multiplies the whole force, spring and damping.
    force = effectiveness * r.force;
    // Lever arms (2.5.10)-(2.5.22): d delta / dz = -n . d x0 / dz at the material point.
    if (force != 0.0) {
      forces.add(el.segment, r0_b, force * s.normal);
      if (debug_QS) ctx.body.add_generalized_force(el.segment, r0_b, force * s.normal, *debug_QS);
    }
    if (debug_QS)
      print_lever_arms(100 * (e + 1) + k + 1, el.segment, ctx, s.normal, r0_b, p.position, delta,
                       *debug_QS);
    if (dbg && dbg->on(10, 1))
      dbg->line(10, 100 * (e + 1) + k + 1,
                {delta, delta_dot, r.force, r.next.permanent_set, r.next.unloading_zero});
  }
  if (!record) return;
  next = InteractionMemory{law_next, true, from_behind};
  out.ellipsoid_force[e] += force;

  if (!w.interaction) return;
  // The printed impact coordinates are the surface coordinates times the side lengths (inches).
  out.interactions.push_back({.ellipsoid = e + 1,
                              .contact = k + 1,
                              .force = force,
                              .deflection = delta,
                              .rate = delta_dot,
                              .impact_x = X * s.side1,
                              .impact_y = Y * s.side2,
                              .effectiveness = effectiveness,
                              .producing_force = force > 0.0,
                              .point = p.position,
                              .normal = s.normal});
  if (dbg && dbg->on(7, 1))
    dbg->line(7, 100 * (e + 1) + k + 1, {delta, delta_dot, force, X, Y, effectiveness});
}

}  // namespace

void add_contact_forces(const Model& m, const ContactPairs& pairs, const SurfacePlacements& placed,
                        const ForceContext& ctx, const InteractionMemories& last,
                        InteractionMemories& next, Vec12& Q, ContactOutcome& out) {
  const bool record = ctx.record;
  if (record) {
    next.resize(pairs.size());
    out.interactions.clear();
    out.ellipsoid_force.fill(0.0);
    out.negative_set_warnings.clear();
  }
  DebugSink* dbg = ctx.debug;
  SegmentForceSums forces;
  // The generalized force built up pair by pair, for switch 7 level 3 alone (the run's own is
  // formed from the sums once, below).
  Vec12 debug_QS = Vec12::Zero();
  Vec12* const running = dbg && dbg->on(7, 3) ? &debug_QS : nullptr;

  if (dbg) print_surfaces(m, placed, *dbg);

  const PairWrites writes{record, record && ctx.list_interactions, dbg};
  // `next` is written only when the evaluation records; a trial passes a stand-in.
  InteractionMemory unrecorded;
  std::array<PairSupport, kMaxContacts> reaching;  // an ellipsoid's pairs behind their planes
  for (int e = 0; e < kMaxEllipsoids; ++e) {
    const Ellipsoid& el = m.ellipsoids[e];
    if (!el.present) continue;
    const PlacedEllipsoid pe{e,
                             el,
                             ctx.body.frame(el.segment).euler.A,
                             ctx.body.position(el.segment, el.center_b),
                             el.semiaxes.cwiseProduct(el.semiaxes),
                             el.semiaxes.maxCoeff(),
                             el.semiaxes.minCoeff() > 0.0};
    if (dbg) print_ellipsoid(e, el, pe.A, pe.center, pe.D2, *dbg);

    // The pairs of this ellipsoid (W-card inhibited pairs are not among them), in two stages
    // (pair_support says why).
    int n = 0;
    for (int q = pairs.first[e]; q < pairs.first[e + 1]; ++q) {
      const int k = pairs.pairs[q].contact;
      InteractionMemory& pair_next = record ? next[q] : unrecorded;
      n += pair_support(m, writes, pe, q, k, placed[k], last[q], pair_next, reaching[n]);
    }
    for (int r = 0; r < n; ++r) {
      const PairSupport& sup = reaching[r];
      InteractionMemory& pair_next = record ? next[sup.q] : unrecorded;
      add_pair_force(m, ctx, writes, pe, sup, placed[sup.k], last[sup.q], pair_next, forces,
                     running, out);
    }
  }
  Vec12 QS = Vec12::Zero();
  forces.add_to(ctx.body, QS);
  Q += QS;
  if (dbg && dbg->on(7, 2)) dbg->line(7, -1, QS.data(), kDof);
}

}  // namespace hsri3d
