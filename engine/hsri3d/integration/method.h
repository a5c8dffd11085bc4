#pragma once
// The two kinds of method of report 4.4, one file per method behind these interfaces:
//   starters (R card field 3): establish the history of four points that a predictor-corrector
//     needs (runge_kutta_starter, euler_trapezoid_simpson);
//   predictor-correctors (R card field 4): advance one step from the history
//     (milne_hamming, adams_moulton).
// The step control around them (convergence, limits, halving, doubling) is the Integrator's.

#include <memory>

#include "hsri3d/integration/integrator_state.h"
#include "hsri3d/integration/step_context.h"

namespace hsri3d {

// Number of established points a predictor-corrector needs (z_{k,0} .. z_{k,-3}).
inline constexpr int kPredictorCorrectorPoints = 4;

class Starter {
 public:
  virtual ~Starter() = default;
  virtual const char* name() const = 0;

  // Establishes one or more points after the newest point of ctx.history (each with
  // establish=true, in time order, entered into the history), halving the step as its
  // convergence test requires. Called while the history holds fewer than four points at the
  // current spacing. Returns the number of points established. Throws SimulationError.
  virtual int advance(StepContext& ctx) = 0;
};

// One predictor-corrector rule. The Integrator calls, for each step of dt from point 0:
//   predict -> (accelerations at the prediction) -> [limits] -> correct -> (test (4.4.5)),
// repeating correct with the accelerations at the new trial values up to max_corrections()
// times, then accepted() once the new point is established.
class PredictorCorrector {
 public:
  explicit PredictorCorrector(int dimension) { own_memory_.resize(dimension); }
  virtual ~PredictorCorrector() = default;
  PredictorCorrector(const PredictorCorrector&) = delete;
  PredictorCorrector& operator=(const PredictorCorrector&) = delete;

  // What the rule carries from step to step lives in the run's state (IntegratorState): the
  // Integrator binds it here. Unbound, the rule keeps its own (tests of a rule alone).
  void bind(PredictorMemory& memory) { memory_ = &memory; }
  virtual const char* name() const = 0;

  // Corrections allowed before the step is halved: Milne-Hamming one, Adams-Moulton ten.
  virtual int max_corrections() const = 0;

  // The history has just been set up at a new uniform spacing dt (end of the starter, halving,
  // doubling): recompute whatever the rule keeps from step to step (Hamming's modifier).
  virtual void history_changed(const EstablishedHistory& h, double dt) = 0;

  // Writes the predicted point at t + dt, at which the accelerations are first evaluated.
  virtual void predict(const EstablishedHistory& h, double dt, VecX& z, VecX& zd) = 0;

  // One correction, given the accelerations at the current trial point (z, zd): overwrites
  // (z, zd) with the corrected values. The convergence test compares zd before and after.
  virtual void correct(const EstablishedHistory& h, double dt, const VecX& zdd, VecX& z,
                       VecX& zd) = 0;

  // The trial (z, zd) was accepted and entered into the history.
  virtual void accepted(const VecX& z, const VecX& zd) = 0;

  // Predicted minus corrected coordinates and velocities of the last accepted step (report PCX,
  // PCV, printed by debug switch 9).
  const VecX& predicted_minus_corrected_z() const { return memory_->pcx; }
  const VecX& predicted_minus_corrected_zd() const { return memory_->pcv; }

 protected:
  PredictorMemory& memory() { return *memory_; }

 private:
  PredictorMemory own_memory_;
  PredictorMemory* memory_ = &own_memory_;
};

}  // namespace hsri3d
