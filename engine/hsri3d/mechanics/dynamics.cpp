#include "hsri3d/mechanics/dynamics.h"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "hsri3d/simulation/finite_check.h"

namespace hsri3d {

OccupantDynamics::OccupantDynamics(const Model& model, bool literal_negative_force_rule,
                                   DebugOutput* debug)
    : model_(model),
      geometry_(BodyGeometry::from(model)),
      vehicle_(model),
      literal_negative_force_rule_(literal_negative_force_rule),
      debug_(debug),
      pairs_(ContactPairs::of(model)) {
  memory_.interactions.resize(pairs_.size());
  memory_before_ = memory_;
  trial_next_ = memory_;
  // Room for every pair touching at once, so that no evaluation allocates.
  for (Evaluation* ev : {&trial_eval_, &established_eval_}) {
    ev->contacts.interactions.reserve(pairs_.size());
    ev->contacts.negative_set_warnings.reserve(pairs_.size());
  }
  belt_warnings_.reserve(kBeltSegments);
  // Quantities fixed at t = 0: belt lengths l(0) (2.6.1) and joint angles (2.7.13).
  const BodyKinematics body(geometry_, initial_z(), initial_zd());
  const VehicleState v0 = vehicle_.at(0.0);
  for (int n = 0; n < kBeltSegments; ++n)
    if (model_.belts[n].used) belt_initial_length_[n] = belt_length(model_.belts[n], body, v0);
  joint_initial_angles_[0] = relative_angles(body, Segment::Head).angles;
  joint_initial_angles_[1] = relative_angles(body, Segment::Legs).angles;
}

Vec12 OccupantDynamics::initial_z() const {
  Vec12 z;
  z.head<3>() = model_.initial.torso_position;
  for (int s = 0; s < kSegments; ++s) z.segment<3>(3 + 3 * s) = model_.initial.angles[s];
  return z;
}

Vec12 OccupantDynamics::initial_zd() const {
  Vec12 zd;
  zd.head<3>() = model_.initial.torso_velocity;
  for (int s = 0; s < kSegments; ++s) zd.segment<3>(3 + 3 * s) = model_.initial.rates[s];
  return zd;
}

const VehicleState& OccupantDynamics::vehicle_at(double t) {
  if (!(t == placed_time_)) {
    placed_vehicle_ = vehicle_.at(t);
    place_surfaces(model_, placed_vehicle_, t, placed_);
    placed_time_ = t;
  }
  return placed_vehicle_;
}

void OccupantDynamics::evaluate(double t, const Vec12& z, const Vec12& zd, bool establish,
                                Evaluation& ev, Memory& next) {
  // Run-away and singular angles (Table 19): stop with the report's message.
  for (int k = 3; k < kDof; ++k) {
    if (!std::isfinite(z[k]) || std::abs(z[k]) > 10.0)
      throw SimulationError(t, fmt::format("AT TIME = {:8.4f} FATAL ERROR, ANGLE FOR INDEX {:3d} "
                                           "EXCEEDS TEN RADIANS",
                                           t, k + 1));
  }
  for (int s = 0; s < kSegments; ++s) {
    // The yaw-pitch-roll coordinates are singular at pitch +-90 degrees: the mass matrix loses
    // rank there. Report it instead of producing NaN.
    if (std::abs(std::cos(z[4 + 3 * s])) < 1e-6)
      throw SimulationError(
          t, fmt::format("AT TIME = {:8.4f} FATAL ERROR, EULER ANGLE SINGULARITY: {} PITCH AT "
                         "{:.4f} DEGREES (YAW AND ROLL AXES COINCIDE)",
                         t, segment_name(static_cast<Segment>(s)), z[4 + 3 * s] / kDegree));
  }
  ev.t = t;
  ev.z = z;
  ev.zd = zd;
  // Stage 1: vehicle (CARTIN).
  ev.vehicle = vehicle_at(t);
  if (debug_ && debug_->on(8, 1)) {
    const auto& v = ev.vehicle;
    for (int i = 0; i < 6; ++i)
      debug_->line(8, i + 1, {v.sigma[i], v.sigma_dot[i], v.sigma_ddot[i]});
  }
  // Stage 2: body kinematics, mass matrix, velocity-product and gravity terms.
  const BodyKinematics body(geometry_, z, zd);
  Mat12 M;
  mass_matrix_and_velocity_terms(body, M, ev.QT);
  ev.QG = gravity_force(body, model_.switches.gravity);
  if (debug_ && debug_->on(11, 3)) {
    // the trigonometric combinations (2.3.12) are the elements of the four rotation matrices
    for (int sgm = 0; sgm < kSegments; ++sgm)
      debug_->line(11, sgm + 1, body.frame(static_cast<Segment>(sgm)).euler.A.data(), 9);
    debug_->line(11, 4, ev.vehicle.frame.A.data(), 9);
  }
  if (debug_ && debug_->on(12, 3)) {
    // building blocks of Q_T: c.g. velocity-product acceleration, Edot zd, alpha x I alpha
    for (int sgm = 0; sgm < kSegments; ++sgm) {
      const Segment sg = static_cast<Segment>(sgm);
      const SegmentFrame& f = body.frame(sg);
      const Vec3 b = body.cg(sg).bias_acceleration;
      const Vec3 gyro = f.alpha.cross(geometry_.inertia[sgm].cwiseProduct(f.alpha));
      debug_->line(12, sgm + 1,
                   {b.x(), b.y(), b.z(), f.alpha_bias.x(), f.alpha_bias.y(), f.alpha_bias.z(),
                    gyro.x(), gyro.y(), gyro.z()});
    }
  }
  if (debug_ && debug_->on(15, 1)) {
    // XCN, VCN: c.g. positions and velocities of torso, head and legs
    double x[18];
    for (int sgm = 0; sgm < kSegments; ++sgm) {
      const PointKinematics& c = body.cg(static_cast<Segment>(sgm));
      for (int i = 0; i < 3; ++i) {
        x[3 * sgm + i] = c.position[i];
        x[9 + 3 * sgm + i] = c.velocity[i];
      }
    }
    debug_->line(15, -1, x, 18);
  }
  if (debug_ && debug_->on(15, 2)) {
    // CE, CH, CD: the c.g. Jacobians (lever arms of the body points)
    for (int sgm = 0; sgm < kSegments; ++sgm)
      for (int r = 0; r < 3; ++r) {
        const Eigen::Matrix<double, 1, kDof> row =
            body.cg(static_cast<Segment>(sgm)).jacobian.row(r);
        debug_->line(15, 10 * (sgm + 1) + r + 1, row.data(), kDof);
      }
  }
  // Stage 3: force elements, each adding to its own share of Q.
  const ForceContext ctx{t, body, ev.vehicle, literal_negative_force_rule_, debug_};
  ev.QC.setZero();
  ev.QB.setZero();
  ev.QJ.setZero();
  add_contact_forces(model_, pairs_, placed_, ctx, memory_.interactions, next.interactions, ev.QC,
                     ev.contacts);
  add_belt_forces(model_, ctx, belt_initial_length_, memory_.belts, next.belts, ev.QB, ev.belts,
                  belt_warnings_);
  add_joint_forces(model_, ctx, joint_initial_angles_, ev.QJ, ev.joints);
  // Stage 4: m zdd = Q (2.2.2), m symmetric positive definite away from the singularity.
  const Vec12 Q = ev.QG + ev.QT + ev.QC + ev.QB + ev.QJ;
  Eigen::LLT<Mat12> llt(M);
  if (llt.info() != Eigen::Success)
    throw SimulationError(t, fmt::format("AT TIME = {:8.4f} FATAL ERROR, MASS MATRIX NOT POSITIVE "
                                         "DEFINITE (CHECK MASSES AND MOMENTS OF INERTIA)",
                                         t));
  ev.zdd = llt.solve(Q);
  require_finite_accelerations(t, ev.zdd, ev.QG, ev.QT, ev.QC, ev.QB, ev.QJ);
  if (debug_ && debug_->on(12, 1)) {
    debug_->line(12, -1, ev.QG.data(), kDof);
    debug_->line(12, -1, ev.QT.data(), kDof);
  }
  if (debug_ && debug_->on(11, 1)) {
    for (int k = 0; k < kDof; ++k) debug_->line(11, k + 1, {z[k], zd[k], Q[k], ev.zdd[k]});
  }
  if (debug_ && debug_->on(11, 2)) {
    for (int r = 0; r < kDof; ++r) debug_->line(11, r + 1, M.row(r).data(), kDof);
  }
  if (establish && debug_ && (debug_->on(16, 1) || debug_->on(16, 3))) {
    // SPX/SPY at the established point: head A-P (XHPP); chest A-P, chest S-I, head lateral
    const PointKinematics& head = body.cg(Segment::Head);
    const PointKinematics& torso = body.cg(Segment::Torso);
    const Vec3 ah =
        body.frame(Segment::Head).euler.A * (head.jacobian * ev.zdd + head.bias_acceleration);
    const Vec3 ac =
        body.frame(Segment::Torso).euler.A * (torso.jacobian * ev.zdd + torso.bias_acceleration);
    if (debug_->on(16, 1)) {
      debug_->line(16, -1, {t, ah.x()});
      debug_->line(16, -1, {t, ac.x(), ac.z(), ah.y()});
    }
    if (debug_->on(16, 3)) {
      debug_->line(16, -1, z.data(), kDof);
      debug_->line(16, -1, zd.data(), kDof);
      debug_->line(16, -1, ev.zdd.data(), kDof);
    }
  }
  if (establish) {
    // Warnings in the report's words, once per interaction.
    for (const auto& [e, c] : ev.contacts.negative_set_warnings) {
      if (std::find(warned_interactions_.begin(), warned_interactions_.end(),
                    std::make_pair(e, c)) != warned_interactions_.end())
        continue;
      warned_interactions_.emplace_back(e, c);
      messages_.push_back({RunMessage::Kind::Warning, t,
                           fmt::format("NEGATIVE PERMANENT DEFORMATION PREDICTED. CHECK INPUT FOR "
                                       "INDEX {:5d}{:5d}",
                                       e, c)});
    }
    for (int b : belt_warnings_) {
      if (std::find(warned_belts_.begin(), warned_belts_.end(), b) != warned_belts_.end()) continue;
      warned_belts_.push_back(b);
      messages_.push_back({RunMessage::Kind::Warning, t,
                           fmt::format("NEGATIVE PERMANENT DEFORMATION PREDICTED. CHECK INPUT FOR "
                                       "INDEX {:5d}{:5d}",
                                       b, 26)});
    }
  }
}

void OccupantDynamics::accelerations(double t, const VecX& z, const VecX& zd, VecX& zdd,
                                     bool establish) {
  if (establish && any_established_ && std::abs(t - last_establish_time_) <= 1e-12) {
    // Re-establishing the same time (a starter's improvement pass): start again from the
    // memory that point started from.
    memory_ = memory_before_;
  }
  evaluate(t, z, zd, establish, trial_eval_, trial_next_);
  zdd = trial_eval_.zdd;
  if (establish) {
    // Commit by swapping: memory_before_ takes the memory this point started from, memory_ the
    // trial's; trial_next_ is written whole by the next evaluation.
    std::swap(memory_before_, memory_);
    std::swap(memory_, trial_next_);
    last_establish_time_ = t;
    any_established_ = true;
    established_eval_ = trial_eval_;
    if (on_establish_) on_establish_(established_eval_);
  }
}

std::vector<RunMessage> OccupantDynamics::take_messages() {
  std::vector<RunMessage> m;
  m.swap(messages_);
  return m;
}

PrintPoint OccupantDynamics::print_point() const {
  const Evaluation& ev = established_eval_;
  PrintPoint p;
  p.time = ev.t;
  const VehicleState& v = ev.vehicle;
  p.vehicle.displacement = v.sigma;
  p.vehicle.velocity = v.sigma_dot;
  p.vehicle.acceleration = v.sigma_ddot;
  const BodyKinematics body(geometry_, ev.z, ev.zd);
  for (int s = 0; s < kSegments; ++s) {
    const Segment seg = static_cast<Segment>(s);
    const PointKinematics& c = body.cg(seg);
    SegmentKinematics& k = p.segments[s];
    k.position = c.position;
    k.position_v = v.to_vehicle(c.position);
    k.velocity = c.velocity;
    k.acceleration = c.jacobian * ev.zdd + c.bias_acceleration;
    const int a = angle_index(seg);
    k.angles = ev.z.segment<3>(a);
    k.angle_rates = ev.zd.segment<3>(a);
    k.angle_accelerations = ev.zdd.segment<3>(a);
    const SegmentFrame& f = body.frame(seg);
    k.angular_velocity_b = f.alpha;
    k.angular_acceleration_b = f.euler.E * k.angle_accelerations + f.alpha_bias;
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

StepSample OccupantDynamics::step_sample() const {
  const Evaluation& ev = established_eval_;
  StepSample s;
  s.time = ev.t;
  const BodyKinematics body(geometry_, ev.z, ev.zd);
  const PointKinematics& head = body.cg(Segment::Head);
  const PointKinematics& torso = body.cg(Segment::Torso);
  s.head_acceleration = head.jacobian * ev.zdd + head.bias_acceleration;
  s.head_acceleration_b = body.frame(Segment::Head).euler.A * s.head_acceleration;
  const Vec3 chest = torso.jacobian * ev.zdd + torso.bias_acceleration;
  s.chest_acceleration_b = body.frame(Segment::Torso).euler.A * chest;
  const SegmentFrame& hf = body.frame(Segment::Head);
  s.head_angular_acceleration_b =
      hf.euler.E * ev.zdd.segment<3>(angle_index(Segment::Head)) + hf.alpha_bias;
  s.head_angle_accelerations = ev.zdd.segment<3>(angle_index(Segment::Head));
  s.ellipsoid_force = ev.contacts.ellipsoid_force;
  const int chest_ellipsoid = model_.designations.chest;
  s.chest_force = (chest_ellipsoid >= 1 && chest_ellipsoid <= kMaxEllipsoids)
                      ? ev.contacts.ellipsoid_force[chest_ellipsoid - 1]
                      : 0.0;
  for (int n = 0; n < kBeltSegments; ++n) s.belt_force[n] = ev.belts[n].force;
  s.relative_angles[0] = ev.joints[0].relative_angles;
  s.relative_angles[1] = ev.joints[1].relative_angles;
  return s;
}

}  // namespace hsri3d
