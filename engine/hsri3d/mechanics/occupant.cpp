#include "hsri3d/mechanics/occupant.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "hsri3d/model/run_error.h"

namespace hsri3d {

namespace {

// m zdd = Q for the symmetric positive definite 12 x 12 mass matrix, by Cholesky m = L L^T.
// The head's and the legs' angles do not couple (their block of m is zero: no kinetic energy
// term has both), so the coordinates are taken in the order head angles, legs angles, torso
// position and angles: then L keeps that zero block (no fill-in), and each row's sums start at
// its first nonzero column (a skyline). Loops of fixed length over a plain array, no allocation.
// The loops are unrolled whole (their bounds are constants once unrolled), which halves the
// work of index and loop bookkeeping at this size. False when a pivot is not positive (or not a
// number): the matrix is not positive definite.
bool solve_positive_definite(const Mat12& m, const Vec12& q, Vec12& x) {
  constexpr int n = kDof;
  // order[k]: the coordinate in place k; first[k]: the first column of row k that may be nonzero
  static constexpr std::array<int, n> order = {6, 7, 8, 9, 10, 11, 0, 1, 2, 3, 4, 5};
  static constexpr std::array<int, n> first = {0, 0, 0, 3, 3, 3, 0, 0, 0, 0, 0, 0};
  double L[n][n];  // row-major lower triangle
  double inverse_diagonal[n];
#pragma GCC unroll 12
  for (int j = 0; j < n; ++j) {
    const int cj = order[j];
    double d = m(cj, cj);
#pragma GCC unroll 12
    for (int k = first[j]; k < j; ++k) d -= L[j][k] * L[j][k];
    if (!(d > 0.0)) return false;
    d = std::sqrt(d);
    L[j][j] = d;
    inverse_diagonal[j] = 1.0 / d;  // one division per pivot: the rest multiply
#pragma GCC unroll 12
    for (int i = j + 1; i < n; ++i) {
      if (first[i] > j) {
        L[i][j] = 0.0;
        continue;
      }
      double s = m(order[i], cj);
#pragma GCC unroll 12
      for (int k = std::max(first[i], first[j]); k < j; ++k) s -= L[i][k] * L[j][k];
      L[i][j] = s * inverse_diagonal[j];
    }
  }
  double y[n];
#pragma GCC unroll 12
  for (int i = 0; i < n; ++i) {  // L y = q
    double s = q[order[i]];
#pragma GCC unroll 12
    for (int k = first[i]; k < i; ++k) s -= L[i][k] * y[k];
    y[i] = s * inverse_diagonal[i];
  }
#pragma GCC unroll 12
  for (int i = n - 1; i >= 0; --i) {  // L^T x = y
    double s = y[i];
#pragma GCC unroll 12
    for (int k = i + 1; k < n; ++k)
      if (first[k] <= i) s -= L[k][i] * y[k];
    y[i] = s * inverse_diagonal[i];
  }
#pragma GCC unroll 12
  for (int i = 0; i < n; ++i) x[order[i]] = y[i];
  return true;
}

}  // namespace

ThreeSegmentOccupant::ThreeSegmentOccupant(const Model& model, bool literal_negative_force_rule)
    : model_(model),
      geometry_(BodyGeometry::from(model)),
      vehicle_(model),
      literal_negative_force_rule_(literal_negative_force_rule),
      pairs_(ContactPairs::of(model)) {
  // Quantities fixed at t = 0: belt lengths l(0) (2.6.1) and joint angles (2.7.13).
  const BodyKinematics body(geometry_, initial_z(), initial_zd());
  const VehicleState v0 = vehicle_.at(0.0);
  for (int n = 0; n < kBeltSegments; ++n)
    if (model_.belts[n].used) belt_initial_length_[n] = belt_length(model_.belts[n], body, v0);
  joint_initial_angles_[0] = relative_angles(body, Segment::Head).angles;
  joint_initial_angles_[1] = relative_angles(body, Segment::Legs).angles;
}

ForceMemory ThreeSegmentOccupant::initial_memory() const {
  ForceMemory m;
  m.interactions.resize(pairs_.size());
  return m;
}

void ThreeSegmentOccupant::reserve(Evaluation& ev) const {
  ev.contacts.interactions.reserve(pairs_.size());
  ev.contacts.negative_set_warnings.reserve(pairs_.size());
  ev.belt_warnings.reserve(kBeltSegments);
}

Vec12 ThreeSegmentOccupant::initial_z() const {
  Vec12 z;
  z.head<3>() = model_.initial.torso_position;
  for (int s = 0; s < kSegments; ++s) z.segment<3>(3 + 3 * s) = model_.initial.angles[s];
  return z;
}

Vec12 ThreeSegmentOccupant::initial_zd() const {
  Vec12 zd;
  zd.head<3>() = model_.initial.torso_velocity;
  for (int s = 0; s < kSegments; ++s) zd.segment<3>(3 + 3 * s) = model_.initial.rates[s];
  return zd;
}

const VehicleState& ThreeSegmentOccupant::vehicle_at(double t, OccupantWorkspace& ws) const {
  if (!(t == ws.placed_time)) {
    // Updated in place: the rotation of the vehicle state placed before is kept when it is the
    // same (a vehicle that does not rotate), and then only the surfaces' corners move.
    const bool earlier = !std::isnan(ws.placed_time);
    const bool rotated = vehicle_.update(t, ws.placed_vehicle, earlier);
    if (earlier && !rotated)
      move_surfaces(model_, ws.placed_vehicle, t, ws.placed);
    else
      place_surfaces(model_, ws.placed_vehicle, t, ws.placed);
    ws.placed_time = t;
  }
  return ws.placed_vehicle;
}

void ThreeSegmentOccupant::evaluate(double t, const Vec12& z, const Vec12& zd,
                                    const ForceMemory& last, ForceMemory& next, Evaluation& ev,
                                    OccupantWorkspace& ws, DebugSink* debug,
                                    EvaluationPurpose purpose) const {
  // Run-away and singular angles (Table 19): stop with the report's message.
  for (int k = 3; k < kDof; ++k) {
    if (!std::isfinite(z[k]) || std::abs(z[k]) > 10.0)
      throw SimulationError(t, fmt::format("AT TIME = {:8.4f} FATAL ERROR, ANGLE FOR INDEX {:3d} "
                                           "EXCEEDS TEN RADIANS",
                                           t, k + 1));
  }
  ev.t = t;
  ev.z = z;
  ev.zd = zd;
  // Stage 1: vehicle (CARTIN).
  const VehicleState& vehicle = vehicle_at(t, ws);
  if (debug && debug->on(8, 1)) {
    const auto& v = vehicle;
    for (int i = 0; i < 6; ++i)
      debug->line(8, i + 1, {v.sigma[i], v.sigma_dot[i], v.sigma_ddot[i]});
  }
  // Stage 2: body kinematics, mass matrix, velocity-product and gravity terms.
  const BodyKinematics body(geometry_, z, zd);
  for (int s = 0; s < kSegments; ++s) {
    // The yaw-pitch-roll coordinates are singular at pitch +-90 degrees: the mass matrix loses
    // rank there. Report it instead of producing NaN (the frame holds cos(pitch)).
    if (std::abs(body.frame(static_cast<Segment>(s)).euler.cos_theta) < 1e-6)
      throw SimulationError(
          t, fmt::format("AT TIME = {:8.4f} FATAL ERROR, EULER ANGLE SINGULARITY: {} PITCH AT "
                         "{:.4f} DEGREES (YAW AND ROLL AXES COINCIDE)",
                         t, segment_name(static_cast<Segment>(s)), z[4 + 3 * s] / kDegree));
  }
  Mat12 M;
  mass_matrix_and_velocity_terms(body, M, ev.QT);
  ev.QG = gravity_force(body, model_.switches.gravity);
  if (debug && debug->on(11, 3)) {
    // the trigonometric combinations (2.3.12) are the elements of the four rotation matrices
    for (int sgm = 0; sgm < kSegments; ++sgm)
      debug->line(11, sgm + 1, body.frame(static_cast<Segment>(sgm)).euler.A.data(), 9);
    debug->line(11, 4, vehicle.frame.A.data(), 9);
  }
  if (debug && debug->on(12, 3)) {
    // building blocks of Q_T: c.g. velocity-product acceleration, Edot zd, alpha x I alpha
    for (int sgm = 0; sgm < kSegments; ++sgm) {
      const Segment sg = static_cast<Segment>(sgm);
      const SegmentFrame& f = body.frame(sg);
      const Vec3 b = body.cg(sg).bias_acceleration;
      const Vec3 gyro = f.alpha.cross(geometry_.inertia[sgm].cwiseProduct(f.alpha));
      debug->line(12, sgm + 1,
                  {b.x(), b.y(), b.z(), f.alpha_bias.x(), f.alpha_bias.y(), f.alpha_bias.z(),
                   gyro.x(), gyro.y(), gyro.z()});
    }
  }
  if (debug && debug->on(15, 1)) {
    // XCN, VCN: c.g. positions and velocities of torso, head and legs
    double x[18];
    for (int sgm = 0; sgm < kSegments; ++sgm) {
      const PointKinematics& c = body.cg(static_cast<Segment>(sgm));
      for (int i = 0; i < 3; ++i) {
        x[3 * sgm + i] = c.position[i];
        x[9 + 3 * sgm + i] = c.velocity[i];
      }
    }
    debug->line(15, -1, x, 18);
  }
  if (debug && debug->on(15, 2)) {
    // CE, CH, CD: the c.g. Jacobians (lever arms of the body points)
    for (int sgm = 0; sgm < kSegments; ++sgm)
      for (int r = 0; r < 3; ++r) {
        const Eigen::Matrix<double, 1, kDof> row =
            body.cg(static_cast<Segment>(sgm)).jacobian.row(r);
        debug->line(15, 10 * (sgm + 1) + r + 1, row.data(), kDof);
      }
  }
  // Stage 3: force elements, each adding to its own share of Q.
  const bool everything = debug != nullptr;  // the printout is that of every evaluation
  const ForceContext ctx{t,
                         body,
                         vehicle,
                         literal_negative_force_rule_,
                         debug,
                         purpose != EvaluationPurpose::Trial || everything,
                         purpose == EvaluationPurpose::Printed || everything};
  ev.QC.setZero();
  ev.QB.setZero();
  ev.QJ.setZero();
  add_contact_forces(model_, pairs_, ws.placed, ctx, last.interactions, next.interactions, ev.QC,
                     ev.contacts);
  add_belt_forces(model_, ctx, belt_initial_length_, last.belts, next.belts, ev.QB, ev.belts,
                  ev.belt_warnings);
  add_joint_forces(model_, ctx, joint_initial_angles_, ev.QJ, ev.joints);
  // Stage 4: m zdd = Q (2.2.2), m symmetric positive definite away from the singularity.
  const Vec12 Q = ev.QG + ev.QT + ev.QC + ev.QB + ev.QJ;
  if (!solve_positive_definite(M, Q, ev.zdd))
    throw SimulationError(t, fmt::format("AT TIME = {:8.4f} FATAL ERROR, MASS MATRIX NOT POSITIVE "
                                         "DEFINITE (CHECK MASSES AND MOMENTS OF INERTIA)",
                                         t));
  require_finite_accelerations(t, ev.zdd, ev.QG, ev.QT, ev.QC, ev.QB, ev.QJ);
  // What the recording of an established point needs; a trial's accelerations are all the
  // integrator reads of it (three 3 x 12 products saved in most evaluations).
  if (purpose == EvaluationPurpose::Trial && !everything) return;
  ev.vehicle = vehicle;  // 656 bytes, which a trial need not copy
  for (int sgm = 0; sgm < kSegments; ++sgm) {
    const Segment sg = static_cast<Segment>(sgm);
    const PointKinematics& c = body.cg(sg);
    const SegmentFrame& f = body.frame(sg);
    ev.cg_acceleration[sgm] = c.jacobian * ev.zdd + c.bias_acceleration;
    ev.angular_acceleration_b[sgm] = f.euler.E * ev.zdd.segment<3>(angle_index(sg)) + f.alpha_bias;
    ev.orientation[sgm] = f.euler.A;
  }
  if (debug && debug->on(12, 1)) {
    debug->line(12, -1, ev.QG.data(), kDof);
    debug->line(12, -1, ev.QT.data(), kDof);
  }
  if (debug && debug->on(11, 1)) {
    for (int k = 0; k < kDof; ++k) debug->line(11, k + 1, {z[k], zd[k], Q[k], ev.zdd[k]});
  }
  if (debug && debug->on(11, 2)) {
    for (int r = 0; r < kDof; ++r) debug->line(11, r + 1, M.row(r).data(), kDof);
  }
}

}  // namespace hsri3d
