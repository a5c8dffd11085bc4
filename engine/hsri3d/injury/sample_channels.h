#pragma once
// Channels of the injury samples (StepSample): one quantity over the samples as a Series,
// optionally filtered (the rotation of (2.3.3) into a segment's components is
// mechanics/rotation.h). Shared by the report's tolerance checks and the modern criteria.

#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

#include "hsri3d/injury/signal.h"
#include "hsri3d/simulation/time_history.h"

namespace hsri3d::injury {

inline constexpr double kRadToDeg = 180.0 / kPi;

using Extract = std::function<double(const StepSample&)>;

// One quantity over the samples, unfiltered.
Series channel(const std::vector<StepSample>& s, const Extract& f);
// A vector channel: each component filtered with `cfc` (0: none), then the resultant, scaled.
Series resultant(const std::vector<StepSample>& s, const std::function<Vec3(const StepSample&)>& v,
                 double scale, int cfc, double step);
// One quantity filtered with `cfc` (0: none) on a uniform `step` (0: uniform_step()).
Series scalar(const std::vector<StepSample>& s, const Extract& f, int cfc, double step);

// "LEFT SHOULDER BELT", "LEFT SEAT BELT": belt_name with "BELT" once.
std::string belt_label(int b);

}  // namespace hsri3d::injury
