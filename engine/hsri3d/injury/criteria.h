#pragma once
// Injury criteria on piecewise-linear signals (signal.h). Every function treats its Series as the
// exact piecewise-linear function through its samples, so results are exact for that function
// (not approximations of it on a grid); docs/injury.md gives each definition.

#include <vector>

#include "hsri3d/injury/signal.h"

namespace hsri3d::injury {

// Gadd severity index (report Table 15 item 1; Gadd 1966): SI = integral of |a(t)|^2.5 dt over
// the whole record, a in g, t in s. On a segment where a goes linearly from a0 to a1 (same sign)
// over h: h (|a1|^3.5 - |a0|^3.5) / (3.5 (|a1| - |a0|)); segments that change sign are split at
// the zero.
double severity_index(const Series& a_g);
// The running integral at every sample time (same times as a_g).
Series severity_index_history(const Series& a_g);

// Head injury criterion with window limit L (s):
//   HIC_L = max over t1 < t2, t2 - t1 <= L, of (t2 - t1) [ (1/(t2 - t1)) int_t1^t2 a dt ]^2.5,
// a the resultant in g (assumed >= 0), t1 and t2 anywhere in the record (not only at samples).
// Exact: on every pair of segments the candidates of the maximum are the roots of the stationarity
// conditions (a(t1) = a(t2) = 0.6 mean, or a(t1) = a(t2) on t2 - t1 = L, or one end at a sample),
// which are linear or quadratic equations for a piecewise-linear a.
// Candidates are grouped by the segment of t1 (a row: windows within [t_r, t_r+1 + L]); rows are
// tried in decreasing order of an upper bound (prefix integral of max(a, 0) and the largest sample
// in the row, docs/injury.md), and each segment pair is bounded again before any root is solved,
// so that only windows that could beat the best one found are solved. Equal values: the earliest
// window (smallest t1, then t2). Work O(n log n) plus the rows that survive the bound (near the
// peak; O(n k) at worst, k = samples within one window).
struct HicResult {
  double value = 0.0;  // g^2.5 s
  double t1 = 0.0;     // s
  double t2 = 0.0;     // s
};
HicResult hic(const Series& a_g, double max_window);

// 3 ms clip and its cumulative form, for a duration D (0.003 s):
//   single-peak: the highest level c such that a(t) >= c throughout some interval of length D
//                (max over t of min of a on [t, t + D]);
//   cumulative:  the highest level c such that the total time with a(t) >= c is at least D.
// Both exact for the piecewise-linear a (the length and the measure of the level set are linear in
// c between sample values). Lengths are compared with a tolerance of 1e-12 s. When the record is
// shorter than D, both return the record's minimum (single) or its lowest value (cumulative).
double clip_single(const Series& a, double duration);
double clip_cumulative(const Series& a, double duration);
// The same with the series' distinct sample values in increasing order (clip_levels), which both
// search: a series with both clips is sorted once.
std::vector<double> clip_levels(const Series& a);
double clip_single(const Series& a, double duration, const std::vector<double>& levels);
double clip_cumulative(const Series& a, double duration, const std::vector<double>& levels);

// Excursions beyond a tolerance (the report's EXCES, Table 23 item 13): maximal intervals where
//   Above:     x > tol,
//   Below:     x < tol,
//   Magnitude: |x| > tol (positive and negative excursions found separately, so a swing from
//              +tol to -tol between two samples makes two excursions),
// with start and end at the linearly interpolated crossing (the first or last sample time when the
// record begins or ends beyond the tolerance), peak the sample farthest beyond (its signed value;
// the first such sample on ties) and its time. Sorted by start time.
//
// Crossing::Report1971 reproduces the start of a Magnitude excursion as the 1971 EXCES computed
// it (found from Table 15 page 4, docs/injury.md): t[k-1] + h (tol - |x[k-1]|) / |x[k] - x[k-1]|,
// which differs from the linear crossing only when x changes sign across the start (then it is
// earlier); kept within [t[k-1], t[k]]. Ends, and Above and Below tests, are the same in both.
enum class ExceedMode { Above, Below, Magnitude };
enum class Crossing { Linear, Report1971 };
struct Excursion {
  double peak = 0.0;
  double t_peak = 0.0;  // s
  double start = 0.0;   // s
  double end = 0.0;     // s
  double duration() const { return end - start; }
};
std::vector<Excursion> excursions(const Series& x, double tol, ExceedMode mode,
                                  Crossing crossing = Crossing::Linear);

// Largest |x| and its time (first on ties); {0, 0} for an empty series.
struct Peak {
  double value = 0.0;  // signed
  double time = 0.0;
};
Peak peak_magnitude(const Series& x);

}  // namespace hsri3d::injury
