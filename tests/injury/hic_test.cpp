// injury::hic (rows of windows pruned by an upper bound) against the exhaustive implementation it
// replaced (hic_reference.h): the same maximum to 1e-12 relative, at the same window where the
// maximum is unique, on random pulses and on the closed-form pulses (half-sine, triangle, square).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hsri3d/injury/criteria.h"
#include "injury/hic_reference.h"

using namespace hsri3d::injury;

namespace {

constexpr double kPi = 3.14159265358979323846;

void expect_same(const Series& s, double L, bool unique_window, const std::string& what) {
  const HicResult now = hic(s, L);
  const HicResult ref = reference::hic(s, L);
  EXPECT_NEAR(now.value, ref.value, 1e-12 * ref.value) << what << " L " << L;
  EXPECT_LE(now.t2 - now.t1, L * (1 + 1e-12)) << what;
  if (unique_window) {
    EXPECT_NEAR(now.t1, ref.t1, 1e-12) << what;
    EXPECT_NEAR(now.t2, ref.t2, 1e-12) << what;
  }
}

// A pulse sampled as the integrator samples: steps of h, halved and doubled at random, with an
// occasional jump (two samples at one time); values a smooth pulse plus noise.
Series random_pulse(std::mt19937& rng, int n, bool allow_negative) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Series s;
  double t = 0.0;
  const double peak_time = 0.02 + 0.1 * u(rng), width = 0.005 + 0.04 * u(rng);
  const double height = 20.0 + 150.0 * u(rng);
  double h = 0.0005;
  for (int k = 0; k < n; ++k) {
    s.t.push_back(t);
    const double x = (t - peak_time) / width;
    double a = height * std::exp(-x * x) + 10.0 * (u(rng) - (allow_negative ? 0.6 : 0.0));
    if (!allow_negative) a = std::abs(a);
    s.x.push_back(a);
    const double r = u(rng);
    if (r < 0.1 && h > 0.0005 / 64)
      h *= 0.5;
    else if (r < 0.2 && h < 0.0005)
      h *= 2.0;
    t += r > 0.98 ? 0.0 : h;  // a jump now and then
  }
  return s;
}

TEST(HicAgainstReference, RandomPulses) {
  std::mt19937 rng(20261216);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 20 + static_cast<int>(rng() % 500);
    const bool negative = trial % 4 == 3;
    const Series s = random_pulse(rng, n, negative);
    for (double L : {0.003, 0.015, 0.036, 1.0})
      expect_same(s, L, true, "trial " + std::to_string(trial));
  }
}

TEST(HicAgainstReference, HalfSineTriangleSquare) {
  for (double D : {0.003, 0.010, 0.020, 0.050, 0.100}) {
    for (double h : {0.0005, 0.0001}) {
      Series sine;
      sine.t.push_back(0.0);
      sine.x.push_back(0.0);
      const int n = static_cast<int>(std::lround(D / h));
      for (int k = 0; k <= n; ++k) {
        sine.t.push_back(0.01 + D * k / n);
        sine.x.push_back(80.0 * std::sin(kPi * k / n));
      }
      sine.t.push_back(0.01 + D + 0.05);
      sine.x.push_back(0.0);
      // The sampled half-sine is symmetric: windows of equal value may mirror each other.
      for (double L : {0.015, 0.036})
        expect_same(sine, L, false, "half-sine D " + std::to_string(D));
    }
    const Series tri{{0.0, 0.01, 0.01 + D / 2, 0.01 + D, 0.2}, {0.0, 0.0, 100.0, 0.0, 0.0}};
    const Series sq{{0.0, 0.01, 0.01, 0.01 + D, 0.01 + D, 0.2}, {0.0, 0.0, 70.0, 70.0, 0.0, 0.0}};
    for (double L : {0.015, 0.036}) {
      expect_same(tri, L, true, "triangle D " + std::to_string(D));
      // A plateau longer than the window: every window inside it is a maximum.
      expect_same(sq, L, D <= L, "square D " + std::to_string(D));
    }
  }
}

TEST(HicAgainstReference, PlateauGivesAWindowInsideIt) {
  // 70 g from 10 to 50 ms: every 15 ms window inside is a maximum (equal up to rounding).
  const Series sq{{0.0, 0.01, 0.01, 0.05, 0.05, 0.2}, {0.0, 0.0, 70.0, 70.0, 0.0, 0.0}};
  const HicResult h = hic(sq, 0.015);
  EXPECT_NEAR(h.value, 0.015 * std::pow(70.0, 2.5), 1e-12 * h.value);
  EXPECT_GE(h.t1, 0.010 - 1e-12);
  EXPECT_LE(h.t2, 0.050 + 1e-12);
  EXPECT_NEAR(h.t2 - h.t1, 0.015, 1e-12);
}

TEST(HicAgainstReference, FlatAndEmptySignals) {
  const Series zero{{0.0, 0.01, 0.02}, {0.0, 0.0, 0.0}};
  EXPECT_EQ(hic(zero, 0.015).value, 0.0);
  const Series negative{{0.0, 0.01, 0.02}, {-1.0, -2.0, -1.0}};
  EXPECT_EQ(hic(negative, 0.015).value, 0.0);
  const Series one{{0.0}, {5.0}};
  EXPECT_EQ(hic(one, 0.015).value, 0.0);
}

}  // namespace
