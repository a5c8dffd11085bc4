#pragma once
// The exact HIC as hsri3d computed it before its windows were pruned (every sample and segment
// pair within one window, all stationary points solved): the reference that injury::hic must
// agree with (to 1e-12 relative). Kept here, in the tests, unchanged but for its name.
// Header-only so that the injury and regression tests both use it.

#include <algorithm>
#include <cmath>
#include <vector>

#include "hsri3d/injury/criteria.h"

namespace hsri3d::injury::reference {

namespace detail {

inline double pow25(double x) { return x * x * std::sqrt(x); }

// Real roots of A x^2 + B x + C = 0 (numerically stable form); appends to `out`.
inline void quadratic_roots(double A, double B, double C, std::vector<double>& out) {
  if (A == 0.0) {
    if (B != 0.0) out.push_back(-C / B);
    return;
  }
  double disc = B * B - 4.0 * A * C;
  if (disc < 0.0) {
    if (disc < -1e-12 * B * B) return;
    disc = 0.0;
  }
  const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
  if (q != 0.0) {
    out.push_back(q / A);
    out.push_back(C / q);
  } else {
    out.push_back(0.0);  // B == 0 and C == 0
  }
}

// The piecewise-linear signal with its running integral at the samples, for HIC.
struct Pwl {
  const std::vector<double>& t;
  const std::vector<double>& a;
  std::vector<double> C;  // integral from t[0] to t[k]
  std::size_t n;

  explicit Pwl(const Series& s) : t(s.t), a(s.x), C(s.size(), 0.0), n(s.size()) {
    for (std::size_t k = 1; k < n; ++k)
      C[k] = C[k - 1] + 0.5 * (a[k - 1] + a[k]) * (t[k] - t[k - 1]);
  }
  double h(std::size_t k) const { return t[k + 1] - t[k]; }
  double slope(std::size_t k) const { return (a[k + 1] - a[k]) / h(k); }
  // integral at t[k] + u within segment k (0 <= u <= h(k))
  double I(std::size_t k, double u) const { return C[k] + a[k] * u + 0.5 * slope(k) * u * u; }
  // segment containing time x: the k with t[k] <= x <= t[k+1], h(k) > 0 (n >= 2)
  std::size_t segment_of(double x) const {
    auto it = std::upper_bound(t.begin(), t.end(), x);
    std::size_t k = static_cast<std::size_t>(it - t.begin());
    k = k == 0 ? 0 : k - 1;
    if (k >= n - 1) k = n - 2;
    while (k > 0 && h(k) <= 0.0) --k;
    return k;
  }
};

struct HicBest {
  HicResult r;
  double limit;
  void consider(double t1, double I1, double t2, double I2) {
    const double w = t2 - t1, dI = I2 - I1;
    if (!(w > 0.0) || !(dI > 0.0) || w > limit * (1.0 + 1e-12)) return;
    const double v = pow25(dI) / (w * std::sqrt(w));
    if (v > r.value) r = {v, t1, t2};
  }
};

}  // namespace detail

inline HicResult hic(const Series& a_g, double L) {
  if (!(L > 0.0)) return {};
  if (a_g.size() < 2) return {};
  const detail::Pwl p(a_g);
  const std::size_t n = p.n;
  const auto& t = p.t;
  const auto& a = p.a;
  detail::HicBest best{{}, L};
  std::vector<double> roots;

  for (std::size_t i = 0; i < n; ++i) {
    // (A) both ends at samples
    for (std::size_t q = i + 1; q < n && t[q] - t[i] <= L * (1.0 + 1e-12); ++q)
      best.consider(t[i], p.C[i], t[q], p.C[q]);
    // (B) one end at a sample, the other a full window away
    if (t[i] + L <= t.back()) {
      const std::size_t j = p.segment_of(t[i] + L);
      best.consider(t[i], p.C[i], t[i] + L, p.I(j, t[i] + L - t[j]));
    }
    if (t[i] - L >= t.front()) {
      const std::size_t j = p.segment_of(t[i] - L);
      best.consider(t[i] - L, p.I(j, t[i] - L - t[j]), t[i], p.C[i]);
    }
    // (C) t1 = t[i], t2 inside segment j: dF/dt2 = 0 <=> 2.5 a(t2)(t2 - t1) = 1.5 (I(t2) - I(t1));
    // with u = t2 - t_j, d = t_j - t1, D0 = C_j - C(t1):
    //   1.75 s u^2 + (a_j + 2.5 s d) u + (2.5 a_j d - 1.5 D0) = 0
    for (std::size_t j = i; j + 1 < n && t[j] - t[i] < L; ++j) {
      if (p.h(j) <= 0.0) continue;
      const double s = p.slope(j), d = t[j] - t[i], D0 = p.C[j] - p.C[i];
      roots.clear();
      detail::quadratic_roots(1.75 * s, a[j] + 2.5 * s * d, 2.5 * a[j] * d - 1.5 * D0, roots);
      for (double u : roots)
        if (u > 0.0 && u < p.h(j)) best.consider(t[i], p.C[i], t[j] + u, p.I(j, u));
    }
    // (D) t2 = t[i], t1 inside segment k (t[k+1] <= t[i]): with u = t1 - t_k, e = t2 - t_k,
    // E0 = C(t2) - C_k:  -1.75 s u^2 + (2.5 s e - a_k) u + (2.5 a_k e - 1.5 E0) = 0
    for (std::size_t k = i; k-- > 0 && t[i] - t[k + 1] < L;) {
      if (p.h(k) <= 0.0) continue;
      const double s = p.slope(k), e = t[i] - t[k], E0 = p.C[i] - p.C[k];
      roots.clear();
      detail::quadratic_roots(-1.75 * s, 2.5 * s * e - a[k], 2.5 * a[k] * e - 1.5 * E0, roots);
      for (double u : roots)
        if (u > 0.0 && u < p.h(k)) best.consider(t[k] + u, p.I(k, u), t[i], p.C[i]);
    }
  }

  // Segment pairs (t1 in segment i, t2 in segment j, i < j).
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (p.h(i) <= 0.0) continue;
    const double si = p.slope(i);
    for (std::size_t j = i + 1; j + 1 < n && t[j] - t[i + 1] < L; ++j) {
      if (p.h(j) <= 0.0) continue;
      const double sj = p.slope(j);
      // (E) on the window limit t2 = t1 + L, stationary where a(t1) = a(t1 + L)
      if (si != sj) {
        const double t1 = (a[j] - a[i] + sj * (L - t[j]) + si * t[i]) / (si - sj);
        const double t2 = t1 + L;
        if (t1 > t[i] && t1 < t[i + 1] && t2 > t[j] && t2 < t[j + 1])
          best.consider(t1, p.I(i, t1 - t[i]), t2, p.I(j, t2 - t[j]));
      }
      // (F) interior: a(t1) = a(t2) = alpha and alpha (t2 - t1) = 0.6 (I(t2) - I(t1)). With
      // u = (alpha - a_i)/s_i, w = (alpha - a_j)/s_j: t2 - t1 = w0 + w1 alpha and
      // I(t2) - I(t1) = g0 + (w1/2) alpha^2, so 0.7 w1 alpha^2 + w0 alpha - 0.6 g0 = 0.
      // Constant segments are skipped: there F is convex in that end (a minimum, not a maximum).
      if (si == 0.0 || sj == 0.0) continue;
      const double w1 = 1.0 / sj - 1.0 / si;
      const double w0 = t[j] - t[i] - a[j] / sj + a[i] / si;
      const double g0 = p.C[j] - p.C[i] - a[j] * a[j] / (2.0 * sj) + a[i] * a[i] / (2.0 * si);
      roots.clear();
      detail::quadratic_roots(0.7 * w1, w0, -0.6 * g0, roots);
      for (double alpha : roots) {
        const double u = (alpha - a[i]) / si, w = (alpha - a[j]) / sj;
        if (u > 0.0 && u < p.h(i) && w > 0.0 && w < p.h(j))
          best.consider(t[i] + u, p.I(i, u), t[j] + w, p.I(j, w));
      }
    }
  }
  return best.r;
}

}  // namespace hsri3d::injury::reference
