#pragma once
// ISO/TS 18571 objective rating of a computed curve (ours, the comparison C) against a measured
// one (the test, the reference T): corridor, phase, magnitude and slope scores, their weighted
// sum and its grade. docs/test-data.md states every definition and choice; the defaults below
// are the standard's values.
//
// Both curves are piecewise-linear signals (injury::Series). They are resampled by linear
// interpolation onto one uniform grid over the interval of evaluation (default 0.1 ms, the
// 10 kHz the standard works at), then:
//   corridor Z:  inner corridor a0 max|T|, outer b0 max|T|; a sample scores 1 inside the inner
//                corridor, 0 outside the outer, ((outer - d) / (outer - inner))^kZ between;
//                Z is the mean over the interval (unshifted curves).
//   phase E_P:   C is shifted against T by whole samples, up to eps_P* of the interval's
//                samples in either direction; the shift with the highest Pearson correlation of
//                the overlapping parts wins (the smallest on a tie). E_P = ((m* - |m|) / m*)^kP,
//                m* = eps_P* n, 0 when |m| >= m*.
//   magnitude E_M: the overlapping parts at that shift are aligned by dynamic time warping
//                (squared-difference cost, Sakoe-Chiba band of 10 % of their length); the error
//                eps_M = sum|C_w - T_w| / sum|T_w| along the warping path;
//                E_M = ((eps_M* - eps_M) / eps_M*)^kM, 0 beyond eps_M*.
//   slope E_S:   derivatives of the shifted parts (central differences, one-sided at the ends)
//                smoothed by a centred 9-point moving average (1, 3, 5, 7 points at the ends);
//                eps_S = sum|C' - T'| / sum|T'|; E_S = ((eps_S* - eps_S) / eps_S*)^kS.
//   rating R = wZ Z + wP E_P + wM E_M + wS E_S; grade excellent R > 0.94, good > 0.80,
//                fair > 0.58, else poor.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "hsri3d/injury/signal.h"

namespace hsri3d::correlation {

struct Iso18571Parameters {
  double a0 = 0.05;            // inner corridor half width, fraction of max|T|
  double b0 = 0.50;            // outer corridor half width, fraction of max|T|
  double k_z = 2.0;            // corridor exponent
  double max_shift = 0.2;      // eps_P*: largest allowed shift, fraction of the interval
  double k_p = 1.0;            // phase exponent
  double max_magnitude = 0.5;  // eps_M*
  double k_m = 1.0;            // magnitude exponent
  double max_slope = 2.0;      // eps_S*
  double k_s = 1.0;            // slope exponent
  double dtw_window = 0.1;     // Sakoe-Chiba band, fraction of the (shifted) length
  double w_z = 0.4, w_p = 0.2, w_m = 0.2, w_s = 0.2;
  double dt = 1e-4;  // s, resampling step (10 kHz)
};

enum class Grade { Excellent, Good, Fair, Poor };
Grade grade_of(double rating);
const char* grade_name(Grade g);  // "excellent", "good", "fair", "poor"

struct Iso18571Rating {
  double corridor = 0.0;
  double phase = 0.0;
  double magnitude = 0.0;
  double slope = 0.0;
  double rating = 0.0;
  Grade grade = Grade::Poor;
  // details
  long shift_samples = 0;    // positive: the comparison is late
  double time_shift = 0.0;   // s, shift_samples * dt
  double correlation = 0.0;  // Pearson coefficient at that shift
  double magnitude_error = 0.0;
  double slope_error = 0.0;
  double t_start = 0.0, t_end = 0.0;  // s, interval of evaluation
  std::size_t samples = 0;            // on the interval
};

struct RatingError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The rating of `comparison` against `reference` on [t_start, t_end]; a NaN bound means the
// interval both curves cover (its start or end). Throws RatingError when the interval is not
// covered by both curves, has fewer than 10 samples, or the reference is zero throughout.
Iso18571Rating rate_iso18571(const injury::Series& reference, const injury::Series& comparison,
                             double t_start, double t_end, const Iso18571Parameters& p = {});

// The pieces, on uniformly sampled values (exposed for the tests).
double corridor_score(const std::vector<double>& reference, const std::vector<double>& comparison,
                      const Iso18571Parameters& p);
struct Shift {
  long samples = 0;  // positive: comparison late (comparison[k + m] pairs with reference[k])
  double correlation = 0.0;
};
Shift best_shift(const std::vector<double>& reference, const std::vector<double>& comparison,
                 long max_samples);
double dtw_magnitude_error(const std::vector<double>& reference,
                           const std::vector<double>& comparison, double window);
std::vector<double> smoothed_slope(const std::vector<double>& x, double dt);

}  // namespace hsri3d::correlation
