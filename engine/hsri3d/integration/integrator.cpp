#include "hsri3d/integration/integrator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "hsri3d/integration/adams_moulton.h"
#include "hsri3d/integration/convergence.h"
#include "hsri3d/integration/euler_trapezoid_simpson.h"
#include "hsri3d/integration/milne_hamming.h"
#include "hsri3d/integration/rule_coefficients.h"
#include "hsri3d/integration/runge_kutta_starter.h"
#include "hsri3d/model/model.h"

namespace hsri3d {

IntegratorSettings IntegratorSettings::from_controls(const IntegrationControls& controls,
                                                     double time_epsilon) {
  IntegratorSettings s;
  s.dt_max = controls.dt_max;
  s.dt_print = controls.dt_print;
  if (controls.starter < 0 || controls.starter > 2)
    throw std::invalid_argument("R card field 3: starting method code must be 0, 1 or 2, not " +
                                std::to_string(controls.starter));
  s.starter = static_cast<StarterMethod>(controls.starter);
  if (controls.predictor_corrector < 0 || controls.predictor_corrector > 1)
    throw std::invalid_argument("R card field 4: predictor-corrector code must be 0 or 1, not " +
                                std::to_string(controls.predictor_corrector));
  s.predictor_corrector = static_cast<PredictorCorrectorMethod>(controls.predictor_corrector);
  s.accel_min_magnitude = controls.accel_min_magnitude;
  s.velocity_change_limit = controls.velocity_change_limit;
  s.extrapolation_change_limit = controls.extrapolation_change_limit;
  s.velocity_convergence = controls.velocity_convergence;
  s.time_epsilon = time_epsilon;
  s.max_subdivisions = controls.max_subdivisions;
  s.weights.assign(controls.weights.begin(), controls.weights.end());
  return s;
}

namespace {

VecX normalized_weights(const std::vector<double>& w, int n) {
  if (w.empty()) return VecX::Constant(n, 1.0 / n);
  if (static_cast<int>(w.size()) != n)
    throw std::invalid_argument("integration weights: " + std::to_string(w.size()) + " given for " +
                                std::to_string(n) + " coordinates");
  double sum = 0.0;
  for (double x : w) {
    if (x < 0.0) throw std::invalid_argument("integration weights must not be negative");
    sum += x;
  }
  if (sum == 0.0) return VecX::Constant(n, 1.0 / n);
  VecX mu(n);
  for (int k = 0; k < n; ++k) mu[k] = w[k] / sum;
  return mu;
}

std::unique_ptr<Starter> make_starter(StarterMethod m, int n) {
  switch (m) {
    case StarterMethod::EulerTrapezoidSimpson:
      return std::make_unique<EulerTrapezoidSimpsonStarter>(n);
    case StarterMethod::RalstonRungeKutta:
      return std::make_unique<RungeKuttaStarter>(rule::RungeKuttaConstants::ralston(), "MOD. RK",
                                                 n);
    case StarterMethod::ClassicalRungeKutta:
      return std::make_unique<RungeKuttaStarter>(rule::RungeKuttaConstants::classical(), "RK", n);
  }
  throw std::invalid_argument("unknown starting method");
}

std::unique_ptr<PredictorCorrector> make_predictor_corrector(PredictorCorrectorMethod m, int n) {
  switch (m) {
    case PredictorCorrectorMethod::AdamsMoulton:
      return std::make_unique<AdamsMoulton>(n);
    case PredictorCorrectorMethod::MilneHamming:
      return std::make_unique<MilneHamming>(n);
  }
  throw std::invalid_argument("unknown predictor-corrector");
}

}  // namespace

Integrator::Integrator(SecondOrderSystem& system, IntegratorSettings settings)
    : Integrator(system, std::move(settings), std::make_unique<IntegratorState>(system.size()),
                 nullptr) {}

Integrator::Integrator(SecondOrderSystem& system, IntegratorSettings settings,
                       IntegratorState& state)
    : Integrator(system, std::move(settings), nullptr, &state) {}

Integrator::Integrator(SecondOrderSystem& system, IntegratorSettings settings,
                       std::unique_ptr<IntegratorState> own, IntegratorState* bound)
    : system_(system),
      settings_(std::move(settings)),
      own_state_(std::move(own)),
      state_(bound ? *bound : *own_state_),
      halving_(system.size()),
      trial_(system.size()) {
  const int n = system.size();
  if (state_.history.dimension() != n || state_.predictor.pcx.size() != n)
    throw std::invalid_argument("integrator state: made for " +
                                std::to_string(state_.history.dimension()) +
                                " coordinates, the system has " + std::to_string(n));
  if (!(settings_.dt_max > 0.0)) throw std::invalid_argument("maximum time step must be positive");
  if (!(settings_.dt_print > 0.0)) throw std::invalid_argument("print time step must be positive");
  const double multiple = std::round(settings_.dt_print / settings_.dt_max);
  const double tolerance = std::max(settings_.time_epsilon, 1e-12 * settings_.dt_print);
  if (multiple < 1.0 || std::abs(settings_.dt_print - multiple * settings_.dt_max) > tolerance)
    throw std::invalid_argument(
        "print time step must be an integral multiple of the maximum "
        "time step");
  if (settings_.max_subdivisions < 0 || settings_.max_subdivisions > TimeGrid::kFinestLevel)
    throw std::invalid_argument("maximum number of time subdivisions must be 0 to 20");
  weights_ = normalized_weights(settings_.weights, n);
  print_ticks_ = static_cast<std::int64_t>(multiple) * TimeGrid::ticks_per_step(0);
  starter_ = make_starter(settings_.starter, n);
  pc_ = make_predictor_corrector(settings_.predictor_corrector, n);
  pc_->bind(state_.predictor);
  make_context();
}

void Integrator::make_context() {
  context_ = std::make_unique<StepContext>(
      system_, state_.history, TimeGrid{state_.t0, settings_.dt_max}, settings_.max_subdivisions,
      weights_, settings_.velocity_convergence, settings_.accel_min_magnitude, state_.statistics,
      state_.level);
}

Integrator::~Integrator() = default;

void Integrator::start(double t0, const VecX& z0, const VecX& zd0) {
  const int n = system_.size();
  if (z0.size() != n || zd0.size() != n)
    throw std::invalid_argument("initial coordinates and velocities must have " +
                                std::to_string(n) + " components");
  state_.statistics = IntegratorStatistics{};
  state_.diagnostics = StepDiagnostics{};
  state_.t0 = t0;
  state_.level = 0;
  state_.predictor.resize(n);
  make_context();
  state_.history.clear();
  state_.pending = 0;
  context_->establish(0, z0, zd0, trial_.zdd);
  state_.started = true;
}

bool Integrator::at_print_time() const { return current().tick % print_ticks_ == 0; }

void Integrator::step() {
  if (!state_.started) throw std::logic_error("Integrator::step() before start()");
  if (state_.pending > 0) {
    --state_.pending;
    return;
  }
  state_.diagnostics = StepDiagnostics{};
  if (state_.history.size() < kPredictorCorrectorPoints) {
    state_.pending = starter_->advance(*context_) - 1;
    if (state_.history.size() >= kPredictorCorrectorPoints)
      pc_->history_changed(state_.history, context_->dt());
    return;
  }
  predictor_corrector_step();
}

void Integrator::halve() {
  context_->halve_step();
  halving_.apply(*context_);
  pc_->history_changed(state_.history, context_->dt());
}

void Integrator::predictor_corrector_step() {
  StepContext& ctx = *context_;
  for (;;) {
    const double dt = ctx.dt();
    trial_.tick = state_.history[0].tick + ctx.step_ticks();
    trial_.t = ctx.grid.time(trial_.tick);
    pc_->predict(state_.history, dt, trial_.z, trial_.zd);
    ctx.evaluate(trial_.t, trial_.z, trial_.zd, trial_.zdd, false);
    // LIMIT: after prediction, before correction.
    const LimitResult limits =
        check_limits(state_.history, weights_, dt, trial_.zdd, settings_.velocity_change_limit,
                     settings_.extrapolation_change_limit);
    if (!limits.passed()) {
      halve();
      continue;
    }
    const CorrectionResult r = iterate_corrections(
        ctx, trial_, pc_->max_corrections(),
        [&](const VecX& zdd, VecX& z, VecX& zd) { pc_->correct(state_.history, dt, zdd, z, zd); });
    if (!r.converged) {
      halve();
      continue;
    }
    ctx.establish(trial_.tick, trial_.z, trial_.zd, trial_.zdd);
    pc_->accepted(trial_.z, trial_.zd);
    ctx.count_established(1);
    state_.diagnostics.convergence = r.measure;
    state_.diagnostics.corrections = r.corrections;
    state_.diagnostics.limits = limits;
    // (4.4.8) when convergence is fifty times better than required and CONTRL allows it.
    if (r.measure <= settings_.velocity_convergence / kDoublingMargin) {
      if (doubling_conditions(ctx, print_ticks_).all()) {
        ctx.double_step();
        double_interval(state_.history);
        pc_->history_changed(state_.history, ctx.dt());
        state_.diagnostics.doubled = true;
      } else {
        ++state_.statistics.doubling_refused;
      }
    }
    return;
  }
}

}  // namespace hsri3d
