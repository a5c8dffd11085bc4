#pragma once
// A run (report MAIN, Figure 46) as a value: the constant Model, the options, the State and what
// has been recorded so far. Made at t = 0 (the initial point established), it is advanced by
// advance(until), as far as the run's T_max; a copy is a snapshot: advancing the copy gives the
// same results as advancing the original (tests/regression/snapshot_test.cpp). Studies run one
// Run per variant; the Python module continues a copy.
//
// Each advance() puts the occupant behind the integrators' contract (OccupantSystem), binds an
// Integrator to the State, steps it, records at every established point (STASH: the step sample;
// at print times the print point), and prints the debug lines of MAIN. A fatal error (Table 19)
// or the execution time limit ends the run; what it established up to then is kept.

#include <memory>

#include "hsri3d/mechanics/occupant.h"
#include "hsri3d/model/model.h"
#include "hsri3d/simulation/recording.h"
#include "hsri3d/simulation/run_options.h"
#include "hsri3d/simulation/state.h"
#include "hsri3d/simulation/time_history.h"

namespace hsri3d {

class Run {
 public:
  // Starts the run: establishes t = 0 from the model's initial conditions. Throws
  // std::invalid_argument on integration controls that cannot be run (integration/integrator.h);
  // a fatal error at t = 0 ends the run (ended(), result().stop_reason).
  explicit Run(const Model& model, RunOptions options = {});
  explicit Run(std::shared_ptr<const Model> model, RunOptions options = {});

  // Integrates until the last established time reaches `until` (a print time is met exactly)
  // or the run's T_max, whichever comes first. Returns false once the run has ended.
  bool advance(double until);
  // To T_max.
  bool finish();

  // Reached T_max, or stopped by a fatal error or the execution time limit.
  bool ended() const { return ended_; }
  double time() const { return result_.stop_time; }
  const Model& model() const { return *model_; }
  const State& state() const { return state_; }
  const RunOptions& options() const { return options_; }
  // What is recorded up to time(): print points, step samples, messages, counters.
  const RunResult& result() const { return result_; }
  RunResult take_result() &&;

 private:
  template <typename Body>
  void with_engine(Body&& body);
  void record(const ThreeSegmentOccupant& occupant, const Evaluation& ev);

  std::shared_ptr<const Model> model_;
  std::shared_ptr<const ThreeSegmentOccupant> occupant_;  // constant: shared by copies
  PrintTimes print_times_;                                // the model's print times (STASH)
  RunOptions options_;
  State state_;
  RunResult result_;
  double cpu_ms_ = 0.0;  // processor time of the run so far (the S card's execution limit)
  bool ended_ = false;
};

}  // namespace hsri3d
