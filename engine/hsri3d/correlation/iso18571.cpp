#include "hsri3d/correlation/iso18571.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace hsri3d::correlation {

Grade grade_of(double r) {
  if (r > 0.94) return Grade::Excellent;
  if (r > 0.80) return Grade::Good;
  if (r > 0.58) return Grade::Fair;
  return Grade::Poor;
}

const char* grade_name(Grade g) {
  switch (g) {
    case Grade::Excellent:
      return "excellent";
    case Grade::Good:
      return "good";
    case Grade::Fair:
      return "fair";
    case Grade::Poor:
      return "poor";
  }
  return "poor";
}

namespace {

// The common score law of phase, magnitude and slope: 1 at no error, falling to 0 at `limit`.
double score(double error, double limit, double k) {
  if (error <= 0.0) return 1.0;
  if (error >= limit) return 0.0;
  return std::pow((limit - error) / limit, k);
}

// Pearson coefficient of a[a0 .. a0+len) and b[b0 .. b0+len); -inf when either is constant.
double pearson(const std::vector<double>& a, std::size_t a0, const std::vector<double>& b,
               std::size_t b0, std::size_t len) {
  double ma = 0.0, mb = 0.0;
  for (std::size_t k = 0; k < len; ++k) {
    ma += a[a0 + k];
    mb += b[b0 + k];
  }
  ma /= static_cast<double>(len);
  mb /= static_cast<double>(len);
  double saa = 0.0, sbb = 0.0, sab = 0.0;
  for (std::size_t k = 0; k < len; ++k) {
    const double x = a[a0 + k] - ma, y = b[b0 + k] - mb;
    saa += x * x;
    sbb += y * y;
    sab += x * y;
  }
  if (!(saa > 0.0) || !(sbb > 0.0)) return -std::numeric_limits<double>::infinity();
  return std::clamp(sab / std::sqrt(saa * sbb), -1.0, 1.0);
}

double l1_ratio(const std::vector<double>& c, const std::vector<double>& t, const char* what) {
  double num = 0.0, den = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    num += std::abs(c[k] - t[k]);
    den += std::abs(t[k]);
  }
  if (!(den > 0.0))
    throw RatingError(
        fmt::format("the reference {} is zero over the interval of evaluation", what));
  return num / den;
}

}  // namespace

double corridor_score(const std::vector<double>& t, const std::vector<double>& c,
                      const Iso18571Parameters& p) {
  double norm = 0.0;
  for (double v : t) norm = std::max(norm, std::abs(v));
  if (!(norm > 0.0))
    throw RatingError("the reference curve is zero over the interval of evaluation");
  const double inner = p.a0 * norm, outer = p.b0 * norm;
  double sum = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double d = std::abs(t[k] - c[k]);
    if (d <= inner)
      sum += 1.0;
    else if (d < outer)
      sum += std::pow((outer - d) / (outer - inner), p.k_z);
  }
  return sum / static_cast<double>(t.size());
}

Shift best_shift(const std::vector<double>& t, const std::vector<double>& c, long max_samples) {
  const std::size_t n = t.size();
  Shift best{0, pearson(t, 0, c, 0, n)};
  // Small shifts first, the late direction before the early one; only a strictly higher
  // coefficient replaces the best, so the smallest shift wins a tie.
  for (long m = 1; m <= max_samples && static_cast<std::size_t>(m) + 2 <= n; ++m) {
    const std::size_t len = n - static_cast<std::size_t>(m);
    const double late = pearson(t, 0, c, static_cast<std::size_t>(m), len);
    if (late > best.correlation) best = {m, late};
    const double early = pearson(t, static_cast<std::size_t>(m), c, 0, len);
    if (early > best.correlation) best = {-m, early};
  }
  if (std::isinf(best.correlation)) best.correlation = 0.0;
  return best;
}

double dtw_magnitude_error(const std::vector<double>& t, const std::vector<double>& c,
                           double window) {
  const long n = static_cast<long>(t.size());
  if (n == 0) throw RatingError("no samples to warp");
  // Band |i - j| < r, r = ceil(window n), at least 1 (the diagonal alone).
  const long r = std::clamp(static_cast<long>(std::ceil(window * static_cast<double>(n))), 1L, n);
  const long width = 2 * r - 1;
  constexpr std::uint8_t kNone = 0, kUp = 1, kLeft = 2, kDiagonal = 3;
  std::vector<std::uint8_t> from(static_cast<std::size_t>(n * width), kNone);
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> prev(static_cast<std::size_t>(n), inf), cur(static_cast<std::size_t>(n), inf);
  auto cell = [&](long i, long j) { return static_cast<std::size_t>(i * width + (j - i + r - 1)); };
  // i runs over the comparison, j over the reference; accumulated squared differences with the
  // steps (i-1, j), (i, j-1), (i-1, j-1), preferred in that order on equal costs.
  for (long i = 0; i < n; ++i) {
    const long j0 = std::max(0L, i - r + 1), j1 = std::min(n - 1, i + r - 1);
    std::fill(cur.begin(), cur.end(), inf);
    for (long j = j0; j <= j1; ++j) {
      const double d = c[static_cast<std::size_t>(i)] - t[static_cast<std::size_t>(j)];
      if (i == 0 && j == 0) {
        cur[0] = d * d;
        continue;
      }
      double best = inf;
      std::uint8_t dir = kNone;
      if (i > 0 && j - (i - 1) < r) {
        best = prev[static_cast<std::size_t>(j)];
        dir = kUp;
      }
      if (j > j0 && cur[static_cast<std::size_t>(j - 1)] < best) {
        best = cur[static_cast<std::size_t>(j - 1)];
        dir = kLeft;
      }
      if (i > 0 && j > 0 && prev[static_cast<std::size_t>(j - 1)] < best) {
        best = prev[static_cast<std::size_t>(j - 1)];
        dir = kDiagonal;
      }
      if (dir == kNone || std::isinf(best)) continue;
      cur[static_cast<std::size_t>(j)] = d * d + best;
      from[cell(i, j)] = dir;
    }
    std::swap(prev, cur);
  }
  double num = 0.0, den = 0.0;
  long i = n - 1, j = n - 1;
  for (;;) {
    num += std::abs(c[static_cast<std::size_t>(i)] - t[static_cast<std::size_t>(j)]);
    den += std::abs(t[static_cast<std::size_t>(j)]);
    if (i == 0 && j == 0) break;
    switch (from[cell(i, j)]) {
      case kUp:
        --i;
        break;
      case kLeft:
        --j;
        break;
      case kDiagonal:
        --i;
        --j;
        break;
      default:
        throw RatingError("dynamic time warping found no path");
    }
  }
  if (!(den > 0.0))
    throw RatingError("the reference curve is zero over the interval of evaluation");
  return num / den;
}

std::vector<double> smoothed_slope(const std::vector<double>& x, double dt) {
  const std::size_t n = x.size();
  std::vector<double> d(n, 0.0), out(n, 0.0);
  if (n < 2) return out;
  d[0] = (x[1] - x[0]) / dt;
  d[n - 1] = (x[n - 1] - x[n - 2]) / dt;
  for (std::size_t k = 1; k + 1 < n; ++k) d[k] = (x[k + 1] - x[k - 1]) / (2.0 * dt);
  // Centred moving average of 9 points; within 4 samples of an end the widest centred window
  // that fits (1, 3, 5 or 7 points).
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t half = std::min<std::size_t>({4, k, n - 1 - k});
    double s = 0.0;
    for (std::size_t q = k - half; q <= k + half; ++q) s += d[q];
    out[k] = s / static_cast<double>(2 * half + 1);
  }
  return out;
}

Iso18571Rating rate_iso18571(const injury::Series& reference, const injury::Series& comparison,
                             double t_start, double t_end, const Iso18571Parameters& p) {
  if (reference.size() < 2 || comparison.size() < 2)
    throw RatingError("each curve needs at least two samples");
  if (!(p.dt > 0.0)) throw RatingError("the resampling step must be positive");
  const double lo = std::max(reference.t.front(), comparison.t.front());
  const double hi = std::min(reference.t.back(), comparison.t.back());
  const double a = std::isnan(t_start) ? lo : t_start;
  const double b = std::isnan(t_end) ? hi : t_end;
  const double tol = 1e-9 * std::max(1.0, std::abs(b));
  if (a < lo - tol || b > hi + tol || !(b > a))
    throw RatingError(fmt::format(
        "the interval of evaluation {:g} to {:g} s is not covered by both curves (the reference "
        "covers {:g} to {:g} s, the comparison {:g} to {:g} s)",
        a, b, reference.t.front(), reference.t.back(), comparison.t.front(), comparison.t.back()));
  const std::size_t n = static_cast<std::size_t>(std::floor((b - a) / p.dt + 1e-9)) + 1;
  if (n < 10)
    throw RatingError(
        fmt::format("the interval of evaluation {:g} to {:g} s has {} samples at {:g} s; at least "
                    "10 are needed",
                    a, b, n, p.dt));
  std::vector<double> T(n), C(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = a + p.dt * static_cast<double>(k);
    T[k] = injury::value_at(reference, t);
    C[k] = injury::value_at(comparison, t);
  }
  Iso18571Rating r;
  r.t_start = a;
  r.t_end = a + p.dt * static_cast<double>(n - 1);
  r.samples = n;
  r.corridor = corridor_score(T, C, p);

  const double m_star = p.max_shift * static_cast<double>(n);
  const Shift s = best_shift(T, C, static_cast<long>(std::floor(m_star)));
  r.shift_samples = s.samples;
  r.time_shift = static_cast<double>(s.samples) * p.dt;
  r.correlation = s.correlation;
  r.phase = score(std::abs(static_cast<double>(s.samples)), m_star, p.k_p);

  // The overlapping parts at the shift.
  const std::size_t m = static_cast<std::size_t>(std::abs(s.samples));
  const std::size_t len = n - m;
  const std::size_t t0 = s.samples < 0 ? m : 0, c0 = s.samples > 0 ? m : 0;
  const std::vector<double> Ts(T.begin() + static_cast<long>(t0),
                               T.begin() + static_cast<long>(t0 + len));
  const std::vector<double> Cs(C.begin() + static_cast<long>(c0),
                               C.begin() + static_cast<long>(c0 + len));
  r.magnitude_error = dtw_magnitude_error(Ts, Cs, p.dtw_window);
  r.magnitude = score(r.magnitude_error, p.max_magnitude, p.k_m);
  r.slope_error = l1_ratio(smoothed_slope(Cs, p.dt), smoothed_slope(Ts, p.dt), "slope");
  r.slope = score(r.slope_error, p.max_slope, p.k_s);
  r.rating = p.w_z * r.corridor + p.w_p * r.phase + p.w_m * r.magnitude + p.w_s * r.slope;
  r.grade = grade_of(r.rating);
  return r;
}

}  // namespace hsri3d::correlation
