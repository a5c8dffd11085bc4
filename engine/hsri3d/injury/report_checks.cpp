// The report's injury quantities and their tolerance tests (Table 15 page 4; subroutines STASH,
// SPX, SPY and EXCES of Table 23).
#include <fmt/format.h>

#include <algorithm>

#include "hsri3d/injury/evaluation.h"
#include "hsri3d/injury/sample_channels.h"

namespace hsri3d::injury {

void evaluate_report_checks(const std::vector<StepSample>& s, const Model& m,
                            const InjuryOptions& opt, InjuryReport& r) {
  const InjuryTolerances& tol = m.tolerances;
  const double g = kStandardGravity;
  const int rc = opt.report_cfc;
  const double step = opt.filter_step;

  // EXCES's debug printout (switch 16 level 2): IQT IE TOL F, then TIM(i) QT(i).
  auto debug_history = [&](int iqt, int ie, double tol_value, ExceedMode mode, const Series& x) {
    if (opt.debug == nullptr || !opt.debug->on(16, 2)) return;
    opt.debug->line(16, iqt, {double(ie), tol_value, double(static_cast<int>(mode))});
    std::vector<double> pairs;
    pairs.reserve(2 * x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      pairs.push_back(x.t[i]);
      pairs.push_back(x.x[i]);
    }
    opt.debug->line(16, iqt, pairs.data(), static_cast<int>(pairs.size()));
  };
  auto add = [&](std::string q, std::string unit, const Series& x, double t, ExceedMode mode,
                 int wc) {
    debug_history(static_cast<int>(r.checks.size()) + 1, wc, t, mode, x);
    ToleranceCheck c;
    c.quantity = std::move(q);
    c.unit = std::move(unit);
    c.tolerance = t;
    c.mode = mode;
    c.weighting = wc;
    c.peak = injury::peak_magnitude(x);
    c.excursions = injury::excursions(x, t, mode, opt.crossing);
    r.checks.push_back(std::move(c));
  };

  if (!s.empty()) {
    // 1. Severity index (Gadd): running integral of a^2.5, a in g.
    const Series head_g =
        opt.severity_from_resultant
            ? resultant(
                  s, [](const StepSample& p) { return p.head_acceleration_b; }, 1.0 / g, rc, step)
            : scalar(
                  s, [&](const StepSample& p) { return p.head_acceleration_b.x() / g; }, rc, step);
    const Series si = injury::severity_index_history(head_g);
    r.severity_index = si.x.empty() ? 0.0 : si.x.back();
    add("SEVERITY INDEX", "G**2.5 SEC", si, tol.severity_index, ExceedMode::Above, 22);

    // 2-3. Neck and hip relative angles against their lower and upper limits (X forms 1, 2).
    for (int j = 0; j < 2; ++j)
      for (int a : {0, 1, 2}) {
        const Series ang = scalar(
            s, [&](const StepSample& p) { return p.relative_angles[j][a] * kRadToDeg; }, rc, step);
        debug_history(static_cast<int>(r.checks.size()) + 1, 0, tol.angle_upper[j][a],
                      ExceedMode::Above, ang);
        ToleranceCheck c;
        c.quantity = fmt::format("{} {} ANGLE", j == 0 ? "NECK" : "HIP",
                                 a == 0   ? "YAW"
                                 : a == 1 ? "PITCH"
                                          : "ROLL");
        c.unit = "DEG";
        c.tolerance = tol.angle_upper[j][a];
        c.mode = ExceedMode::Above;
        c.weighting = 0;
        c.peak = injury::peak_magnitude(ang);
        c.excursions = injury::excursions(ang, tol.angle_upper[j][a], ExceedMode::Above);
        auto low = injury::excursions(ang, tol.angle_lower[j][a], ExceedMode::Below);
        c.excursions.insert(c.excursions.end(), low.begin(), low.end());
        std::stable_sort(
            c.excursions.begin(), c.excursions.end(),
            [](const Excursion& l, const Excursion& rr) { return l.start < rr.start; });
        c.range = true;
        c.lower = tol.angle_lower[j][a];
        r.checks.push_back(std::move(c));
      }

    // 4. Head pitch acceleration, compared in deg/s^2 as the report (DONTOL): the second
    // derivative of the head's pitch angle (the report's), or about the head's j2 axis.
    const bool euler_pitch = opt.head_pitch == HeadPitch::EulerAngle;
    add("HEAD PITCH ACCELERATION", "DEG/SEC**2",
        scalar(
            s,
            [&](const StepSample& p) {
              return (euler_pitch ? p.head_angle_accelerations.y()
                                  : p.head_angular_acceleration_b.y()) *
                     kRadToDeg;
            },
            rc, step),
        tol.pitch_concussion * kRadToDeg, ExceedMode::Magnitude, 12);
    // 5. Head lateral acceleration (SPY's YHPP), head j2 component.
    add("HEAD SIDE ACCELERATION", "G",
        scalar(
            s, [&](const StepSample& p) { return p.head_acceleration_b.y() / g; }, rc, step),
        tol.head_side_accel, ExceedMode::Magnitude, 1);
    // 6. Chest anterior-posterior acceleration (SPY's XCPP), torso i1 component.
    add("CHEST FORWARD ACCELERATION", "G",
        scalar(
            s, [&](const StepSample& p) { return p.chest_acceleration_b.x() / g; }, rc, step),
        tol.chest_ap_accel, ExceedMode::Magnitude, 4);
    // 7. Chest load: contact force on the K-card chest ellipsoid.
    if (const int ch = m.designations.chest; ch >= 1 && ch <= kMaxEllipsoids)
      add("CHEST LOAD", "LB",
          scalar(
              s, [&](const StepSample& p) { return p.ellipsoid_force[ch - 1]; }, rc, step),
          tol.chest_force, ExceedMode::Above, 13);
    // 8-9. Combined shoulder-belt and lap-belt loads (SUMRY's SBEL) against the pair tolerances.
    const char* pair_name[2] = {"SHOULDER BELT LOAD", "PELVIC BELT LOAD"};
    for (int pair = 0; pair < 2; ++pair) {
      if (!m.belts[2 * pair].used && !m.belts[2 * pair + 1].used) continue;
      add(pair_name[pair], "LB",
          scalar(
              s,
              [&](const StepSample& p) {
                return p.belt_force[2 * pair] + p.belt_force[2 * pair + 1];
              },
              rc, step),
          r.belt_tolerances[pair], ExceedMode::Above, 1);
    }
    // 10. Each belt with its own M field 8 tolerance, when given.
    for (int b = 0; b < kBeltSegments; ++b)
      if (m.belts[b].used && m.belts[b].tolerance > 0.0)
        add(belt_label(b) + " LOAD", "LB",
            scalar(
                s, [&](const StepSample& p) { return p.belt_force[b]; }, rc, step),
            m.belts[b].tolerance, ExceedMode::Above, 1);
    // 11. Knee load: contact force on the K-card knee ellipsoid.
    if (const int kn = m.designations.knee; kn >= 1 && kn <= kMaxEllipsoids)
      add("KNEE LOAD", "LB",
          scalar(
              s, [&](const StepSample& p) { return p.ellipsoid_force[kn - 1]; }, rc, step),
          tol.knee_force, ExceedMode::Above, 12);
    // 12. Chest superior-inferior acceleration (SPY's ZCPP), torso k1 component.
    add("CHEST S-I ACCELERATION", "G",
        scalar(
            s, [&](const StepSample& p) { return p.chest_acceleration_b.z() / g; }, rc, step),
        tol.chest_si_accel, ExceedMode::Magnitude, 16);
  }
}

}  // namespace hsri3d::injury
