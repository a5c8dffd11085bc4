#pragma once
// The integration of report 4.4 as MAIN drives it (Figure 46): a starter establishes the history
// of four points, then a predictor-corrector advances one established point per step, with the
// limits (4.4.9)-(4.4.10) after prediction, the convergence test (4.4.5) after correction,
// halving with the Bessel interpolation (4.4.7) up to the subdivision limit, and doubling (4.4.8)
// when convergence is fifty times better than required and CONTRL allows it.
//
// The driver (simulation/) calls start() once, then step() until time() reaches each print time
// (at_print_time() says when; print times are t0 + n dt_print and are always landed on exactly),
// reading z(), zd(), zdd() there.
//
// Established points and the establish=true contract (second_order_system.h): every established
// point is evaluated with establish=true exactly once, at its final values, in increasing time
// order, and that call's accelerations are the ones entered into the history. The Runge-Kutta
// starter establishes three points at once (its improvement iteration); step() then hands them
// out one per call, so the driver sees every established point, in order, through time(), z(),
// zd(), zdd() — but the system's establish=true call for a starter point may come up to two
// points before step() returns it. A driver that samples force-element state (which the
// establish call commits) should take it in the establish=true call itself.

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "hsri3d/integration/corrector_iteration.h"
#include "hsri3d/integration/established_history.h"
#include "hsri3d/integration/integrator_state.h"
#include "hsri3d/integration/limits.h"
#include "hsri3d/integration/method.h"
#include "hsri3d/integration/second_order_system.h"
#include "hsri3d/integration/step_context.h"
#include "hsri3d/integration/step_size_change.h"

namespace hsri3d {

struct IntegrationControls;  // model/model.h

// R card field 3.
enum class StarterMethod : int {
  EulerTrapezoidSimpson = 0,
  RalstonRungeKutta = 1,  // the normal one
  ClassicalRungeKutta = 2,
};

// R card field 4.
enum class PredictorCorrectorMethod : int {
  AdamsMoulton = 0,
  MilneHamming = 1,  // the normal one
};

struct IntegratorSettings {
  double dt_max = 0.0005;   // R1: the maximum integration step, s
  double dt_print = 0.005;  // R2: print step, an integral multiple of dt_max, s
  StarterMethod starter = StarterMethod::RalstonRungeKutta;
  PredictorCorrectorMethod predictor_corrector = PredictorCorrectorMethod::MilneHamming;
  double accel_min_magnitude = 0.0;         // R5: |zdd_k| below it is set to zero; 0 = off
  double velocity_change_limit = 0.0;       // R7: Delta V_lim of (4.4.10); 0 skips the test
  double extrapolation_change_limit = 0.0;  // R8: Delta zdd_lim of (4.4.9); 0 skips the test
  double velocity_convergence = 0.005;      // S1: epsilon_v of (4.4.5)
  double time_epsilon = 1e-6;               // S2: times closer than this are the same time
  int max_subdivisions = 10;                // S3: N_max, halvings of dt_max allowed (0..20)
  // S special card: relative weights of the coordinates in (4.4.5), (4.4.9), (4.4.10),
  // normalized here to add to one. Empty or all zero: equal weights.
  std::vector<double> weights;

  // From the R and S cards of a Model; time_epsilon as the run uses it (the Model derives it).
  static IntegratorSettings from_controls(const IntegrationControls& controls, double time_epsilon);
};

class Integrator {
 public:
  // Throws std::invalid_argument on inconsistent settings (dt_print not a multiple of dt_max,
  // N_max outside 0..20, wrong number of weights, negative weights, non-positive steps).
  // The first form keeps its state itself; the second works on `state`, which outlives it: a
  // state of a started integration (a copy taken between steps) goes on from where it was,
  // without start(), with the same settings and system as it was made with.
  Integrator(SecondOrderSystem& system, IntegratorSettings settings);
  Integrator(SecondOrderSystem& system, IntegratorSettings settings, IntegratorState& state);
  ~Integrator();
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  // Establishes t0 (accelerations with establish=true) with the initial coordinates and
  // velocities, and resets the step to dt_max, the history and the statistics.
  void start(double t0, const VecX& z0, const VecX& zd0);

  // Advances to the next established point (halving and doubling as needed). Throws
  // SimulationError: the subdivision limit (Table 19, at the last established time) or whatever
  // the system throws. After a throw the integrator must be started again.
  void step();

  // The current established point: the last one step() returned (t0 after start()).
  double time() const { return current().t; }
  const VecX& z() const { return current().z; }
  const VecX& zd() const { return current().zd; }
  const VecX& zdd() const { return current().zdd; }
  // Whether time() is a print time t0 + n dt_print (exactly, on the integer time grid).
  bool at_print_time() const;

  // The step the next point will be tried with, and its level (dt = dt_max / 2^level).
  double step_size() const { return context_->dt(); }
  int level() const { return context_->level(); }

  const IntegratorState& state() const { return state_; }
  const IntegratorStatistics& statistics() const { return state_.statistics; }
  const StepDiagnostics& diagnostics() const { return state_.diagnostics; }
  const EstablishedHistory& history() const { return state_.history; }
  const PredictorCorrector& predictor_corrector() const { return *pc_; }
  const Starter& starter() const { return *starter_; }
  const IntegratorSettings& settings() const { return settings_; }
  // The normalized weights mu-bar_k of (4.4.5).
  const VecX& weights() const { return weights_; }

 private:
  const EstablishedHistory::Point& current() const { return state_.history[-state_.pending]; }
  Integrator(SecondOrderSystem& system, IntegratorSettings settings,
             std::unique_ptr<IntegratorState> own, IntegratorState* bound);
  void make_context();
  void predictor_corrector_step();
  void halve();

  SecondOrderSystem& system_;
  IntegratorSettings settings_;
  VecX weights_;  // normalized
  std::int64_t print_ticks_ = 0;
  std::unique_ptr<IntegratorState> own_state_;  // the first constructor's
  IntegratorState& state_;
  std::unique_ptr<StepContext> context_;
  std::unique_ptr<Starter> starter_;
  std::unique_ptr<PredictorCorrector> pc_;
  BesselHalving halving_;
  Trial trial_;
};

}  // namespace hsri3d
