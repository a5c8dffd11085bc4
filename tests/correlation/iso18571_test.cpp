// ISO/TS 18571 (correlation/iso18571.h): the standard's properties on analytic curves and
// hand-computed cases of each score.
#include "hsri3d/correlation/iso18571.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

using namespace hsri3d;
using namespace hsri3d::correlation;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A crash pulse: a half sine of 60 on 20-80 ms with a smaller rebound, sampled at 10 kHz over
// 0-120 ms (1201 samples).
double pulse(double t) {
  double v = 0.0;
  if (t > 0.02 && t < 0.08) v += 60.0 * std::sin(kPi * (t - 0.02) / 0.06);
  if (t > 0.08 && t < 0.11) v -= 12.0 * std::sin(kPi * (t - 0.08) / 0.03);
  return v;
}

injury::Series sampled(double (*f)(double), double scale = 1.0, double shift = 0.0, double t0 = 0.0,
                       double t1 = 0.12) {
  injury::Series s;
  for (int k = 0; t0 + 1e-4 * k <= t1 + 1e-12; ++k) {
    const double t = t0 + 1e-4 * k;
    s.t.push_back(t);
    s.x.push_back(scale * f(t - shift));
  }
  return s;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

TEST(Iso18571, IdenticalCurvesRateOne) {
  const auto t = sampled(pulse);
  const Iso18571Rating r = rate_iso18571(t, t, kNaN, kNaN);
  EXPECT_DOUBLE_EQ(r.corridor, 1.0);
  EXPECT_DOUBLE_EQ(r.phase, 1.0);
  EXPECT_DOUBLE_EQ(r.magnitude, 1.0);
  EXPECT_DOUBLE_EQ(r.slope, 1.0);
  EXPECT_DOUBLE_EQ(r.rating, 1.0);
  EXPECT_EQ(r.grade, Grade::Excellent);
  EXPECT_EQ(r.samples, 1201u);
  EXPECT_EQ(r.shift_samples, 0);
}

TEST(Iso18571, PureTimeShiftLowersPhaseAndShiftedBackNothingElse) {
  // The comparison 4 ms late: 40 samples of 1201; m* = 0.2 x 1201 = 240.2 samples, so
  // E_P = (240.2 - 40) / 240.2.
  const auto t = sampled(pulse);
  const auto c = sampled(pulse, 1.0, 0.004);
  const Iso18571Rating r = rate_iso18571(t, c, kNaN, kNaN);
  EXPECT_EQ(r.shift_samples, 40);
  EXPECT_NEAR(r.time_shift, 0.004, 1e-12);
  EXPECT_NEAR(r.phase, (240.2 - 40.0) / 240.2, 1e-12);
  // At the found shift the overlapping parts are the same samples: magnitude and slope are 1.
  EXPECT_NEAR(r.magnitude, 1.0, 1e-12);
  EXPECT_NEAR(r.slope, 1.0, 1e-12);
  EXPECT_LT(r.corridor, 0.95);  // the corridor is rated unshifted: the shift costs there
  // Early by the same amount: the shift's sign turns.
  EXPECT_EQ(rate_iso18571(c, t, kNaN, kNaN).shift_samples, -40);
  // Shifted back, every score is 1 again.
  const auto back = sampled(pulse, 1.0, 0.0);
  const Iso18571Rating b = rate_iso18571(t, back, kNaN, kNaN);
  EXPECT_DOUBLE_EQ(b.rating, 1.0);
}

TEST(Iso18571, ScaledCurveLowersMagnitudeAndCorridorNotPhase) {
  const auto t = sampled(pulse);
  const auto c = sampled(pulse, 1.2);
  const Iso18571Rating r = rate_iso18571(t, c, kNaN, kNaN);
  EXPECT_EQ(r.shift_samples, 0);
  EXPECT_DOUBLE_EQ(r.phase, 1.0);
  EXPECT_NEAR(r.correlation, 1.0, 1e-12);
  EXPECT_LT(r.magnitude, 0.9);
  EXPECT_GT(r.magnitude, 0.0);
  EXPECT_LT(r.corridor, 0.95);
  // Slope: every derivative 1.2 times the reference's, so eps_S = 0.2 and E_S = (2 - 0.2) / 2.
  EXPECT_NEAR(r.slope_error, 0.2, 1e-12);
  EXPECT_NEAR(r.slope, 0.9, 1e-12);
  // Without warping the magnitude error would be 0.2 exactly; warping can only lower it.
  EXPECT_LE(r.magnitude_error, 0.2 + 1e-12);
}

TEST(Iso18571, NoiseLowersSlope) {
  const auto t = sampled(pulse);
  auto c = t;
  // 500 Hz noise of amplitude 0.5 (under 1 % of the peak): inside the inner corridor, small in
  // magnitude, but its derivative (0.5 x 2 pi x 500 = 1571 /s) is of the order of the pulse's
  // (60 pi / 0.06 = 3142 /s at most; the 9-point smoothing keeps about 80 % of it). Central
  // differences cancel noise that alternates from sample to sample, so the noise is not that.
  for (std::size_t k = 0; k < c.size(); ++k) c.x[k] += 0.5 * std::sin(2.0 * kPi * double(k) / 20.0);
  const Iso18571Rating r = rate_iso18571(t, c, kNaN, kNaN);
  EXPECT_DOUBLE_EQ(r.corridor, 1.0);  // |d| <= 0.5 < a0 x 60 = 3
  EXPECT_EQ(r.shift_samples, 0);
  EXPECT_LT(r.slope, 0.8);
  EXPECT_GT(r.magnitude, 0.95);
}

TEST(Iso18571, CorridorScoreByHand) {
  // max|T| = 10: inner corridor 0.5, outer 5. Deviations 0 (1), 0.5 (1: on the inner edge),
  // 2.75 ((5 - 2.75) / 4.5 = 0.5, squared 0.25), 5 (0) and 7 (0): mean (1 + 1 + 0.25) / 5.
  const std::vector<double> T = {10, 10, 10, 10, 10};
  const std::vector<double> C = {10, 10.5, 12.75, 15, 3};
  EXPECT_NEAR(corridor_score(T, C, {}), 2.25 / 5.0, 1e-15);
}

TEST(Iso18571, GradesAtTheirBounds) {
  EXPECT_EQ(grade_of(0.95), Grade::Excellent);
  EXPECT_EQ(grade_of(0.94), Grade::Good);
  EXPECT_EQ(grade_of(0.80), Grade::Fair);
  EXPECT_EQ(grade_of(0.81), Grade::Good);
  EXPECT_EQ(grade_of(0.58), Grade::Poor);
  EXPECT_EQ(grade_of(0.59), Grade::Fair);
  EXPECT_STREQ(grade_name(Grade::Fair), "fair");
}

TEST(Iso18571, SmoothedSlopeOfALineIsItsSlope) {
  std::vector<double> x;
  for (int k = 0; k < 20; ++k) x.push_back(3.0 * k * 1e-4 + 1.0);
  for (double d : smoothed_slope(x, 1e-4)) EXPECT_NEAR(d, 3.0, 1e-9);
  // A step of 1 between samples 9 and 10: central differences 0.5/dt at 9 and 10, averaged over
  // 9 points at 5..14 -> 1/(9 dt) at sample 9.
  std::vector<double> s(20, 0.0);
  for (int k = 10; k < 20; ++k) s[k] = 1.0;
  const auto d = smoothed_slope(s, 1.0);
  EXPECT_NEAR(d[9], 1.0 / 9.0, 1e-15);
  EXPECT_NEAR(d[0], 0.0, 1e-15);
}

TEST(Iso18571, WarpingMatchesAShiftedPeak) {
  // Two equal triangles two samples apart: warping aligns them, so the error is far below the
  // unwarped one.
  std::vector<double> T(40, 0.0), C(40, 0.0);
  for (int k = 0; k < 5; ++k) {
    T[15 + k] = T[25 - k] = k;
    C[17 + k] = C[27 - k] = k;
  }
  T[20] = C[22] = 5;
  double unwarped = 0.0, sum = 0.0;
  for (int k = 0; k < 40; ++k) {
    unwarped += std::abs(C[k] - T[k]);
    sum += std::abs(T[k]);
  }
  EXPECT_LT(dtw_magnitude_error(T, C, 0.1), 0.25 * unwarped / sum);
  EXPECT_DOUBLE_EQ(dtw_magnitude_error(T, T, 0.1), 0.0);
}

TEST(Iso18571, BadIntervalsAreRefused) {
  const auto t = sampled(pulse);
  const auto late = sampled(pulse, 1.0, 0.0, 0.05, 0.2);
  EXPECT_THROW(rate_iso18571(t, late, 0.0, 0.1), RatingError);  // not covered by `late`
  EXPECT_THROW(rate_iso18571(t, t, 0.0, 0.0005), RatingError);  // 6 samples
  injury::Series zero = t;
  for (double& v : zero.x) v = 0.0;
  EXPECT_THROW(rate_iso18571(zero, t, kNaN, kNaN), RatingError);
  try {
    rate_iso18571(t, late, 0.0, 0.1);
  } catch (const RatingError& e) {
    EXPECT_NE(std::string(e.what()).find("not covered"), std::string::npos);
  }
}

// The same rating computed independently (scripts/iso18571_reference.py, plain Python from the
// definitions): a pulse against a copy 2.3 ms late, 10 % larger, with a 400 Hz ripple.
double distorted(double t) { return 1.1 * pulse(t - 0.0023) + 0.8 * std::sin(2 * kPi * 400 * t); }

TEST(Iso18571, AgreesWithAnIndependentComputation) {
  std::ifstream in(std::string(HSRI3D_SOURCE_DIR) +
                   "/tests/fixtures/correlation/iso18571_case.json");
  ASSERT_TRUE(in) << "fixture missing";
  const nlohmann::json ref = nlohmann::json::parse(in);
  const Iso18571Rating r = rate_iso18571(sampled(pulse), sampled(distorted), kNaN, kNaN);
  EXPECT_EQ(r.shift_samples, ref["shift_samples"].get<long>());
  EXPECT_NEAR(r.corridor, ref["corridor"].get<double>(), 1e-12);
  EXPECT_NEAR(r.phase, ref["phase"].get<double>(), 1e-12);
  EXPECT_NEAR(r.magnitude_error, ref["magnitude_error"].get<double>(), 1e-12);
  EXPECT_NEAR(r.magnitude, ref["magnitude"].get<double>(), 1e-12);
  EXPECT_NEAR(r.slope_error, ref["slope_error"].get<double>(), 1e-12);
  EXPECT_NEAR(r.slope, ref["slope"].get<double>(), 1e-12);
  EXPECT_NEAR(r.rating, ref["rating"].get<double>(), 1e-12);
  EXPECT_EQ(r.grade, Grade::Good);  // 0.841
}
