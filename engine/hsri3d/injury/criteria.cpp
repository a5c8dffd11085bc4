#include "hsri3d/injury/criteria.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hsri3d::injury {

namespace {

constexpr double kLengthTolerance = 1e-12;  // s: lengths of level sets compared with this slack

double pow25(double x) { return x * x * std::sqrt(x); }
double pow35(double x) { return x * x * x * std::sqrt(x); }

// Integral over h of (p + (q - p) u/h)^2.5, p, q >= 0.
double segment_si(double p, double q, double h) {
  const double m = 0.5 * (p + q), d = q - p;
  if (std::abs(d) <= 1e-3 * m || m == 0.0) {
    // mean of f over the segment = f(m) + f''(m) d^2 / 24 + O(d^4), f = x^2.5, f'' = 3.75 x^0.5
    return h * (pow25(m) + 3.75 * std::sqrt(m) * d * d / 24.0);
  }
  return h * (pow35(q) - pow35(p)) / (3.5 * d);
}

// Integral of |x|^2.5 over one segment from x0 to x1 of length h.
double segment_abs_si(double x0, double x1, double h) {
  if (h <= 0.0) return 0.0;
  if (x0 * x1 < 0.0) {
    const double tz = h * std::abs(x0) / (std::abs(x0) + std::abs(x1));
    return segment_si(std::abs(x0), 0.0, tz) + segment_si(0.0, std::abs(x1), h - tz);
  }
  return segment_si(std::abs(x0), std::abs(x1), h);
}

// Real roots of A x^2 + B x + C = 0 (numerically stable form); appends to `out`.
void quadratic_roots(double A, double B, double C, std::vector<double>& out) {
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

// Level-set components {a >= c}: start = s0 + s1 c, end = e0 + e1 c (linear in c as long as no
// sample value is crossed).
struct Component {
  double s0 = 0, s1 = 0, e0 = 0, e1 = 0;
  double length(double c) const { return (e0 + e1 * c) - (s0 + s1 * c); }
};

std::vector<Component> components(const Series& s, double c) {
  std::vector<Component> out;
  const auto& t = s.t;
  const auto& a = s.x;
  bool in = a[0] >= c;
  Component cur;
  if (in) cur.s0 = t[0];
  for (std::size_t k = 0; k + 1 < s.size(); ++k) {
    const double h = t[k + 1] - t[k];
    if (in && a[k + 1] < c) {
      // a falls through c inside segment k: end = t_k + h (a_k - c) / (a_k - a_k+1)
      const double d = a[k] - a[k + 1];
      cur.e0 = t[k] + h * a[k] / d;
      cur.e1 = -h / d;
      out.push_back(cur);
      in = false;
    } else if (!in && a[k + 1] >= c) {
      // a rises through c: start = t_k + h (c - a_k) / (a_k+1 - a_k)
      const double d = a[k + 1] - a[k];
      cur = Component{};
      cur.s0 = t[k] - h * a[k] / d;
      cur.s1 = h / d;
      in = true;
    }
  }
  if (in) {
    cur.e0 = t.back();
    cur.e1 = 0.0;
    out.push_back(cur);
  }
  return out;
}

double longest(const Series& s, double c) {
  double best = 0.0;
  for (const auto& comp : components(s, c)) best = std::max(best, comp.length(c));
  return best;
}

// Total time with a >= c.
double measure(const Series& s, double c) {
  double m = 0.0;
  for (const auto& comp : components(s, c)) m += comp.length(c);
  return m;
}

std::vector<double> sorted_levels(const Series& s) {
  std::vector<double> v = s.x;
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

// Largest index i with pred(v[i]) true, given pred(v[0]) true and pred monotone (true then false).
template <class Pred>
std::size_t last_true(const std::vector<double>& v, Pred pred) {
  std::size_t lo = 0, hi = v.size();  // pred(v[lo]) true; pred(v[hi]) false or hi == size
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    if (pred(v[mid]))
      lo = mid;
    else
      hi = mid;
  }
  return lo;
}

void check_series(const Series& s, const char* what) {
  if (s.t.size() != s.x.size())
    throw std::invalid_argument(std::string(what) + ": t and x differ in length");
  for (std::size_t k = 1; k < s.size(); ++k)
    if (s.t[k] < s.t[k - 1])
      throw std::invalid_argument(std::string(what) + ": sample times must not decrease");
}

}  // namespace

double severity_index(const Series& a_g) {
  check_series(a_g, "severity index");
  double si = 0.0;
  for (std::size_t k = 1; k < a_g.size(); ++k)
    si += segment_abs_si(a_g.x[k - 1], a_g.x[k], a_g.t[k] - a_g.t[k - 1]);
  return si;
}

Series severity_index_history(const Series& a_g) {
  check_series(a_g, "severity index");
  Series out;
  out.t = a_g.t;
  out.x.assign(a_g.size(), 0.0);
  for (std::size_t k = 1; k < a_g.size(); ++k)
    out.x[k] = out.x[k - 1] + segment_abs_si(a_g.x[k - 1], a_g.x[k], a_g.t[k] - a_g.t[k - 1]);
  return out;
}

HicResult hic(const Series& a_g, double L) {
  check_series(a_g, "HIC");
  if (!(L > 0.0)) throw std::invalid_argument("HIC: the window limit must be positive");
  if (a_g.size() < 2) return {};
  const Pwl p(a_g);
  const std::size_t n = p.n;
  const auto& t = p.t;
  const auto& a = p.a;
  HicBest best{{}, L};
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
      quadratic_roots(1.75 * s, a[j] + 2.5 * s * d, 2.5 * a[j] * d - 1.5 * D0, roots);
      for (double u : roots)
        if (u > 0.0 && u < p.h(j)) best.consider(t[i], p.C[i], t[j] + u, p.I(j, u));
    }
    // (D) t2 = t[i], t1 inside segment k (t[k+1] <= t[i]): with u = t1 - t_k, e = t2 - t_k,
    // E0 = C(t2) - C_k:  -1.75 s u^2 + (2.5 s e - a_k) u + (2.5 a_k e - 1.5 E0) = 0
    for (std::size_t k = i; k-- > 0 && t[i] - t[k + 1] < L;) {
      if (p.h(k) <= 0.0) continue;
      const double s = p.slope(k), e = t[i] - t[k], E0 = p.C[i] - p.C[k];
      roots.clear();
      quadratic_roots(-1.75 * s, 2.5 * s * e - a[k], 2.5 * a[k] * e - 1.5 * E0, roots);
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
      quadratic_roots(0.7 * w1, w0, -0.6 * g0, roots);
      for (double alpha : roots) {
        const double u = (alpha - a[i]) / si, w = (alpha - a[j]) / sj;
        if (u > 0.0 && u < p.h(i) && w > 0.0 && w < p.h(j))
          best.consider(t[i] + u, p.I(i, u), t[j] + w, p.I(j, w));
      }
    }
  }
  return best.r;
}

double clip_single(const Series& a, double D) {
  check_series(a, "3 ms clip");
  if (a.empty()) return 0.0;
  const std::vector<double> v = sorted_levels(a);
  auto ok = [&](double c) { return longest(a, c) >= D - kLengthTolerance; };
  if (!ok(v.front())) return v.front();  // record shorter than D
  const std::size_t k = last_true(v, ok);
  if (k + 1 == v.size()) return v.back();
  const double lo = v[k], hi = v[k + 1], mid = 0.5 * (lo + hi);
  double c = lo;
  for (const auto& comp : components(a, mid)) {
    const double r0 = comp.e0 - comp.s0, r1 = comp.e1 - comp.s1;  // length = r0 + r1 c
    if (r1 < 0.0)
      c = std::max(c, std::clamp((D - r0) / r1, lo, hi));
    else if (r0 >= D - kLengthTolerance)
      c = hi;
  }
  return c;
}

double clip_cumulative(const Series& a, double D) {
  check_series(a, "3 ms clip");
  if (a.empty()) return 0.0;
  const std::vector<double> v = sorted_levels(a);
  auto ok = [&](double c) { return measure(a, c) >= D - kLengthTolerance; };
  if (!ok(v.front())) return v.front();
  const std::size_t k = last_true(v, ok);
  if (k + 1 == v.size()) return v.back();
  // the measure is linear in c strictly between consecutive sample values
  const double lo = v[k], hi = v[k + 1];
  const double ca = lo + (hi - lo) / 3.0, cb = lo + 2.0 * (hi - lo) / 3.0;
  const double ma = measure(a, ca), mb = measure(a, cb);
  if (mb == ma) return ma >= D - kLengthTolerance ? hi : lo;
  return std::clamp(ca + (D - ma) * (cb - ca) / (mb - ma), lo, hi);
}

namespace {
// report_start: the start of a magnitude excursion as the 1971 EXCES computed it (criteria.h).
std::vector<Excursion> above(const std::vector<double>& t, const std::vector<double>& x, double tol,
                             bool report_start = false) {
  std::vector<Excursion> out;
  const std::size_t n = t.size();
  std::size_t k = 0;
  while (k < n) {
    if (!(x[k] > tol)) {
      ++k;
      continue;
    }
    Excursion e;
    if (k == 0)
      e.start = t[0];
    else if (report_start)
      e.start = std::clamp(
          t[k - 1] + (t[k] - t[k - 1]) * (tol - std::abs(x[k - 1])) / std::abs(x[k] - x[k - 1]),
          t[k - 1], t[k]);
    else
      e.start = t[k - 1] + (t[k] - t[k - 1]) * (tol - x[k - 1]) / (x[k] - x[k - 1]);
    e.peak = x[k];
    e.t_peak = t[k];
    std::size_t j = k;
    while (j + 1 < n && x[j + 1] > tol) {
      ++j;
      if (x[j] > e.peak) {
        e.peak = x[j];
        e.t_peak = t[j];
      }
    }
    e.end = j + 1 == n ? t[j] : t[j] + (t[j + 1] - t[j]) * (x[j] - tol) / (x[j] - x[j + 1]);
    out.push_back(e);
    k = j + 1;
  }
  return out;
}

std::vector<Excursion> below(const std::vector<double>& t, const std::vector<double>& x, double tol,
                             bool report_start = false) {
  std::vector<double> neg(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) neg[k] = -x[k];
  std::vector<Excursion> out = above(t, neg, -tol, report_start);
  for (auto& e : out) e.peak = -e.peak;
  return out;
}
}  // namespace

std::vector<Excursion> excursions(const Series& s, double tol, ExceedMode mode, Crossing crossing) {
  check_series(s, "tolerance check");
  const bool report_start = crossing == Crossing::Report1971;
  switch (mode) {
    case ExceedMode::Above:
      return above(s.t, s.x, tol);
    case ExceedMode::Below:
      return below(s.t, s.x, tol);
    case ExceedMode::Magnitude: {
      std::vector<Excursion> out = above(s.t, s.x, std::abs(tol), report_start);
      std::vector<Excursion> neg = below(s.t, s.x, -std::abs(tol), report_start);
      out.insert(out.end(), neg.begin(), neg.end());
      std::stable_sort(out.begin(), out.end(),
                       [](const Excursion& l, const Excursion& r) { return l.start < r.start; });
      return out;
    }
  }
  return {};
}

Peak peak_magnitude(const Series& x) {
  Peak p;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (std::abs(x.x[k]) > std::abs(p.value) || k == 0) p = {x.x[k], x.t[k]};
  return p;
}

}  // namespace hsri3d::injury
