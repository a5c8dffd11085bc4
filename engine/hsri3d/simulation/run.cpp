#include "hsri3d/simulation/run.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <optional>
#include <utility>

#include "hsri3d/integration/integrator.h"
#include "hsri3d/simulation/finite_check.h"
#include "hsri3d/simulation/main_debug.h"
#include "hsri3d/simulation/occupant_system.h"
#include "hsri3d/simulation/recording.h"

namespace hsri3d {

Run::Run(const Model& model, RunOptions options)
    : Run(std::make_shared<const Model>(model), std::move(options)) {}

Run::Run(std::shared_ptr<const Model> model, RunOptions options)
    : model_(std::move(model)),
      occupant_(std::make_shared<const ThreeSegmentOccupant>(*model_,
                                                             options.literal_negative_force_rule)),
      print_times_(*model_),
      options_(std::move(options)),
      state_(State::initial(*occupant_)) {
  result_.model = *model_;
  with_engine([&](Integrator& integrator, const ThreeSegmentOccupant& occupant) {
    if (options_.debug) options_.debug->set_time(0.0);
    integrator.start(0.0, occupant.initial_z(), occupant.initial_zd());
  });
}

// Binds the occupant and an integrator to the State, runs `body` with them, and ends the run on
// a fatal error (keeping what was established before it).
template <typename Body>
void Run::with_engine(Body&& body) {
  const Model& m = *model_;
  OccupantSystem system(*occupant_, state_.occupant, options_.debug);
  system.set_on_establish([&](const Evaluation& ev) { record(*occupant_, ev); });
  Integrator integrator(system,
                        IntegratorSettings::from_controls(m.controls, m.effective_time_epsilon()),
                        state_.integration);
  try {
    body(integrator, *occupant_);
  } catch (const SimulationError& e) {
    result_.messages.push_back({RunMessage::Kind::Fatal, e.time(), e.what()});
    result_.stop_reason = e.what();
    ended_ = true;
  }
  result_.statistics = state_.integration.statistics;
}

// STASH: every established point gives a StepSample; those on a multiple of the print step give
// a PrintPoint. A point established again (a starter's improvement) replaces its first recording.
void Run::record(const ThreeSegmentOccupant& occupant, const Evaluation& ev) {
  const double eps = print_times_.epsilon();
  StepSample sample = step_sample(occupant, ev);
  std::optional<PrintPoint> point;
  if (const std::optional<double> printed = print_times_.of(ev.t)) {
    point = print_point(occupant, ev);
    point->time = *printed;
  }
  // Nothing that is not finite is recorded: the run stops here, keeping the steps before.
  require_finite_step(ev.t, ev.z, ev.zd, ev.zdd, sample, point ? &*point : nullptr);
  result_.stop_time = ev.t;
  if (options_.record_steps) {
    if (!result_.steps.empty() && std::abs(result_.steps.back().time - ev.t) <= eps)
      result_.steps.back() = std::move(sample);
    else
      result_.steps.push_back(std::move(sample));
  }
  if (point) {
    PrintPoint& p = *point;
    if (!result_.points.empty() && std::abs(result_.points.back().time - p.time) <= eps) {
      result_.points.back() = std::move(p);
    } else {
      if (options_.on_print_point) options_.on_print_point(p);
      result_.points.push_back(std::move(p));
    }
  }
  take_new_warnings(ev, state_.occupant, result_.messages);
}

namespace {

// The run's processor time (the S card's execution limit, and debug switch 9), in ms: that of
// the thread that advances it (a study runs several at once in one process), from `before`, the
// time of the run's earlier advances. Reading it is a system call (1.3 us on the machine of
// docs/performance.md, a quarter of a step's cost); reading the wall clock is not (26 ns), and a
// thread cannot have had more processor time than the wall time that passed. So the processor
// clock is read at a step only once the wall clock says the limit may have been reached.
class ProcessorClock {
 public:
  explicit ProcessorClock(double before)
      : before_(before), cpu_start_(thread_cpu_ms()), wall_start_(Wall::now()) {}
  double now() const { return before_ + thread_cpu_ms() - cpu_start_; }
  bool may_exceed(double limit_ms) const {
    return before_ + std::chrono::duration<double, std::milli>(Wall::now() - wall_start_).count() >
           limit_ms;
  }

 private:
  using Wall = std::chrono::steady_clock;
  static double thread_cpu_ms() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return 1e3 * double(ts.tv_sec) + 1e-6 * double(ts.tv_nsec);
  }
  double before_, cpu_start_;
  Wall::time_point wall_start_;
};

}  // namespace

bool Run::advance(double until) {
  if (ended_) return false;
  const Model& m = *model_;
  const double eps = m.effective_time_epsilon();
  const double t_max = m.switches.t_max;
  const double stop = std::min(until, t_max);
  const ProcessorClock cpu(cpu_ms_);
  const double cpu_limit_ms = m.controls.execution_time_limit_min * 60000.0;
  with_engine([&](Integrator& integrator, const ThreeSegmentOccupant&) {
    while (integrator.time() < stop - eps) {
      // A debug control word takes effect at the first step beyond its time (4.3).
      if (options_.debug) options_.debug->set_time(integrator.time() + eps);
      integrator.step();
      if (options_.debug) print_main_debug(*options_.debug, integrator, result_.steps, cpu.now());
      if (cpu_limit_ms > 0.0 && cpu.may_exceed(cpu_limit_ms)) {
        const double used = cpu.now();
        if (used > cpu_limit_ms) {
          const std::string msg =
              fmt::format("AT TIME = {:8.4f} RUN TIME LIMIT EXCEED {:6.0f} {:6.0f}",
                          integrator.time(), used, cpu_limit_ms);
          result_.messages.push_back({RunMessage::Kind::Fatal, integrator.time(), msg});
          result_.stop_reason = msg;
          ended_ = true;
          return;
        }
      }
    }
    if (integrator.time() >= t_max - eps) {
      ended_ = true;
      result_.completed = true;
    }
  });
  cpu_ms_ = cpu.now();
  return !ended_;
}

bool Run::finish() { return advance(model_->switches.t_max); }

RunResult Run::take_result() && { return std::move(result_); }

}  // namespace hsri3d
