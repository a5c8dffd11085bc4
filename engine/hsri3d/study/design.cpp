// Designs of experiments: the Sobol sequence, reproducible random numbers, distributions and the
// Latin hypercube (design.h); the runs of each design are planned in plan.cpp.

#include "hsri3d/study/design.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace hsri3d::study {

namespace {

// Joe and Kuo, new-joe-kuo-6.21201, dimensions 2-32: degree s of the primitive polynomial, its
// coefficients a, and the initial direction numbers m_1..m_s (dimension 1 is the van der
// Corput sequence, every m equal to 1).
struct DirectionRow {
  int s;
  unsigned a;
  std::array<unsigned, 7> m;
};
constexpr std::array<DirectionRow, SobolSequence::kMaxDimensions - 1> kJoeKuo{{
    {1, 0, {1}},
    {2, 1, {1, 3}},
    {3, 1, {1, 3, 1}},
    {3, 2, {1, 1, 1}},
    {4, 1, {1, 1, 3, 3}},
    {4, 4, {1, 3, 5, 13}},
    {5, 2, {1, 1, 5, 5, 17}},
    {5, 4, {1, 1, 5, 5, 5}},
    {5, 7, {1, 1, 7, 11, 19}},
    {5, 11, {1, 1, 5, 1, 1}},
    {5, 13, {1, 1, 1, 3, 11}},
    {5, 14, {1, 3, 5, 5, 31}},
    {6, 1, {1, 3, 3, 9, 7, 49}},
    {6, 13, {1, 1, 1, 15, 21, 21}},
    {6, 16, {1, 3, 1, 13, 27, 49}},
    {6, 19, {1, 1, 1, 15, 7, 5}},
    {6, 22, {1, 3, 1, 15, 13, 25}},
    {6, 25, {1, 1, 5, 5, 19, 61}},
    {7, 1, {1, 3, 7, 11, 23, 15, 103}},
    {7, 4, {1, 3, 7, 13, 13, 15, 69}},
    {7, 7, {1, 1, 3, 13, 7, 35, 63}},
    {7, 8, {1, 3, 5, 9, 1, 25, 53}},
    {7, 14, {1, 3, 1, 13, 9, 35, 107}},
    {7, 19, {1, 3, 1, 5, 27, 61, 31}},
    {7, 21, {1, 1, 5, 11, 19, 41, 61}},
    {7, 28, {1, 3, 5, 3, 3, 13, 69}},
    {7, 31, {1, 1, 7, 13, 1, 19, 1}},
    {7, 32, {1, 3, 7, 5, 13, 49, 47}},
    {7, 37, {1, 1, 5, 11, 21, 17, 19}},
    {7, 41, {1, 1, 1, 1, 5, 29, 89}},
    {7, 42, {1, 3, 3, 15, 15, 41, 95}},
}};

constexpr int kBits = 32;

}  // namespace

SobolSequence::SobolSequence(int dimensions) : dimensions_(dimensions) {
  if (dimensions < 1 || dimensions > kMaxDimensions)
    throw StudyError("the Sobol sequence has 1 to " + std::to_string(kMaxDimensions) +
                     " dimensions here (Joe and Kuo's first), asked for " +
                     std::to_string(dimensions));
  directions_.assign(static_cast<std::size_t>(dimensions), std::vector<std::uint32_t>(kBits));
  for (int k = 0; k < kBits; ++k) directions_[0][k] = 1u << (31 - k);
  for (int d = 1; d < dimensions; ++d) {
    const DirectionRow& row = kJoeKuo[static_cast<std::size_t>(d - 1)];
    auto& v = directions_[static_cast<std::size_t>(d)];
    for (int k = 0; k < row.s; ++k) v[k] = row.m[static_cast<std::size_t>(k)] << (31 - k);
    // Bratley and Fox's recurrence: v_k = a_1 v_{k-1} ^ ... ^ a_{s-1} v_{k-s+1} ^ v_{k-s} ^
    // (v_{k-s} >> s).
    for (int k = row.s; k < kBits; ++k) {
      std::uint32_t x = v[k - row.s] ^ (v[k - row.s] >> row.s);
      for (int i = 1; i < row.s; ++i)
        if ((row.a >> (row.s - 1 - i)) & 1u) x ^= v[k - i];
      v[k] = x;
    }
  }
}

std::vector<double> SobolSequence::point(std::uint64_t index) const {
  if (index >> kBits)
    throw StudyError("the Sobol sequence has 2^32 points, asked for point " +
                     std::to_string(index));
  const std::uint64_t gray = index ^ (index >> 1);
  std::vector<double> x(static_cast<std::size_t>(dimensions_));
  for (int d = 0; d < dimensions_; ++d) {
    std::uint32_t bits = 0;
    for (int k = 0; k < kBits; ++k)
      if ((gray >> k) & 1u) bits ^= directions_[static_cast<std::size_t>(d)][k];
    x[static_cast<std::size_t>(d)] = std::ldexp(static_cast<double>(bits), -kBits);
  }
  return x;
}

double Random::uniform() {
  const std::uint64_t top = engine_() >> 11;  // 53 bits
  // x + 0.5 needs 54 bits from 2^52 on and is rounded to an even whole number: the greatest x
  // would give exactly 1, so that one value is kept below 1.
  return std::min((static_cast<double>(top) + 0.5) * 0x1.0p-53, kGreatestDraw);
}

std::uint64_t Random::below(std::uint64_t n) {
  // The largest multiple of n that fits: values at or past it are drawn again (no modulo bias).
  const std::uint64_t limit =
      std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
  for (;;) {
    const std::uint64_t x = engine_();
    if (x < limit) return x % n;
  }
}

std::vector<std::size_t> Random::permutation(std::size_t n) {
  std::vector<std::size_t> p(n);
  for (std::size_t i = 0; i < n; ++i) p[i] = i;
  for (std::size_t i = n; i > 1; --i) std::swap(p[i - 1], p[below(i)]);
  return p;
}

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

double normal_quantile(double p) {
  if (!(p > 0.0 && p < 1.0)) {
    if (p == 0.0) return -std::numeric_limits<double>::infinity();
    if (p == 1.0) return std::numeric_limits<double>::infinity();
    return std::numeric_limits<double>::quiet_NaN();
  }
  // P. J. Acklam's rational approximation (relative error below 1.15e-9).
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                                 -2.759285104469687e+02, 1.383577518672690e+02,
                                 -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                                 -1.556989798598866e+02, 6.680131188771972e+01,
                                 -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                                 -2.400758277161838e+00, -2.549732539343734e+00,
                                 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01,
                                 2.445134137142996e+00, 3.754408661907416e+00};
  constexpr double low = 0.02425;
  double x;
  if (p < low) {
    const double q = std::sqrt(-2.0 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  } else if (p <= 1.0 - low) {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  } else {
    const double q = std::sqrt(-2.0 * std::log1p(-p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  // One Halley step on the exact distribution function brings it to full double precision.
  // Above 1/2, Phi(x) - p is formed as (1 - p) - Q(x), both small, without cancellation.
  const double e = p < 0.5 ? normal_cdf(x) - p : (1.0 - p) - 0.5 * std::erfc(x / std::sqrt(2.0));
  const double u = e * std::sqrt(2.0 * std::numbers::pi) * std::exp(0.5 * x * x);
  // Below p = 1e-300 or so, exp(x^2 / 2) overflows while e is 0 or nearly: the step would be NaN,
  // and Acklam's value (1e-9 relative) is kept.
  const double step = u / (1.0 + 0.5 * x * u);
  return std::isfinite(step) ? x - step : x;
}

double Distribution::quantile(double u) const {
  switch (kind) {
    case Kind::Uniform:
      return a + u * (b - a);
    case Kind::Normal:
      return a + b * normal_quantile(u);
    case Kind::Lognormal:
      return std::exp(a + b * normal_quantile(u));
    case Kind::TruncatedNormal: {
      // The inverse of the normal distribution restricted to [min, max]. Phi rounds to 1 from
      // 8.3 standard deviations above the mean on, so bounds both above the mean are mapped
      // through the upper tail Q(z) = Phi(-z), the mirror image, which keeps its digits there.
      const bool upper = min > a;
      const double z_near = upper ? (min - a) / b : (a - max) / b;  // mirrored below the mean
      const double z_far = upper ? (max - a) / b : (a - min) / b;
      const double p_near = normal_cdf(-z_near), p_far = normal_cdf(-z_far);
      if (p_near > p_far) {
        const double t = normal_quantile(p_far + (upper ? 1.0 - u : u) * (p_near - p_far));
        return std::clamp(upper ? a - b * t : a + b * t, min, max);
      }
      // Phi does not tell the bounds apart: both beyond 38 standard deviations (Phi is 0), or
      // closer than its digits. The density there is exp(-z^2 / 2) ~ exp(-z_near s) at s
      // standard deviations from the nearer bound: an exponential of rate z_near cut at the
      // farther bound (uniform when the rate times the width is nothing).
      const double w = z_far - z_near, f = upper ? u : 1.0 - u;
      const double s =
          z_near * w > 1e-12 ? -std::log1p(f * std::expm1(-z_near * w)) / z_near : f * w;
      return std::clamp(upper ? min + b * s : max - b * s, min, max);
    }
  }
  return a;
}

std::vector<std::vector<double>> latin_hypercube(std::int64_t runs, int dimensions, Random& rng) {
  const auto n = static_cast<std::size_t>(runs);
  std::vector<std::vector<double>> u(n, std::vector<double>(static_cast<std::size_t>(dimensions)));
  for (int d = 0; d < dimensions; ++d) {
    const std::vector<std::size_t> perm = rng.permutation(n);
    for (std::size_t i = 0; i < n; ++i)
      u[i][static_cast<std::size_t>(d)] =
          std::clamp((static_cast<double>(perm[i]) + rng.uniform()) / static_cast<double>(n),
                     kLeastDraw, kGreatestDraw);
  }
  return u;
}

std::vector<PlannedRun> shard_runs(const std::vector<PlannedRun>& runs, Shard shard) {
  const auto total = static_cast<std::int64_t>(runs.size());
  const std::int64_t begin = total * (shard.k - 1) / shard.n;
  const std::int64_t end = total * shard.k / shard.n;
  return {runs.begin() + begin, runs.begin() + end};
}

}  // namespace hsri3d::study
