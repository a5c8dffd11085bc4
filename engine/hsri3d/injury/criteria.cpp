#include "hsri3d/injury/criteria.h"

#include <algorithm>
#include <array>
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
};

struct HicBest {
  HicResult r;
  double limit;
  void consider(double t1, double I1, double t2, double I2) {
    const double w = t2 - t1, dI = I2 - I1;
    if (!(w > 0.0) || !(dI > 0.0) || w > limit * (1.0 + 1e-12)) return;
    const double v = pow25(dI) / (w * std::sqrt(w));
    // Equal values (a plateau longer than the window): the earliest window, whatever the order
    // in which windows are tried.
    if (v > r.value || (v == r.value && v > 0.0 && (t1 < r.t1 || (t1 == r.t1 && t2 < r.t2))))
      r = {v, t1, t2};
  }
};

// Integral over h of max(x, 0) for x going linearly from x0 to x1.
double positive_area(double x0, double x1, double h) {
  if (x0 >= 0.0 && x1 >= 0.0) return 0.5 * (x0 + x1) * h;
  if (x0 <= 0.0 && x1 <= 0.0) return 0.0;
  const double hi = std::max(x0, x1), lo = std::min(x0, x1);
  return 0.5 * hi * h * hi / (hi - lo);
}

// An upper bound of HIC over windows of width w in [wmin, wmax] whose integral is at most D and
// whose signal is at most M: HIC = I^2.5 / w^1.5 <= min(D^2.5 / w^1.5, w M^2.5) (the mean is at
// most M). The first falls with w, the second rises; the bound is the larger of the two at the
// w in [wmin, wmax] nearest to their crossing D / M.
inline double window_bound(double D, double M, double wmin, double wmax) {
  if (!(D > 0.0) || !(M > 0.0) || !(wmax > 0.0)) return 0.0;
  const double lo = std::min(wmin, wmax);
  if (D < lo * M) return pow25(D) / (lo * std::sqrt(lo));
  if (D > wmax * M) return wmax * pow25(M);
  return D * M * std::sqrt(M);
}

// Level-set components {a >= c}: start = s0 + s1 c, end = e0 + e1 c (linear in c as long as no
// sample value is crossed).
struct Component {
  double s0 = 0, s1 = 0, e0 = 0, e1 = 0;
  double length(double c) const { return (e0 + e1 * c) - (s0 + s1 * c); }
};

// Calls f(component) for each, in time order, with no list of them kept (the clips' searches
// ask for them a dozen times a series).
template <class F>
void for_each_component(const Series& s, double c, F&& f) {
  const auto& t = s.t;
  const auto& a = s.x;
  bool in = a[0] >= c;
  Component cur;
  if (in) cur.s0 = t[0];
  for (std::size_t k = 0; k + 1 < s.size(); ++k) {
    if (in && a[k + 1] < c) {
      // a falls through c inside segment k: end = t_k + h (a_k - c) / (a_k - a_k+1)
      const double h = t[k + 1] - t[k];
      const double d = a[k] - a[k + 1];
      cur.e0 = t[k] + h * a[k] / d;
      cur.e1 = -h / d;
      f(cur);
      in = false;
    } else if (!in && a[k + 1] >= c) {
      // a rises through c: start = t_k + h (c - a_k) / (a_k+1 - a_k)
      const double h = t[k + 1] - t[k];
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
    f(cur);
  }
}

double longest(const Series& s, double c) {
  double best = 0.0;
  for_each_component(s, c, [&](const Component& comp) { best = std::max(best, comp.length(c)); });
  return best;
}

// Total time with a >= c.
double measure(const Series& s, double c) {
  double m = 0.0;
  for_each_component(s, c, [&](const Component& comp) { m += comp.length(c); });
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

// An upper bound of HIC for each row r, the candidate windows whose t1 lies in segment r
// (t1 = t[r] included), so that all of them lie in [t[r], t[r+1] + Lw]. P: the integral of
// max(a, 0) from t[0] to each sample. The smaller of two bounds; the second, the dearer, only
// for rows whose first is not beaten by `found` (a HIC of a window already found: such a row
// is never searched whichever its bound, so its first bound is left as it is).
std::vector<double> row_bounds(const Pwl& p, const std::vector<double>& P, double Lw, double found,
                               double margin) {
  const std::size_t n = p.n, rows = n - 1;
  const auto& t = p.t;
  const auto& a = p.a;
  std::vector<double> row_bound(rows);
  // (1) Over the whole reach: e, the first sample at or beyond t[r+1] + Lw (or the last
  // sample); M, the largest sample value from r to e (a sliding maximum).
  {
    std::vector<std::size_t> window{0};  // indices of decreasing values: the sliding maximum
    std::size_t head = 0, e = 0;
    for (std::size_t r = 0; r < rows; ++r) {
      while (e + 1 < n && t[e] < t[r + 1] + Lw) {
        ++e;
        while (window.size() > head && a[window.back()] <= a[e]) window.pop_back();
        window.push_back(e);
      }
      while (window[head] < r) ++head;
      row_bound[r] = window_bound(P[e] - P[r], std::max(a[window[head]], 0.0), 0.0, Lw);
    }
  }
  // (2) By window widths: the widths (0, Lw] are cut into kBands bands [w_k, w_k+1] in
  // geometric steps. A window of row r with width in band k lies in [t[r], t[r+1] + w_k+1], so
  // its integral is at most P(t[r+1] + w_k+1) - P(t[r]) (P at the first sample at or beyond
  // that time bounds it from above), and its HIC at most that to the 2.5 over w_k^1.5; in the
  // narrowest band, at most w_1 M^2.5. The row's bound is the largest over the bands. Rows that
  // start long before a peak, whose windows reach the peak only when wide, so get bounds far
  // below the best window, and are never searched.
  constexpr int kBands = 24;
  constexpr double kRatio = 1.189207115002721;  // 2^(1/4)
  std::array<double, kBands + 1> w{};
  w[kBands] = Lw;
  for (int k = kBands; k > 0; --k) w[k - 1] = w[k] / kRatio;
  w[0] = 0.0;
  // The bands k >= 2 compared by the square of their bound, D^5 / w_k^3, with 1 / w_k^3 found
  // once: per band and row a few multiplications, and one square root per row, instead of two
  // square roots and a division per band and row (their latency was a fifth of HIC's time). A
  // D^5 that overflows gives an infinite bound: the row is searched, never wrongly skipped.
  std::array<double, kBands + 1> inverse_w3{};
  for (int k = 1; k < kBands; ++k) inverse_w3[k] = 1.0 / (w[k] * w[k] * w[k]);
  std::array<std::size_t, kBands + 1> idx{};  // first sample at or beyond t[r+1] + w[k]
  for (std::size_t r = 0; r < rows; ++r) {
    if (row_bound[r] * margin < found) continue;
    double narrowest = 0.0, wider_squared = 0.0;
    for (int k = 1; k <= kBands; ++k) {
      std::size_t& e = idx[k];
      e = std::max(e, r + 1);
      while (e + 1 < n && t[e] < t[r + 1] + w[k]) ++e;
      if (k == 1) {
        double m = 0.0;  // max(a, 0) over the narrowest band's reach
        for (std::size_t q = r; q <= e; ++q) m = std::max(m, a[q]);
        narrowest = w[1] * pow25(m);
      } else {
        const double D = P[e] - P[r], D2 = D * D;
        wider_squared = std::max(wider_squared, D2 * D2 * D * inverse_w3[k - 1]);
      }
    }
    row_bound[r] = std::min(row_bound[r], std::max(narrowest, std::sqrt(wider_squared)));
  }
  return row_bound;
}

// The windows t1 = t[i] - L, t2 = t[i] (family B, second kind), listed by the row of t1: those
// of row r end at the samples samples[first[r]] .. samples[first[r + 1] - 1].
struct BackWindows {
  std::vector<std::size_t> first, samples;
};
BackWindows back_windows(const Pwl& p, double L) {
  const std::size_t n = p.n, rows = n - 1;
  const auto& t = p.t;
  BackWindows b;
  b.first.assign(rows + 1, 0);
  std::vector<std::size_t> row_of(n, rows);
  // The segment of t[i] - L for each i (the k with t[k] <= t[i] - L <= t[k+1] and h(k) > 0), by a
  // pointer that only moves on (t[i] - L does not decrease): the largest k <= n - 2 with
  // t[k] <= t[i] - L, then back over segments of no length.
  for (std::size_t i = 0, k = 0; i < n; ++i) {
    const double x = t[i] - L;
    if (!(x >= t.front())) continue;
    while (k + 2 < n && t[k + 1] <= x) ++k;
    std::size_t r = k;
    while (r > 0 && p.h(r) <= 0.0) --r;
    row_of[i] = r;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (row_of[i] < rows) ++b.first[row_of[i] + 1];
  for (std::size_t r = 0; r < rows; ++r) b.first[r + 1] += b.first[r];
  b.samples.resize(b.first[rows]);
  std::vector<std::size_t> fill(b.first.begin(), b.first.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    if (row_of[i] < rows) b.samples[fill[row_of[i]]++] = i;
  return b;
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

// One function of about 150 lines, on purpose: the candidate families (A)-(F) of a row share the
// row's state (the best window so far, the running largest sample, the bounds, the roots'
// buffer) and are read against the derivation in docs/injury.md in this order. The parts that
// stand alone (row_bounds, back_windows) are functions of their own.
HicResult hic(const Series& a_g, double L) {
  check_series(a_g, "HIC");
  if (!(L > 0.0)) throw std::invalid_argument("HIC: the window limit must be positive");
  if (a_g.size() < 2) return {};
  const Pwl p(a_g);
  const std::size_t n = p.n;
  const auto& t = p.t;
  const auto& a = p.a;
  const double Lw = L * (1.0 + 1e-12);  // the widest window HicBest accepts
  HicBest best{{}, L};

  // Integral of max(a, 0) from t[0] to t[k]: bounds the integral over any window.
  std::vector<double> P(n, 0.0);
  for (std::size_t k = 1; k < n; ++k) P[k] = P[k - 1] + positive_area(a[k - 1], a[k], p.h(k - 1));

  const std::size_t rows = n - 1;
  // The bound is rigorous for the exact signal; the margin covers the rounding of the computed
  // candidates.
  constexpr double kMargin = 1.0 + 1e-6;
  auto beaten = [&](double bound) { return bound * kMargin < best.r.value; };
  // (B), first kind, for every row at once before any bound: the windows t1 = t[r], t2 = t1 + L
  // (t2's segment found by a pointer that only moves on). Full-width windows near the peak are
  // a good part of the best one, so most rows' bounds are beaten by them before their dearer
  // bound is worked out, and they need not be sorted. The search below does not consider them
  // again.
  for (std::size_t r = 0, j = 0; r < rows && t[r] + L <= t.back(); ++r) {
    while (j + 2 < n && t[j + 1] <= t[r] + L) ++j;
    while (j > 0 && p.h(j) <= 0.0) --j;  // as for the back windows: a segment of positive length
    best.consider(t[r], p.C[r], t[r] + L, p.I(j, t[r] + L - t[j]));
  }
  const std::vector<double> row_bound = row_bounds(p, P, Lw, best.r.value, kMargin);

  // Blocks of kBlock samples, aligned: the largest sample of each, so that a whole block of
  // segment pairs (below) is bounded at once, and skipped when its bound is beaten. The pair
  // bound grows with the integral, the largest sample and the widest width and falls with the
  // narrowest width, so the block's bound (the block's largest values of each) bounds every
  // pair in it: the same windows are solved as without blocks, the same maximum found.
  constexpr std::size_t kBlock = 16;
  std::vector<double> block_max((n + kBlock - 1) / kBlock, 0.0);
  for (std::size_t k = 0; k < n; ++k) block_max[k / kBlock] = std::max(block_max[k / kBlock], a[k]);
  // The largest of a[lo..hi] (hi inclusive) over whole blocks, from block_max.
  auto block_peak = [&](std::size_t lo, std::size_t hi) {
    double m = 0.0;
    for (std::size_t b = lo / kBlock; b <= hi / kBlock; ++b) m = std::max(m, block_max[b]);
    return m;
  };
  // The bound of the windows of row r whose t2 lies in [t[first], t[end]], the largest sample
  // up to t[end] being M.
  auto pair_bound = [&](std::size_t r, std::size_t first, std::size_t end, double M) {
    return window_bound(P[end] - P[r], M, std::max(t[first] - t[r + 1], 0.0),
                        std::min(Lw, t[end] - t[r]));
  };

  const BackWindows back = back_windows(p, L);
  const auto& back_first = back.first;
  const auto& back_samples = back.samples;

  // Rows in decreasing order of their bound: once a row's bound is below the best window found,
  // so are all that follow. The bound is rigorous for the exact signal; the margin covers the
  // rounding of the computed candidates.
  std::vector<std::size_t> order;
  order.reserve(rows);
  for (std::size_t r = 0; r < rows; ++r)
    if (!beaten(row_bound[r])) order.push_back(r);
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    return row_bound[x] > row_bound[y] || (row_bound[x] == row_bound[y] && x < y);
  });
  std::vector<double> roots;
  for (const std::size_t r : order) {
    if (beaten(row_bound[r])) break;
    // (B) one end at a sample, the other a full window away: t1 = t[r] was considered for every
    // row before the bounds; here t2 = t[i] with t1 = t[i] - L in this row.
    for (std::size_t b = back_first[r]; b < back_first[r + 1]; ++b) {
      const std::size_t i = back_samples[b];
      best.consider(t[i] - L, p.I(r, t[i] - L - t[r]), t[i], p.C[i]);
    }
    // Pairs (segment r, segment j >= r): (A) both ends at samples, t1 = t[r], t2 = t[j+1]; (C)
    // t1 = t[r], t2 inside segment j; (E) on the window limit; (F) interior. Each pair is first
    // bounded: t1 in [t[r], t[r+1]], t2 in [t[j], t[j+1]], so that the windows (A) of a block or
    // a pair whose bound is beaten are not computed either (a window of (A) costs two square
    // roots and a division; most of a row's are in such blocks).
    const bool r_open = p.h(r) > 0.0;
    const double sr = r_open ? p.slope(r) : 0.0;
    double M = std::max(a[r], 0.0);
    for (std::size_t j = r; j + 1 < n; ++j) {
      const bool c_pair = t[j] - t[r] < L;
      const bool ef_pair = j > r && r_open && t[j] - t[r + 1] < L;
      const bool a_pair = t[j + 1] - t[r] <= Lw;
      if (!c_pair && !a_pair && !(j > r && t[j] - t[r + 1] < L)) break;
      // A whole block of segments j .. j + kBlock - 1 bounded at once (t2 in [t[j],
      // t[j + kBlock]], the integral to t[j + kBlock], the block's largest sample).
      if (j % kBlock == 0 && j + kBlock < n) {
        const double Mb = std::max(M, block_peak(j + 1, j + kBlock));
        if (beaten(pair_bound(r, j, j + kBlock, Mb))) {
          M = Mb;
          j += kBlock - 1;
          continue;
        }
      }
      M = std::max(M, a[j + 1]);
      if (p.h(j) <= 0.0) continue;
      if (beaten(pair_bound(r, j, j + 1, M))) continue;
      if (a_pair) best.consider(t[r], p.C[r], t[j + 1], p.C[j + 1]);
      const double sj = p.slope(j);
      if (c_pair) {
        // dF/dt2 = 0 <=> 2.5 a(t2)(t2 - t1) = 1.5 (I(t2) - I(t1)); with u = t2 - t_j,
        // d = t_j - t1, D0 = C_j - C(t1): 1.75 s u^2 + (a_j + 2.5 s d) u + (2.5 a_j d - 1.5 D0) = 0
        const double d = t[j] - t[r], D0 = p.C[j] - p.C[r];
        roots.clear();
        quadratic_roots(1.75 * sj, a[j] + 2.5 * sj * d, 2.5 * a[j] * d - 1.5 * D0, roots);
        for (double u : roots)
          if (u > 0.0 && u < p.h(j)) best.consider(t[r], p.C[r], t[j] + u, p.I(j, u));
      }
      if (!ef_pair) continue;
      // (E) on the window limit t2 = t1 + L, stationary where a(t1) = a(t1 + L)
      if (sr != sj) {
        const double t1 = (a[j] - a[r] + sj * (L - t[j]) + sr * t[r]) / (sr - sj);
        const double t2 = t1 + L;
        if (t1 > t[r] && t1 < t[r + 1] && t2 > t[j] && t2 < t[j + 1])
          best.consider(t1, p.I(r, t1 - t[r]), t2, p.I(j, t2 - t[j]));
      }
      // (F) interior: a(t1) = a(t2) = alpha and alpha (t2 - t1) = 0.6 (I(t2) - I(t1)). With
      // u = (alpha - a_r)/s_r, w = (alpha - a_j)/s_j: t2 - t1 = w0 + w1 alpha and
      // I(t2) - I(t1) = g0 + (w1/2) alpha^2, so 0.7 w1 alpha^2 + w0 alpha - 0.6 g0 = 0.
      // Constant segments are skipped: there F is convex in that end (a minimum, not a maximum).
      if (sr == 0.0 || sj == 0.0) continue;
      const double w1 = 1.0 / sj - 1.0 / sr;
      const double w0 = t[j] - t[r] - a[j] / sj + a[r] / sr;
      const double g0 = p.C[j] - p.C[r] - a[j] * a[j] / (2.0 * sj) + a[r] * a[r] / (2.0 * sr);
      roots.clear();
      quadratic_roots(0.7 * w1, w0, -0.6 * g0, roots);
      for (double alpha : roots) {
        const double u = (alpha - a[r]) / sr, w = (alpha - a[j]) / sj;
        if (u > 0.0 && u < p.h(r) && w > 0.0 && w < p.h(j))
          best.consider(t[r] + u, p.I(r, u), t[j] + w, p.I(j, w));
      }
    }
    // (D) t2 = t[i], t1 inside segment r: with u = t1 - t_r, e = t2 - t_r, E0 = C(t2) - C_r:
    //   -1.75 s u^2 + (2.5 s e - a_r) u + (2.5 a_r e - 1.5 E0) = 0
    if (!r_open) continue;
    M = std::max(a[r], 0.0);
    for (std::size_t i = r + 1; i < n && t[i] - t[r + 1] < L; ++i) {
      // A whole block of samples i .. i + kBlock - 1 bounded at once, as above.
      if (i % kBlock == 0 && i + kBlock <= n) {
        const std::size_t last = i + kBlock - 1;
        const double Mb = std::max(M, block_peak(i, last));
        if (beaten(pair_bound(r, i, last, Mb))) {
          M = Mb;
          i = last;
          continue;
        }
      }
      M = std::max(M, a[i]);
      if (beaten(pair_bound(r, i, i, M))) continue;
      const double e = t[i] - t[r], E0 = p.C[i] - p.C[r];
      roots.clear();
      quadratic_roots(-1.75 * sr, 2.5 * sr * e - a[r], 2.5 * a[r] * e - 1.5 * E0, roots);
      for (double u : roots)
        if (u > 0.0 && u < p.h(r)) best.consider(t[r] + u, p.I(r, u), t[i], p.C[i]);
    }
  }
  return best.r;
}

std::vector<double> clip_levels(const Series& a) {
  check_series(a, "3 ms clip");
  return a.empty() ? std::vector<double>{} : sorted_levels(a);
}

double clip_single(const Series& a, double D) { return clip_single(a, D, clip_levels(a)); }
double clip_cumulative(const Series& a, double D) { return clip_cumulative(a, D, clip_levels(a)); }

double clip_single(const Series& a, double D, const std::vector<double>& v) {
  check_series(a, "3 ms clip");
  if (a.empty()) return 0.0;
  if (v.empty())
    throw std::invalid_argument("3 ms clip: no levels given for a series with samples");
  auto ok = [&](double c) { return longest(a, c) >= D - kLengthTolerance; };
  if (!ok(v.front())) return v.front();  // record shorter than D
  const std::size_t k = last_true(v, ok);
  if (k + 1 == v.size()) return v.back();
  const double lo = v[k], hi = v[k + 1], mid = 0.5 * (lo + hi);
  double c = lo;
  for_each_component(a, mid, [&](const Component& comp) {
    const double r0 = comp.e0 - comp.s0, r1 = comp.e1 - comp.s1;  // length = r0 + r1 c
    if (r1 < 0.0)
      c = std::max(c, std::clamp((D - r0) / r1, lo, hi));
    else if (r0 >= D - kLengthTolerance)
      c = hi;
  });
  return c;
}

double clip_cumulative(const Series& a, double D, const std::vector<double>& v) {
  check_series(a, "3 ms clip");
  if (a.empty()) return 0.0;
  if (v.empty())
    throw std::invalid_argument("3 ms clip: no levels given for a series with samples");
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
