// The rules of 4.4 on their own: Table 20 against its printed values, the degree to which each
// predictor and corrector of (4.4.2) and (4.4.4) is exact, the Bessel interpolation (4.4.7) and
// the Milne-Hamming modifier formula (4.4.7 concluded), each on polynomials.

#include <gtest/gtest.h>

#include <cmath>

#include "hsri3d/integration/adams_moulton.h"
#include "hsri3d/integration/euler_trapezoid_simpson.h"
#include "hsri3d/integration/milne_hamming.h"
#include "hsri3d/integration/rule_coefficients.h"
#include "hsri3d/integration/step_size_change.h"
#include "test_systems.h"

namespace hsri3d::test {
namespace {

TEST(TableTwenty, MatchesThePrintedValues) {
  // Lines 1-29 as printed, with c28 mended from -0.368055555555556.
  const double printed[30] = {0.0,
                              1.5,
                              0.5,
                              1.916666666666667,
                              -1.333333333333333,
                              0.416666666666667,
                              0.666666666666667,
                              -0.083333333333333,
                              2.291666666666667,
                              -2.458333333333333,
                              1.541666666666667,
                              0.375,
                              0.791666666666667,
                              -0.208333333333333,
                              0.041666666666667,
                              2.640277777777778,
                              -3.852777777777778,
                              3.633333333333333,
                              -1.769444444444444,
                              0.348611111111111,
                              0.897222222222222,
                              -0.366666666666667,
                              0.147222222222222,
                              -0.026388888888889,
                              0.346527777777778,
                              0.907638888888889,
                              -0.3875,
                              0.168055555555556,
                              -0.036805555555556,
                              0.002083333333333};
  for (int i = 1; i <= 29; ++i) EXPECT_NEAR(rule::c[i], printed[i], 6e-16) << "c" << i;
  const auto r = rule::RungeKuttaConstants::ralston();
  EXPECT_EQ(r.c30, 0.4);
  EXPECT_EQ(r.c31, 0.45573725421878943);
  EXPECT_EQ(r.c41, 0.17118478121951903);
  // Consistency of the derived constants: stage nodes and weights.
  for (const auto& k : {r, rule::RungeKuttaConstants::classical()}) {
    EXPECT_NEAR(k.c42, k.c31, 1e-15);  // K_3 taken at t + c31 dt
    EXPECT_NEAR(k.c44, k.c34, 1e-15);
    EXPECT_NEAR(k.c47, 1.0, 1e-15);
    // Z_1 weights on dt^2 K'': sum = 1/2, as a second-order Taylor term needs.
    EXPECT_NEAR(k.c48 + k.c49 + k.c50, 0.5, 1e-15);
  }
}

// Velocity predictor sum_j b_j (-j)^m and corrector a* + sum_j a_j (-j)^m against the integral
// of t^m over one step, 1/(m+1): the degree up to which each rule is exact.
int explicit_degree(const AdamsForm& f) {
  for (int m = 0;; ++m) {
    double s = 0.0;
    for (int j = 0; j < f.points; ++j) s += f.explicit_weight[j] * std::pow(-j, m);
    if (std::abs(s - 1.0 / (m + 1)) > 1e-14) return m - 1;
  }
}
int implicit_degree(const AdamsForm& f) {
  for (int m = 0;; ++m) {
    double s = f.implicit_new;
    for (int j = 0; j < f.points; ++j) s += f.implicit_weight[j] * std::pow(-j, m);
    if (std::abs(s - 1.0 / (m + 1)) > 1e-14) return m - 1;
  }
}

TEST(AdamsForms, DegreesOfExactness) {
  // (4.4.4): Euler predictor / trapezoid corrector; AB2 / AM3; AB3 / AM4.
  EXPECT_EQ(explicit_degree(lower_order_form(1)), 0);
  EXPECT_EQ(implicit_degree(lower_order_form(1)), 1);
  EXPECT_EQ(explicit_degree(lower_order_form(2)), 1);
  EXPECT_EQ(implicit_degree(lower_order_form(2)), 2);
  EXPECT_EQ(explicit_degree(lower_order_form(3)), 2);
  EXPECT_EQ(implicit_degree(lower_order_form(3)), 3);
  // (4.4.2): AB4 / AM5; AB5 / the five-point corrector of Table 20, exact to degree four only.
  EXPECT_EQ(explicit_degree(adams_moulton_form(4)), 3);
  EXPECT_EQ(implicit_degree(adams_moulton_form(4)), 4);
  EXPECT_EQ(explicit_degree(adams_moulton_form(5)), 4);
  EXPECT_EQ(implicit_degree(adams_moulton_form(5)), 4);
  EXPECT_EQ(&adams_moulton_form(7), &adams_moulton_form(5));
  EXPECT_EQ(&adams_moulton_form(2), &lower_order_form(2));
}

// A system whose solution is z = t^m: zdd = m (m-1) t^(m-2) given as a function of time.
FunctionSystem polynomial_system(int m) {
  return FunctionSystem(1, [m](double t, const VecX&, const VecX&, VecX& zdd) {
    zdd[0] = m < 2 ? 0.0 : m * (m - 1) * std::pow(t, m - 2);
  });
}
void polynomial(int m, double t, VecX& z, VecX& zd, VecX& zdd) {
  z = VecX::Constant(1, std::pow(t, m));
  zd = VecX::Constant(1, m < 1 ? 0.0 : m * std::pow(t, m - 1));
  zdd = VecX::Constant(1, m < 2 ? 0.0 : m * (m - 1) * std::pow(t, m - 2));
}

// (4.4.7) interpolates z_-1/2, z_-3/2 (and the velocities) from four points: exact for degree
// six, not seven.
TEST(BesselHalving, ExactToDegreeSix) {
  for (int m = 0; m <= 7; ++m) {
    EstablishedHistory h(1);
    VecX z, zd, zdd;
    const double dt_old = 0.5, t0 = 1.0;
    for (int j = -3; j <= 0; ++j) {
      polynomial(m, t0 + j * dt_old, z, zd, zdd);
      // ticks of the TimeGrid below: dt_max = 0.5 is 2^20 ticks
      h.enter(t0 + j * dt_old, (j + 2) * TimeGrid::ticks_per_step(0), z, zd, zdd);
    }
    FunctionSystem sys = polynomial_system(m);
    IntegratorStatistics stats;
    const VecX mu = VecX::Ones(1);
    int level = 0;
    StepContext ctx(sys, h, TimeGrid{0.0, dt_old}, 10, mu, 1.0, 0.0, stats, level);
    ctx.halve_step();
    BesselHalving halving(1);
    halving.apply(ctx);
    ASSERT_EQ(h.size(), 5);
    EXPECT_EQ(stats.evaluations, 2);
    double worst = 0.0;
    for (int j = 0; j >= -4; --j) {
      const double t = t0 + j * dt_old / 2;
      EXPECT_NEAR(h[j].t, t, 1e-15);
      polynomial(m, t, z, zd, zdd);
      worst = std::max({worst, std::abs(h[j].z[0] - z[0]), std::abs(h[j].zd[0] - zd[0]),
                        std::abs(h[j].zdd[0] - zdd[0])});
    }
    if (m <= 6) {
      EXPECT_LT(worst, 1e-13) << "degree " << m;
    } else {
      EXPECT_GT(worst, 1e-3) << "degree " << m;
    }
  }
}

// The modifier formula p_0 - c_0 = (242/27)(z_0 - z_-3) - (121/36) dt (z'_0 + 3 z'_-1 + ...)
// reproduces the Milne predictor-corrector difference of the step that produced point 0 for
// polynomials up to degree five (its leading term, -(121/360) dt^5 z^(6), is exact there).
TEST(MilneHamming, ModifierFormulaIsThePredictorCorrectorDifference) {
  const double dt = 0.25;
  for (int m = 0; m <= 6; ++m) {
    // Velocities zd = t^m (the formula acts the same on z and zd): history at t = -3..0 dt.
    EstablishedHistory h(1);
    auto at = [&](double t, VecX& z, VecX& zd, VecX& zdd) {
      z = VecX::Constant(1, std::pow(t, m + 1) / (m + 1));
      zd = VecX::Constant(1, std::pow(t, m));
      zdd = VecX::Constant(1, m < 1 ? 0.0 : m * std::pow(t, m - 1));
    };
    VecX z, zd, zdd;
    for (int j = -3; j <= 0; ++j) {
      at(1.0 + j * dt, z, zd, zdd);
      h.enter(1.0 + j * dt, 0, z, zd, zdd);
    }
    MilneHamming milne(1);
    milne.history_changed(h, dt);
    VecX tz(1), tzd(1);
    milne.predict(h, dt, tz, tzd);
    at(1.0 + dt, z, zd, zdd);  // the exact accelerations at the new point
    milne.correct(h, dt, zdd, tz, tzd);
    milne.accepted(tz, tzd);
    const double pc_velocity = milne.predicted_minus_corrected_zd()[0];
    h.enter(1.0 + dt, 0, z, zd, zdd);
    VecX pcx(1), pcv(1);
    MilneHamming::modifier_from_history(h, dt, pcx, pcv);
    if (m <= 5) {
      EXPECT_NEAR(pcv[0], pc_velocity, 1e-12) << "degree " << m;
    } else {
      EXPECT_GT(std::abs(pcv[0] - pc_velocity), 1e-6) << "degree " << m;
    }
    if (m == 5) {
      EXPECT_NEAR(pc_velocity, -121.0 / 360.0 * std::pow(dt, 5) * 120.0, 1e-12);
    }
  }
}

}  // namespace
}  // namespace hsri3d::test
