#pragma once
// The two halves of evaluate_injury (injury.h): the report's tolerance checks of page 4 on the
// injury samples (report_checks.cpp) and the modern criteria on the integrator's steps
// (modern_criteria.cpp).

#include <vector>

#include "hsri3d/injury/injury.h"

namespace hsri3d::injury {

// Appends page 4's tolerance checks, in page 4's order, and the severity index to `report`.
void evaluate_report_checks(const std::vector<StepSample>& samples, const Model& model,
                            const InjuryOptions& options, InjuryReport& report);

// Appends the modern criteria (HIC, clips, peaks) to `report`.
void evaluate_modern_criteria(const RunResult& run, const InjuryOptions& options,
                              InjuryReport& report);

}  // namespace hsri3d::injury
