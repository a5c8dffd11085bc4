#pragma once
// Designs of experiments (docs/studies.md): full grid, explicit cases, Monte Carlo, Latin
// hypercube, the Sobol sequence and Saltelli's sample for Sobol indices. Every design is made
// from the study's seed alone, with our own arithmetic on the raw 64-bit output of
// std::mt19937_64 (whose sequence the C++ standard fixes), never the standard library's
// distributions (whose values differ between implementations): a study gives the same runs on
// every machine.

#include <cstdint>
#include <random>
#include <vector>

#include "hsri3d/study/study.h"

namespace hsri3d::study {

// The Sobol sequence of Joe and Kuo's direction numbers (new-joe-kuo-6.21201), unscrambled, in
// Gray-code order: point 0 is the origin, point 1 is (1/2, ...), point 2 (3/4, 1/4, ...).
class SobolSequence {
 public:
  static constexpr int kMaxDimensions = 32;
  explicit SobolSequence(int dimensions);
  int dimensions() const { return dimensions_; }
  // Point `index` (0-based) in [0, 1)^d, 32 fraction bits.
  std::vector<double> point(std::uint64_t index) const;

 private:
  int dimensions_;
  std::vector<std::vector<std::uint32_t>> directions_;  // [dimension][bit]
};

// Uniform values in (0, 1) and whole numbers below n from a seed (reproducible everywhere).
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  // (x + 0.5) / 2^53 of the top 53 bits x, in [kLeastDraw, kGreatestDraw] (study.h).
  double uniform();
  std::uint64_t below(std::uint64_t n);                 // uniform in [0, n), by rejection
  std::vector<std::size_t> permutation(std::size_t n);  // Fisher-Yates

 private:
  std::mt19937_64 engine_;
};

// Inverse of the standard normal distribution function (Acklam's rational approximation and
// one Halley step on erfc: about 1e-15 relative).
double normal_quantile(double p);
double normal_cdf(double x);

// Latin hypercube: `runs` points in (0, 1)^d with exactly one point in each of the `runs`
// equal strata of every dimension (stratum i holds (perm[i] + u) / runs, kept in
// [kLeastDraw, kGreatestDraw]).
std::vector<std::vector<double>> latin_hypercube(std::int64_t runs, int dimensions, Random& rng);

// The runs of a study's design, numbered from 1, in the parameters' units. Throws StudyError
// (naming the design's line) for a design with no runs or values a parameter cannot have.
std::vector<PlannedRun> plan_runs(const Study& study);

// The runs of shard k of n (1 <= k <= n): a contiguous slice, the same on every machine.
struct Shard {
  int k = 1;
  int n = 1;
  bool whole() const { return n == 1; }
};
std::vector<PlannedRun> shard_runs(const std::vector<PlannedRun>& runs, Shard shard);

}  // namespace hsri3d::study
