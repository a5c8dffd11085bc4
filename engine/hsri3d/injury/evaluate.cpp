// evaluate_injury (injury.h): the samples, the tolerances as used, the report's checks, page 5's
// probability and the modern criteria.
#include "hsri3d/injury/evaluation.h"
#include "hsri3d/injury/injury.h"

namespace hsri3d {

InjuryReport evaluate_injury(const RunResult& run, const InjuryOptions& opt) {
  const Model& m = run.model;
  validate_injury_input(m);
  InjuryReport r;
  r.options = opt;
  r.basis = (opt.basis == InjuryBasis::Steps && !run.steps.empty()) ? InjuryBasis::Steps
                                                                    : InjuryBasis::PrintPoints;
  std::vector<StepSample> from_points;  // on the steps, the run's own are read where they are
  const std::vector<StepSample>& s = injury_samples(run, r.basis, from_points);
  r.samples = s.size();
  const InjuryTolerances& tol = m.tolerances;
  r.flexible_torso = tol.flexible_torso;
  r.angle_limits.lower = tol.angle_lower;
  r.angle_limits.upper = tol.angle_upper;
  r.belt_tolerances = {combined_belt_tolerance(m, 0), combined_belt_tolerance(m, 1)};
  injury::evaluate_report_checks(s, m, opt, r);

  // Page 5: product of the three Y-card probabilities (PAGE4's PR).
  r.probability_given = m.probabilities.given;
  r.probabilities = m.probabilities.p;
  r.event_names = m.probabilities.names;
  r.probability = r.probabilities[0] * r.probabilities[1] * r.probabilities[2];

  injury::evaluate_modern_criteria(run, opt, r);
  return r;
}

}  // namespace hsri3d
