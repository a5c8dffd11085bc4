#include "hsri3d/simulation/main_debug.h"

#include <cmath>

namespace hsri3d {

void print_main_debug(DebugOutput& d, const Integrator& integrator,
                      const std::vector<StepSample>& steps, double cpu_ms) {
  // Table 17, switch 9 level 1 (MAIN): step level, last established time, CPU time (ms).
  if (d.on(9, 1)) d.line(9, -1, {double(integrator.level()), integrator.time(), cpu_ms});
  if (d.on(9, 2)) {
    // XXX(1,k,1..3) PCV(k) PCX(k): the last integrated values and the predictor-corrector
    // differences of velocities and coordinates
    const auto& pc = integrator.predictor_corrector();
    for (int k = 0; k < integrator.z().size(); ++k)
      d.line(9, k + 1,
             {integrator.z()[k], integrator.zd()[k], integrator.zdd()[k],
              pc.predicted_minus_corrected_zd()[k], pc.predicted_minus_corrected_z()[k]});
  }
  if (d.on(9, 3)) {
    // the time history of established values, J TT(J) z(J, k)
    const auto& h = integrator.history();
    for (int j = 0; j < h.size(); ++j) {
      const auto& pt = h[-j];
      d.line(9, j + 1, &pt.t, 1);
      d.line(9, j + 1, pt.z.data(), static_cast<int>(pt.z.size()));
    }
  }
  if (d.on(13, 1)) {
    // LIMIT: corrections used, convergence measure, activity load, extrapolation changes
    const auto& g = integrator.diagnostics();
    d.line(13, g.corrections,
           {g.convergence, g.limits.activity_load, g.limits.extrapolation_absolute,
            g.limits.extrapolation_relative});
  }
  if (d.on(13, 2)) {
    // UA(k) and the extrapolated accelerations 4 z0 - 6 z-1 + 4 z-2 - z-3 (4.4.9)
    const auto& h = integrator.history();
    if (h.size() >= 4)
      for (int k = 0; k < integrator.zdd().size(); ++k)
        d.line(13, k + 1,
               {integrator.zdd()[k],
                4 * h[0].zdd[k] - 6 * h[-1].zdd[k] + 4 * h[-2].zdd[k] - h[-3].zdd[k]});
  }
  if ((d.on(14, 1) || d.on(14, 2)) && integrator.at_print_time() && !steps.empty()) {
    // STASH: T TDCUR XHPP SII (severity index of the head resultant so far, g^2.5 s);
    // level 2: YHPP XCPP YCPP (head lateral, chest A-P, chest S-I), in/s^2
    double si = 0.0;
    for (size_t i = 1; i < steps.size(); ++i)
      si += std::pow(steps[i].head_acceleration.norm() / kStandardGravity, 2.5) *
            (steps[i].time - steps[i - 1].time);
    const StepSample& s = steps.back();
    d.line(14, -1, {integrator.time(), integrator.step_size(), s.head_acceleration_b.x(), si});
    if (d.on(14, 2))
      d.line(14, 2,
             {s.head_acceleration_b.y(), s.chest_acceleration_b.x(), s.chest_acceleration_b.z()});
  }
  // Switch 3 level 1 (STASH): at print times, T KNTOT KNTACC KNTDUB.
  if (d.on(3, 1) && integrator.at_print_time()) {
    const auto& st = integrator.statistics();
    d.line(
        3, -1,
        {integrator.time(), double(st.steps), double(st.evaluations), double(st.doubling_refused)});
    if (d.on(3, 2)) {
      // ICOUNT: established steps at each halving level
      double counts[21];
      for (int i = 0; i < 21; ++i) counts[i] = double(st.steps_at_level[i]);
      d.line(3, 2, counts, 21);
    }
  }
}

}  // namespace hsri3d
