// The neck and hip joints of report 2.7: elastic springs about the initial posture and stops.
#include <algorithm>
#include <cmath>

#include "hsri3d/mechanics/force_elements.h"

namespace hsri3d {

RelativeAngles relative_angles(const BodyKinematics& body, Segment i) {
  // (2.7.5): e_i = A_i A_1^T e_1; the relative yaw, pitch, roll are the Euler angles of
  // R = A_i A_1^T (2.7.6)-(2.7.12). They and their lever arms use five elements of R and of its
  // derivatives, (0,0) (0,1) (0,2) (1,2) (2,2); element (a, b) of P Q^T is row a of P dotted
  // with row b of Q, so only those five are formed.
  const EulerFrame& f1 = body.frame(Segment::Torso).euler;
  const EulerFrame& fi = body.frame(i).euler;
  struct Five {
    double r00, r01, r02, r12, r22;
  };
  auto five = [](const Mat3& P, const Mat3& Q) {
    return Five{P.row(0).dot(Q.row(0)), P.row(0).dot(Q.row(1)), P.row(0).dot(Q.row(2)),
                P.row(1).dot(Q.row(2)), P.row(2).dot(Q.row(2))};
  };
  const Five R = five(fi.A, f1.A);
  RelativeAngles ra;
  ra.angles = euler_angles(R.r00, R.r01, R.r02, R.r12, R.r22);
  ra.lever_arms.setZero();
  // Lever arms (2.7.15)-(2.7.17) by the chain rule on the three matrix elements used.
  // The three denominators inverted once: three divisions instead of eighteen (a division's
  // latency is that of a dozen multiplications).
  const double inverse_a = 1.0 / (R.r00 * R.r00 + R.r01 * R.r01);
  const double inverse_c = 1.0 / (R.r12 * R.r12 + R.r22 * R.r22);
  const double inverse_sp = 1.0 / std::sqrt(std::max(1e-300, 1.0 - R.r02 * R.r02));
  auto add = [&](int col, const Five& dR) {
    ra.lever_arms(0, col) = (R.r00 * dR.r01 - R.r01 * dR.r00) * inverse_a;
    ra.lever_arms(1, col) = -dR.r02 * inverse_sp;
    ra.lever_arms(2, col) = (R.r22 * dR.r12 - R.r12 * dR.r22) * inverse_c;
  };
  for (int j = 0; j < 3; ++j) {
    add(angle_index(Segment::Torso) + j, five(fi.A, f1.dA[j]));
    add(angle_index(i) + j, five(fi.dA[j], f1.A));
  }
  return ra;
}

namespace {

// A stop: linear spring beyond the stop angle with damping ramped in over 0.1 rad; never pulls
// (NOTES.md). `excess` is how far past the stop, `excess_rate` its rate. Returns the magnitude.
double stop_moment(double k, double damping, double excess, double excess_rate) {
  if (k <= 0.0 || excess <= 0.0) return 0.0;
  const double ramp = std::min(1.0, excess / 0.1);
  return std::max(0.0, k * excess + ramp * damping * excess_rate);
}

}  // namespace

void add_joint_forces(const Model& m, const ForceContext& ctx,
                      const std::array<Vec3, 2>& initial_angles, Vec12& Q,
                      std::array<JointState, 2>& out) {
  DebugSink* dbg = ctx.debug;
  Vec12 QJ = Vec12::Zero();
  const Segment seg[2] = {Segment::Head, Segment::Legs};
  for (int j = 0; j < 2; ++j) {
    const JointProperties& p = m.joints[j];
    const RelativeAngles ra = relative_angles(ctx.body, seg[j]);
    // The lever arms have two blocks of columns: the torso's angles and the segment's own.
    const int own = angle_index(seg[j]);
    const Vec3 rates = ra.lever_arms.middleCols<3>(3) * ctx.body.zd().segment<3>(3) +
                       ra.lever_arms.middleCols<3>(own) * ctx.body.zd().segment<3>(own);
    JointState& st = out[j];
    st.relative_angles = ra.angles;
    st.relative_rates = rates;
    // (2.7.13): elastic springs hold the initial relative posture.
    st.elastic_moment = -p.elastic.cwiseProduct(ra.angles - initial_angles[j]);
    // (2.7.14): stops. Yaw and roll symmetric; pitch upper (rearward) and lower (forward).
    st.stop_moment.setZero();
    const double yaw = ra.angles[0], pitch = ra.angles[1], roll = ra.angles[2];
    auto sgn = [](double x) { return x < 0.0 ? -1.0 : 1.0; };
    st.stop_moment[0] =
        -sgn(yaw) * stop_moment(p.yaw_stop_k, p.damping[0], std::abs(yaw) - p.yaw_stop_angle,
                                sgn(yaw) * rates[0]);
    if (pitch > p.pitch_upper_angle)
      st.stop_moment[1] =
          -stop_moment(p.pitch_upper_stop_k, p.damping[1], pitch - p.pitch_upper_angle, rates[1]);
    else if (pitch < -p.pitch_lower_angle)
      st.stop_moment[1] =
          stop_moment(p.pitch_lower_stop_k, p.damping[1], -p.pitch_lower_angle - pitch, -rates[1]);
    st.stop_moment[2] =
        -sgn(roll) * stop_moment(p.roll_stop_k, p.damping[2], std::abs(roll) - p.roll_stop_angle,
                                 sgn(roll) * rates[2]);
    if (dbg && dbg->on(4, 3)) {
      // ATHA ENPSI DPSI ENPHI DPHI (2.7.8)-(2.7.12) and the lever arms PDA (torso and own angles)
      const Mat3 R =
          ctx.body.frame(seg[j]).euler.A * ctx.body.frame(Segment::Torso).euler.A.transpose();
      dbg->line(4, j + 1, {-R(0, 2), R(0, 1), R(0, 0), R(1, 2), R(2, 2)});
      for (int a = 0; a < 3; ++a) {
        const double pda[6] = {ra.lever_arms(a, 3),
                               ra.lever_arms(a, 4),
                               ra.lever_arms(a, 5),
                               ra.lever_arms(a, angle_index(seg[j])),
                               ra.lever_arms(a, angle_index(seg[j]) + 1),
                               ra.lever_arms(a, angle_index(seg[j]) + 2)};
        dbg->line(4, 10 * (j + 1) + a + 1, pda, 6);
      }
    }
    // Q_J = sum of restoring moments times lever arms (2.4.9).
    const Vec3 total = st.elastic_moment + st.stop_moment;
    QJ.segment<3>(3).noalias() += ra.lever_arms.middleCols<3>(3).transpose() * total;
    QJ.segment<3>(own).noalias() += ra.lever_arms.middleCols<3>(own).transpose() * total;
    if (dbg && dbg->on(4, 1))
      dbg->line(4, j + 1,
                {ra.angles[0], rates[0], st.elastic_moment[0], st.stop_moment[0], ra.angles[1],
                 rates[1], st.elastic_moment[1], st.stop_moment[1], ra.angles[2], rates[2],
                 st.elastic_moment[2], st.stop_moment[2]});
  }
  Q += QJ;
  // Table 17, switch 4 level 2: QJ, the joint generalized force vector.
  if (dbg && dbg->on(4, 2)) dbg->line(4, -1, QJ.data(), kDof);
}

}  // namespace hsri3d
