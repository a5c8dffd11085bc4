// Criteria of injury/criteria.h against closed forms and against scripts/injury_reference.py.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "hsri3d/injury/criteria.h"

using namespace hsri3d::injury;

namespace {

constexpr double kPi = 3.14159265358979323846;

Series make(std::vector<double> t, std::vector<double> x) {
  return Series{std::move(t), std::move(x)};
}

// Square pulse of A g from t0 to t0 + D with vertical edges (repeated sample times).
Series square(double A, double t0, double D, double end) {
  return make({0.0, t0, t0, t0 + D, t0 + D, end}, {0.0, 0.0, A, A, 0.0, 0.0});
}

// Symmetric triangle of height A and base D starting at t0.
Series triangle(double A, double t0, double D, double end) {
  return make({0.0, t0, t0 + D / 2, t0 + D, end}, {0.0, 0.0, A, 0.0, 0.0});
}

// Half-sine A sin(pi (t - t0)/D) on [t0, t0 + D] sampled every h, zero before and after.
Series half_sine(double A, double t0, double D, double h, double end) {
  Series s;
  s.t.push_back(0.0);
  s.x.push_back(0.0);
  const int n = static_cast<int>(std::lround(D / h));
  for (int k = 0; k <= n; ++k) {
    s.t.push_back(t0 + D * k / n);
    s.x.push_back(A * std::sin(kPi * k / n));
  }
  s.t.push_back(end);
  s.x.push_back(0.0);
  return s;
}

double p25(double x) { return std::pow(x, 2.5); }

// Half-sine HIC with window limit L. Centered window of width w = 2Dx/pi: mean = A sin(x)/x, so
// HIC(w) = (2D/pi) A^2.5 sin^2.5(x) x^-1.5, stationary where 2.5 cot x = 1.5 / x, i.e.
// tan x = (5/3) x (solved by bisection on (0.5, 1.5)); beyond the limit x = pi L / (2D).
double half_sine_hic(double A, double D, double L) {
  double lo = 0.5, hi = 1.5;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (std::tan(mid) < 5.0 / 3.0 * mid)
      lo = mid;
    else
      hi = mid;
  }
  double x = 0.5 * (lo + hi);
  if (2 * D * x / kPi > L) x = kPi * L / (2 * D);
  return 2 * D / kPi * p25(A) * p25(std::sin(x)) * std::pow(x, -1.5);
}

std::map<std::string, std::vector<double>> read_csv(const std::string& path,
                                                    std::vector<std::string>* names = nullptr) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::string line;
  std::vector<std::string> cols;
  std::map<std::string, std::vector<double>> data;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string cell;
    if (cols.empty()) {
      while (std::getline(ss, cell, ',')) cols.push_back(cell);
      continue;
    }
    int c = 0;
    std::string first;
    while (std::getline(ss, cell, ',')) {
      if (c == 0 && names) {
        // first column is a name
        names->push_back(cell);
      } else {
        data[cols[c]].push_back(std::stod(cell));
      }
      ++c;
    }
  }
  return data;
}

}  // namespace

// Square pulse of A g and duration D: SI = int a^2.5 = A^2.5 D. Any window of width w inside the
// pulse gives w A^2.5; a window reaching outside averages in zeros: w (A D'/w)^2.5 with D' < w is
// smaller. So HIC_L = A^2.5 min(D, L), the window being the pulse itself when D <= L.
TEST(SeverityIndexAndHic, SquarePulse) {
  const double A = 80.0, D = 0.010;
  const Series s = square(A, 0.010, D, 0.060);
  EXPECT_NEAR(severity_index(s), p25(A) * D, 1e-9 * p25(A) * D);
  const HicResult h15 = hic(s, 0.015);
  EXPECT_NEAR(h15.value, p25(A) * D, 1e-9 * p25(A) * D);
  EXPECT_NEAR(h15.t1, 0.010, 1e-12);
  EXPECT_NEAR(h15.t2, 0.020, 1e-12);
  const Series longer = square(A, 0.010, 0.020, 0.060);  // D = 20 ms > 15 ms
  EXPECT_NEAR(hic(longer, 0.015).value, p25(A) * 0.015, 1e-9 * p25(A) * 0.015);
  EXPECT_NEAR(hic(longer, 0.036).value, p25(A) * 0.020, 1e-9 * p25(A) * 0.020);
}

// Triangle of height A and base D: SI = 2 int_0^{D/2} (2At/D)^2.5 dt = A^2.5 D / 3.5.
// A window of width w centred on the peak (best by symmetry and concavity) has mean
// A (1 - w/(2D)), so HIC(w) = w A^2.5 (1 - w/(2D))^2.5, stationary at w = 4D/7:
// HIC = (4D/7)(5/7)^2.5 A^2.5; when 4D/7 > L, HIC = L A^2.5 (1 - L/(2D))^2.5.
TEST(SeverityIndexAndHic, TrianglePulse) {
  const double A = 100.0;
  {
    const double D = 0.020;
    const Series s = triangle(A, 0.010, D, 0.060);
    EXPECT_NEAR(severity_index(s), p25(A) * D / 3.5, 1e-9 * p25(A) * D);
    const double expect = 4 * D / 7 * p25(5.0 / 7.0) * p25(A);
    const HicResult h = hic(s, 0.015);
    EXPECT_NEAR(h.value, expect, 1e-10 * expect);
    EXPECT_NEAR(h.t1, 0.020 - 2 * D / 7, 1e-9);
    EXPECT_NEAR(h.t2, 0.020 + 2 * D / 7, 1e-9);
    EXPECT_NEAR(hic(s, 0.036).value, expect, 1e-10 * expect);
  }
  {
    const double D = 0.040, L = 0.015;  // 4D/7 = 22.9 ms: HIC15 limited by the window
    const Series s = triangle(A, 0.010, D, 0.080);
    const double h15 = L * p25(A) * p25(1 - L / (2 * D));
    EXPECT_NEAR(hic(s, L).value, h15, 1e-10 * h15);
    const double h36 = 4 * D / 7 * p25(5.0 / 7.0) * p25(A);
    EXPECT_NEAR(hic(s, 0.036).value, h36, 1e-10 * h36);
  }
}

// Half-sine A sin(pi t/D): SI = A^2.5 (D/pi) int_0^pi sin^2.5 = A^2.5 (D/pi) sqrt(pi)
// Gamma(1.75)/Gamma(2.25). HIC from half_sine_hic above. Sampled 1200 times over D, the
// piecewise-linear signal is within (pi/1200)^2/8 = 9e-7 (relative) of the sine, so the tolerance
// is 3e-6 relative.
TEST(SeverityIndexAndHic, HalfSinePulse) {
  const double A = 60.0;
  for (double D : {0.012, 0.040}) {
    const Series s = half_sine(A, 0.005, D, D / 1200, D + 0.010);
    const double si = p25(A) * D / kPi * std::sqrt(kPi) * std::tgamma(1.75) / std::tgamma(2.25);
    EXPECT_NEAR(severity_index(s), si, 3e-6 * si) << D;
    for (double L : {0.015, 0.036}) {
      const double h = half_sine_hic(A, D, L);
      EXPECT_NEAR(hic(s, L).value, h, 3e-6 * h) << "D " << D << " L " << L;
    }
  }
}

TEST(SeverityIndexAndHic, HistoryEndsAtTheIndex) {
  const Series s = triangle(100.0, 0.010, 0.020, 0.060);
  const Series h = severity_index_history(s);
  ASSERT_EQ(h.size(), s.size());
  EXPECT_DOUBLE_EQ(h.x.front(), 0.0);
  EXPECT_NEAR(h.x.back(), severity_index(s), 1e-9);
  // at the peak: half of the triangle's index
  EXPECT_NEAR(h.x[2], severity_index(s) / 2, 1e-9 * severity_index(s));
}

TEST(SeverityIndexAndHic, SignChangeUsesMagnitude) {
  // linear from -A to +A over 2h: two triangles' halves, each A^2.5 h / 3.5
  const double A = 50.0, h = 0.01;
  const Series s = make({0.0, 2 * h}, {-A, A});
  EXPECT_NEAR(severity_index(s), 2 * p25(A) * h / 3.5, 1e-9 * p25(A) * h);
}

// Against the brute-force values of scripts/injury_reference.py on an irregularly sampled pulse
// (tests/fixtures/injury/pwl_signal.csv, pwl_reference.csv). The brute force is a feasible window
// found by search, so the exact maximum must be at least it and close to it.
TEST(ReferenceScript, IrregularPulse) {
  const std::string dir = std::string(HSRI3D_SOURCE_DIR) + "/tests/fixtures/injury/";
  auto sig = read_csv(dir + "pwl_signal.csv");
  const Series s = make(sig["t"], sig["a"]);
  ASSERT_GT(s.size(), 100u);
  std::vector<std::string> names;
  auto ref = read_csv(dir + "pwl_reference.csv", &names);
  std::map<std::string, std::array<double, 3>> r;
  for (std::size_t i = 0; i < names.size(); ++i)
    r[names[i]] = {ref["value"][i], ref["t1"][i], ref["t2"][i]};
  ASSERT_EQ(r.size(), 5u);
  // Simpson with 64 panels per segment: relative error far below 1e-9
  EXPECT_NEAR(severity_index(s), r["severity_index"][0], 1e-9 * r["severity_index"][0]);
  for (auto [name, L] : {std::pair{"hic15", 0.015}, std::pair{"hic36", 0.036}}) {
    const HicResult h = hic(s, L);
    EXPECT_GE(h.value, r[name][0] * (1 - 1e-12)) << name;
    EXPECT_NEAR(h.value, r[name][0], 1e-8 * r[name][0]) << name;
    EXPECT_NEAR(h.t1, r[name][1], 1e-6) << name;
    EXPECT_NEAR(h.t2, r[name][2], 1e-6) << name;
  }
  EXPECT_LE(hic(s, 0.015).t2 - hic(s, 0.015).t1, 0.015 * (1 + 1e-12));
  EXPECT_NEAR(clip_single(s, 0.003), r["clip3_single"][0], 1e-9 * r["clip3_single"][0]);
  EXPECT_NEAR(clip_cumulative(s, 0.003), r["clip3_cumulative"][0], 1e-9 * r["clip3_cumulative"][0]);
}

// A trapezoid whose plateau lasts exactly 3 ms: the level held for 3 ms continuously (and in total)
// is the plateau itself.
TEST(Clip, PlateauOfExactlyThreeMilliseconds) {
  const Series s = make({0.0, 0.005, 0.010, 0.013, 0.018, 0.030}, {0.0, 0.0, 60.0, 60.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(clip_single(s, 0.003), 60.0);
  EXPECT_DOUBLE_EQ(clip_cumulative(s, 0.003), 60.0);
  // with vertical edges too
  const Series q = square(45.0, 0.010, 0.003, 0.030);
  EXPECT_DOUBLE_EQ(clip_single(q, 0.003), 45.0);
  EXPECT_DOUBLE_EQ(clip_cumulative(q, 0.003), 45.0);
}

// Triangle of height A and base D: {a >= c} is one interval of length D (1 - c/A), so the single
// clip is A (1 - 3ms/D). Two equal triangles apart: total length 2 D (1 - c/A), cumulative clip
// A (1 - 1.5ms/D), single clip unchanged. Two 2 ms rectangles of 50 g with a gap: no 3 ms interval
// above any positive level (single clip 0), 4 ms in total above 50 g (cumulative 50).
TEST(Clip, TrianglesAndSeparatedRectangles) {
  const double A = 90.0, D = 0.012;
  const Series one = triangle(A, 0.010, D, 0.050);
  EXPECT_NEAR(clip_single(one, 0.003), A * (1 - 0.003 / D), 1e-9);
  EXPECT_NEAR(clip_cumulative(one, 0.003), A * (1 - 0.003 / D), 1e-9);
  const Series two = make({0.0, 0.010, 0.016, 0.022, 0.030, 0.036, 0.042, 0.060},
                          {0.0, 0.0, A, 0.0, 0.0, A, 0.0, 0.0});
  EXPECT_NEAR(clip_single(two, 0.003), A * (1 - 0.003 / D), 1e-9);
  EXPECT_NEAR(clip_cumulative(two, 0.003), A * (1 - 0.0015 / D), 1e-9);
  const Series rects = make({0.0, 0.010, 0.010, 0.012, 0.012, 0.020, 0.020, 0.022, 0.022, 0.030},
                            {0.0, 0.0, 50.0, 50.0, 0.0, 0.0, 50.0, 50.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(clip_single(rects, 0.003), 0.0);
  EXPECT_DOUBLE_EQ(clip_cumulative(rects, 0.003), 50.0);
}

// Levels sorted once for both clips give what each clip finds with its own sort; a series with
// samples and no levels is refused rather than read out of range.
TEST(Clip, LevelsSortedOnceGiveTheSameClips) {
  const Series two = make({0.0, 0.010, 0.016, 0.022, 0.030, 0.036, 0.042, 0.060},
                          {0.0, 0.0, 90.0, 0.0, 0.0, 90.0, 0.0, 0.0});
  const Series q = square(45.0, 0.010, 0.003, 0.030);
  for (const Series& s : {two, q}) {
    const std::vector<double> levels = clip_levels(s);
    EXPECT_TRUE(std::is_sorted(levels.begin(), levels.end()));
    EXPECT_EQ(clip_single(s, 0.003, levels), clip_single(s, 0.003));
    EXPECT_EQ(clip_cumulative(s, 0.003, levels), clip_cumulative(s, 0.003));
  }
  EXPECT_EQ(clip_levels(two), (std::vector<double>{0.0, 90.0}));
  EXPECT_THROW(clip_single(two, 0.003, {}), std::invalid_argument);
  EXPECT_THROW(clip_cumulative(two, 0.003, {}), std::invalid_argument);
}

// Two triangles above a tolerance of 40: crossings by similar triangles.
// First: 0 at 10 ms -> 100 at 20 ms -> 0 at 30 ms: above 40 from 14 ms to 26 ms (12 ms), peak
// 100 at 20 ms. Second: 0 at 50 ms -> 80 at 55 ms -> 0 at 60 ms: from 52.5 ms to 57.5 ms (5 ms).
TEST(Excursions, TwoPeaksMakeTwoLines) {
  const Series s = make({0.0, 0.010, 0.020, 0.030, 0.050, 0.055, 0.060, 0.080},
                        {0.0, 0.0, 100.0, 0.0, 0.0, 80.0, 0.0, 0.0});
  const auto e = excursions(s, 40.0, ExceedMode::Above);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_NEAR(e[0].start, 0.014, 1e-12);
  EXPECT_NEAR(e[0].end, 0.026, 1e-12);
  EXPECT_NEAR(e[0].duration(), 0.012, 1e-12);
  EXPECT_DOUBLE_EQ(e[0].peak, 100.0);
  EXPECT_DOUBLE_EQ(e[0].t_peak, 0.020);
  EXPECT_NEAR(e[1].start, 0.0525, 1e-12);
  EXPECT_NEAR(e[1].end, 0.0575, 1e-12);
  EXPECT_NEAR(e[1].duration(), 0.005, 1e-12);
  EXPECT_DOUBLE_EQ(e[1].peak, 80.0);
  EXPECT_TRUE(excursions(s, 100.0, ExceedMode::Above).empty());  // strictly above
}

TEST(Excursions, MagnitudeBelowAndRecordEnds) {
  // +50 to -50 in 1 ms, tolerance 10 in magnitude: above +10 until 0.4 ms, below -10 from 0.6 ms
  const Series s = make({0.0, 0.001}, {50.0, -50.0});
  const auto e = excursions(s, 10.0, ExceedMode::Magnitude);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_DOUBLE_EQ(e[0].start, 0.0);  // the record begins beyond the tolerance
  EXPECT_NEAR(e[0].end, 0.0004, 1e-15);
  EXPECT_DOUBLE_EQ(e[0].peak, 50.0);
  EXPECT_NEAR(e[1].start, 0.0006, 1e-15);
  EXPECT_DOUBLE_EQ(e[1].end, 0.001);  // and ends beyond it
  EXPECT_DOUBLE_EQ(e[1].peak, -50.0);
  // a lower angle limit: -35 -> -75 -> -35 against -60, below from 1/8 of the way down
  const Series a = make({0.0, 0.010, 0.020}, {-35.0, -75.0, -35.0});
  const auto b = excursions(a, -60.0, ExceedMode::Below);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_NEAR(b[0].start, 0.010 * 25.0 / 40.0, 1e-15);
  EXPECT_NEAR(b[0].end, 0.010 + 0.010 * 15.0 / 40.0, 1e-15);
  EXPECT_DOUBLE_EQ(b[0].peak, -75.0);
}

TEST(Excursions, StartAsThe1971ExcesComputedIt) {
  // -40 -> 300 -> 50 over 5 ms steps against 100 in magnitude. Linear crossing: 5 ms x 140/340;
  // the 1971 arithmetic (tol - |x[k-1]|) / |x[k] - x[k-1]|: 5 ms x 60/340. Ends agree.
  const Series s = make({0.0, 0.005, 0.010}, {-40.0, 300.0, 50.0});
  const auto lin = excursions(s, 100.0, ExceedMode::Magnitude);
  const auto old = excursions(s, 100.0, ExceedMode::Magnitude, Crossing::Report1971);
  ASSERT_EQ(lin.size(), 1u);
  ASSERT_EQ(old.size(), 1u);
  EXPECT_NEAR(lin[0].start, 0.005 * 140.0 / 340.0, 1e-15);
  EXPECT_NEAR(old[0].start, 0.005 * 60.0 / 340.0, 1e-15);
  EXPECT_NEAR(lin[0].end, 0.005 + 0.005 * 200.0 / 250.0, 1e-15);
  EXPECT_DOUBLE_EQ(old[0].end, lin[0].end);
  // the mirror image gives the same times for the negative excursion
  const Series m = make({0.0, 0.005, 0.010}, {40.0, -300.0, -50.0});
  const auto mo = excursions(m, 100.0, ExceedMode::Magnitude, Crossing::Report1971);
  ASSERT_EQ(mo.size(), 1u);
  EXPECT_NEAR(mo[0].start, 0.005 * 60.0 / 340.0, 1e-15);
  EXPECT_DOUBLE_EQ(mo[0].peak, -300.0);
  // a preceding sample of the same sign: both are the linear crossing
  const Series same = make({0.0, 0.005}, {40.0, 300.0});
  EXPECT_NEAR(excursions(same, 100.0, ExceedMode::Magnitude, Crossing::Report1971)[0].start,
              0.005 * 60.0 / 260.0, 1e-15);
  // a jump from beyond -tol to beyond +tol: the 1971 start would fall before the step; kept at it
  const Series jump = make({0.0, 0.005}, {-200.0, 300.0});
  const auto j = excursions(jump, 100.0, ExceedMode::Magnitude, Crossing::Report1971);
  ASSERT_EQ(j.size(), 2u);
  const auto& pos = j[0].peak > 0 ? j[0] : j[1];
  const auto& neg = j[0].peak > 0 ? j[1] : j[0];
  EXPECT_DOUBLE_EQ(pos.start, 0.0);  // clamped to t[k-1] (the linear crossing: 0.003)
  EXPECT_DOUBLE_EQ(neg.start, 0.0);  // the record begins beyond -tol
  EXPECT_NEAR(neg.end, 0.005 * 100.0 / 500.0, 1e-15);
  // Above and Below tests are unaffected
  EXPECT_NEAR(excursions(s, 100.0, ExceedMode::Above, Crossing::Report1971)[0].start, lin[0].start,
              1e-15);
}
