#include "hsri3d/simulation/simulate.h"

#include <fmt/format.h>

#include <cmath>
#include <ctime>
#include <optional>

#include "hsri3d/integration/integrator.h"
#include "hsri3d/mechanics/dynamics.h"
#include "hsri3d/simulation/finite_check.h"

namespace hsri3d {

RunResult simulate(const Model& model, const RunOptions& options) {
  RunResult result;
  result.model = model;
  OccupantDynamics dynamics(model, options.literal_negative_force_rule, options.debug);
  const double dt_print = model.controls.dt_print;
  const double eps = model.effective_time_epsilon();
  const double t_max = model.switches.t_max;

  // Recording (report STASH): every established point gives a StepSample; those on a multiple
  // of the print step give a PrintPoint. A point established again (a starter's improvement)
  // replaces its first recording.
  dynamics.set_on_establish([&](const Evaluation& ev) {
    StepSample sample = dynamics.step_sample();
    const double k = std::round(ev.t / dt_print);
    std::optional<PrintPoint> point;
    if (std::abs(ev.t - k * dt_print) <= eps && ev.t <= t_max + eps) {
      point = dynamics.print_point();
      point->time = k * dt_print;
    }
    // Nothing that is not finite is recorded: the run stops here, keeping the steps before.
    require_finite_step(ev.t, ev.z, ev.zd, ev.zdd, sample, point ? &*point : nullptr);
    result.stop_time = ev.t;
    if (options.record_steps) {
      if (!result.steps.empty() && std::abs(result.steps.back().time - ev.t) <= eps)
        result.steps.back() = std::move(sample);
      else
        result.steps.push_back(std::move(sample));
    }
    if (point) {
      PrintPoint& p = *point;
      if (!result.points.empty() && std::abs(result.points.back().time - p.time) <= eps) {
        result.points.back() = std::move(p);
      } else {
        if (options.on_print_point) options.on_print_point(p);
        result.points.push_back(std::move(p));
      }
    }
    for (auto& m : dynamics.take_messages()) result.messages.push_back(std::move(m));
  });

  const std::clock_t cpu_start = std::clock();
  const double cpu_limit_ms = model.controls.execution_time_limit_min * 60000.0;
  Integrator integrator(
      dynamics, IntegratorSettings::from_controls(model.controls, model.effective_time_epsilon()));
  try {
    if (options.debug) options.debug->set_time(0.0);
    integrator.start(0.0, dynamics.initial_z(), dynamics.initial_zd());
    while (integrator.time() < t_max - eps) {
      // A debug control word takes effect at the first step beyond its time (4.3).
      if (options.debug) options.debug->set_time(integrator.time() + eps);
      integrator.step();
      // Table 17, switch 9 level 1 (MAIN): step level, last established time, CPU time (ms).
      if (options.debug && options.debug->on(9, 1))
        options.debug->line(9, -1,
                            {double(integrator.level()), integrator.time(),
                             1000.0 * double(std::clock() - cpu_start) / CLOCKS_PER_SEC});
      if (options.debug && options.debug->on(9, 2)) {
        // XXX(1,k,1..3) PCV(k) PCX(k): the last integrated values and the predictor-corrector
        // differences of velocities and coordinates
        const auto& pc = integrator.predictor_corrector();
        for (int k = 0; k < integrator.z().size(); ++k)
          options.debug->line(
              9, k + 1,
              {integrator.z()[k], integrator.zd()[k], integrator.zdd()[k],
               pc.predicted_minus_corrected_zd()[k], pc.predicted_minus_corrected_z()[k]});
      }
      if (options.debug && options.debug->on(9, 3)) {
        // the time history of established values, J TT(J) z(J, k)
        const auto& h = integrator.history();
        for (int j = 0; j < h.size(); ++j) {
          const auto& pt = h[-j];
          options.debug->line(9, j + 1, &pt.t, 1);
          options.debug->line(9, j + 1, pt.z.data(), static_cast<int>(pt.z.size()));
        }
      }
      if (options.debug && options.debug->on(13, 1)) {
        // LIMIT: corrections used, convergence measure, activity load, extrapolation changes
        const auto& d = integrator.diagnostics();
        options.debug->line(13, d.corrections,
                            {d.convergence, d.limits.activity_load, d.limits.extrapolation_absolute,
                             d.limits.extrapolation_relative});
      }
      if (options.debug && options.debug->on(13, 2)) {
        // UA(k) and the extrapolated accelerations 4 z0 - 6 z-1 + 4 z-2 - z-3 (4.4.9)
        const auto& h = integrator.history();
        if (h.size() >= 4)
          for (int k = 0; k < integrator.zdd().size(); ++k)
            options.debug->line(13, k + 1,
                                {integrator.zdd()[k], 4 * h[0].zdd[k] - 6 * h[-1].zdd[k] +
                                                          4 * h[-2].zdd[k] - h[-3].zdd[k]});
      }
      if (options.debug && (options.debug->on(14, 1) || options.debug->on(14, 2)) &&
          integrator.at_print_time() && !result.steps.empty()) {
        // STASH: T TDCUR XHPP SII (severity index of the head resultant so far, g^2.5 s);
        // level 2: YHPP XCPP YCPP (head lateral, chest A-P, chest S-I), in/s^2
        double si = 0.0;
        for (size_t i = 1; i < result.steps.size(); ++i)
          si += std::pow(result.steps[i].head_acceleration.norm() / kStandardGravity, 2.5) *
                (result.steps[i].time - result.steps[i - 1].time);
        const StepSample& s = result.steps.back();
        options.debug->line(
            14, -1, {integrator.time(), integrator.step_size(), s.head_acceleration_b.x(), si});
        if (options.debug->on(14, 2))
          options.debug->line(
              14, 2,
              {s.head_acceleration_b.y(), s.chest_acceleration_b.x(), s.chest_acceleration_b.z()});
      }
      // Switch 3 level 1 (STASH): at print times, T KNTOT KNTACC KNTDUB.
      if (options.debug && options.debug->on(3, 1) && integrator.at_print_time()) {
        const auto& st = integrator.statistics();
        options.debug->line(3, -1,
                            {integrator.time(), double(st.steps), double(st.evaluations),
                             double(st.doubling_refused)});
        if (options.debug->on(3, 2)) {
          // ICOUNT: established steps at each halving level
          double counts[21];
          for (int i = 0; i < 21; ++i) counts[i] = double(st.steps_at_level[i]);
          options.debug->line(3, 2, counts, 21);
        }
      }
      if (cpu_limit_ms > 0.0) {
        const double used = 1000.0 * double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
        if (used > cpu_limit_ms) {
          const std::string msg =
              fmt::format("AT TIME = {:8.4f} RUN TIME LIMIT EXCEED {:6.0f} {:6.0f}",
                          integrator.time(), used, cpu_limit_ms);
          result.messages.push_back({RunMessage::Kind::Fatal, integrator.time(), msg});
          result.stop_reason = msg;
          break;
        }
      }
    }
    result.completed = result.stop_reason.empty();
  } catch (const SimulationError& e) {
    // A run that stops on a fatal error keeps what it established up to then.
    result.messages.push_back({RunMessage::Kind::Fatal, e.time(), e.what()});
    result.stop_reason = e.what();
    result.completed = false;
  }
  result.statistics = integrator.statistics();
  return result;
}

}  // namespace hsri3d
