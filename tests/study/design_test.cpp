// Designs of experiments against known values: the first points of the Sobol sequence for Joe
// and Kuo's direction numbers, the stratification of the Sobol sequence and of the Latin
// hypercube, the normal quantile, the distributions, the grid and the Saltelli sample.
#include "hsri3d/study/design.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

using namespace hsri3d::study;

TEST(Sobol, FirstPointsOfJoeKuoDirectionNumbers) {
  // Unscrambled, Gray-code order (as SciPy's Sobol without scrambling): computed by hand from
  // dimension 1 (m = 1, 1, ...), 2 (s = 1, m = 1) and 3 (s = 2, a = 1, m = 1, 3).
  const double expected[6][3] = {{0, 0, 0},          {0.5, 0.5, 0.5},       {0.75, 0.25, 0.25},
                                 {0.25, 0.75, 0.75}, {0.375, 0.375, 0.625}, {0.875, 0.875, 0.125}};
  const SobolSequence s(3);
  for (int i = 0; i < 6; ++i) {
    const auto p = s.point(static_cast<std::uint64_t>(i));
    for (int d = 0; d < 3; ++d) EXPECT_EQ(p[d], expected[i][d]) << "point " << i << " dim " << d;
  }
}

TEST(Sobol, EveryDimensionPutsOnePointInEachDyadicInterval) {
  // The first 2^m points of each one-dimensional projection fill the 2^m intervals
  // [i/2^m, (i+1)/2^m) once each: true only when every initial direction number m_k is odd and
  // below 2^k, which checks the table's transcription.
  const SobolSequence s(SobolSequence::kMaxDimensions);
  constexpr int kPoints = 1 << 10;
  std::vector<std::vector<int>> count(SobolSequence::kMaxDimensions, std::vector<int>(kPoints));
  for (int i = 0; i < kPoints; ++i) {
    const auto p = s.point(static_cast<std::uint64_t>(i));
    for (int d = 0; d < SobolSequence::kMaxDimensions; ++d)
      ++count[d][static_cast<int>(p[d] * kPoints)];
  }
  for (int d = 0; d < SobolSequence::kMaxDimensions; ++d)
    EXPECT_EQ(*std::max_element(count[d].begin(), count[d].end()), 1) << "dimension " << d + 1;
}

TEST(Sobol, TwoDimensionalNetOfTheFirstTwoDimensions) {
  // Dimensions 1 and 2 form a (0, m, 2)-net: 2^m points, one in each of the 2^m boxes of
  // 2^a by 2^(m-a) for every a.
  const SobolSequence s(2);
  constexpr int m = 8, n = 1 << m;
  for (int a = 0; a <= m; ++a) {
    std::set<std::pair<int, int>> boxes;
    for (int i = 0; i < n; ++i) {
      const auto p = s.point(static_cast<std::uint64_t>(i));
      boxes.insert({static_cast<int>(p[0] * (1 << a)), static_cast<int>(p[1] * (1 << (m - a)))});
    }
    EXPECT_EQ(static_cast<int>(boxes.size()), n) << "boxes of 2^" << a << " by 2^" << m - a;
  }
}

TEST(Sobol, TooManyDimensionsIsAnError) {
  EXPECT_THROW(SobolSequence(SobolSequence::kMaxDimensions + 1), StudyError);
  EXPECT_THROW(SobolSequence(0), StudyError);
}

TEST(Normal, QuantileKnownValues) {
  EXPECT_EQ(normal_quantile(0.5), 0.0);
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-14);
  EXPECT_NEAR(normal_quantile(0.025), -1.959963984540054, 1e-14);
  EXPECT_NEAR(normal_quantile(0.8413447460685429), 1.0, 1e-13);
  EXPECT_NEAR(normal_quantile(1e-10), -6.361340902404056, 1e-12);
  EXPECT_NEAR(normal_quantile(1 - 1e-10), 6.361340902404056, 1e-7);  // 1 - 1e-10 is inexact
  for (double p = 0.001; p < 1.0; p += 0.0137)
    EXPECT_NEAR(normal_cdf(normal_quantile(p)), p, 4e-16 + 1e-14 * p) << p;
}

TEST(Distributions, QuantilesOfEachKind) {
  const Distribution u{Distribution::Kind::Uniform, 10, 30, 0, 0};
  EXPECT_DOUBLE_EQ(u.quantile(0.25), 15.0);
  const Distribution n{Distribution::Kind::Normal, 100, 5, 0, 0};
  EXPECT_NEAR(n.quantile(0.975), 100 + 5 * 1.959963984540054, 1e-12);
  const Distribution ln{Distribution::Kind::Lognormal, std::log(2.0), 0.5, 0, 0};
  EXPECT_NEAR(ln.quantile(0.5), 2.0, 1e-15);  // the median is e^mu
  EXPECT_NEAR(ln.quantile(0.975), 2.0 * std::exp(0.5 * 1.959963984540054), 1e-12);
  // Truncated to [mean, +2 sd]: u = 0 gives the lower bound, u = 1 the upper one, and the
  // median is where Phi is halfway between Phi(0) = 0.5 and Phi(2).
  const Distribution t{Distribution::Kind::TruncatedNormal, 0, 1, 0, 2};
  EXPECT_NEAR(t.quantile(1e-17), 0.0, 1e-12);
  EXPECT_NEAR(t.quantile(1.0), 2.0, 1e-12);
  EXPECT_NEAR(t.quantile(0.5), normal_quantile(0.5 * (0.5 + normal_cdf(2.0))), 1e-14);
}

TEST(Normal, QuantileFiniteDownToTheLeastDouble) {
  // Deep in the tail (references by bisection on erfc).
  EXPECT_NEAR(normal_quantile(1e-300), -37.04709629936121, 1e-12);
  EXPECT_NEAR(normal_quantile(1e-310), -37.66306033194953, 1e-9);  // p is subnormal
  // At the least double the Halley step's exp(x^2 / 2) overflows while Phi(x) - p does not
  // vanish: the step was NaN; Acklam's value is kept.
  const double x = normal_quantile(4.9e-324);
  EXPECT_TRUE(std::isfinite(x));
  EXPECT_LT(x, -37.66);
  EXPECT_GT(x, -39.0);
}

TEST(Distributions, TruncatedNormalFarInATail) {
  // Bounds both above the mean, 9 and 10 sd: Phi of both rounds to 1, and the old form gave
  // the upper bound for every u. Through the upper tail, the median is where Q is halfway
  // between Q(9) and Q(10).
  const Distribution t{Distribution::Kind::TruncatedNormal, 0, 1, 9, 10};
  const double median = t.quantile(0.5);
  const double q9 = normal_cdf(-9.0), q10 = normal_cdf(-10.0);
  EXPECT_NEAR(normal_cdf(-median) / (0.5 * (q9 + q10)), 1.0, 1e-12);
  EXPECT_GT(median, 9.0);
  EXPECT_LT(median, 9.2);  // the density falls as exp(-9 z): the median is about ln 2 / 9 above
  EXPECT_NEAR(t.quantile(1e-12), 9.0, 1e-9);
  EXPECT_NEAR(t.quantile(1.0 - 1e-12), 10.0, 1e-6);
  // Its mirror image below the mean (Phi keeps its digits there).
  const Distribution m{Distribution::Kind::TruncatedNormal, 0, 1, -10, -9};
  EXPECT_NEAR(m.quantile(0.5), -median, 1e-12);
  // Beyond 38.5 sd Phi is 0 at both bounds: the exponential of rate 40 from the nearer bound,
  // ln 2 / 40 above it at the median (the exact median is within 1 / 40^3 of it), and mirrored.
  const Distribution far{Distribution::Kind::TruncatedNormal, 100, 2, 180, 182};
  EXPECT_NEAR(far.quantile(0.5), 180 + 2 * std::log(2.0) / 40, 2 * 1.0 / (40.0 * 40 * 40));
  EXPECT_NEAR(far.quantile(1e-12), 180.0, 1e-9);
  EXPECT_LE(far.quantile(kGreatestDraw), 182.0);
  const Distribution below{Distribution::Kind::TruncatedNormal, 100, 2, 18, 20};
  EXPECT_NEAR(below.quantile(0.5), 20 - 2 * std::log(2.0) / 40, 2 * 1.0 / (40.0 * 40 * 40));
  // Bounds closer than Phi's digits: uniform between them.
  const Distribution narrow{Distribution::Kind::TruncatedNormal, 0, 1, 1.0, 1.0 + 1e-15};
  EXPECT_NEAR(narrow.quantile(0.25), 1.0 + 0.25e-15, 2e-16);
}

TEST(RandomNumbers, ReproducibleAndInTheOpenInterval) {
  Random a(42), b(42), c(43);
  double sum = 0;
  for (int i = 0; i < 10000; ++i) {
    const double x = a.uniform();
    EXPECT_EQ(x, b.uniform());
    EXPECT_GT(x, 0.0);
    EXPECT_LT(x, 1.0);
    sum += x;
  }
  EXPECT_NEAR(sum / 10000, 0.5, 0.01);  // 4.3 standard errors of the mean
  EXPECT_NE(Random(42).uniform(), c.uniform());
  // mt19937_64's 10000th output for the default seed is fixed by the C++ standard: our values
  // come from the raw output only.
  std::mt19937_64 e;
  e.discard(9999);
  EXPECT_EQ(e(), 9981545732273789042ull);
}

TEST(LatinHypercube, ExactlyOnePointPerStratum) {
  Random rng(2026);
  const auto u = latin_hypercube(50, 4, rng);
  ASSERT_EQ(u.size(), 50u);
  for (int d = 0; d < 4; ++d) {
    std::vector<int> count(50);
    for (const auto& p : u) ++count[static_cast<int>(p[d] * 50)];
    for (int i = 0; i < 50; ++i) EXPECT_EQ(count[i], 1) << "dimension " << d << " stratum " << i;
  }
}

namespace {

Study two_parameter_study(Design::Kind kind, std::int64_t runs) {
  Study s;
  Parameter a, b;
  a.name = "a";
  a.distribution = Distribution{Distribution::Kind::Uniform, 0, 10, 0, 0};
  a.levels = {1, 2, 3};
  b.name = "b";
  b.distribution = Distribution{Distribution::Kind::Normal, 5, 1, 0, 0};
  b.levels = {10, 20};
  s.parameters = {a, b};
  s.design.kind = kind;
  s.design.runs = runs;
  s.design.seed = 11;
  return s;
}

}  // namespace

TEST(Plan, FullGridFirstParameterSlowest) {
  const auto runs = plan_runs(two_parameter_study(Design::Kind::Grid, 0));
  ASSERT_EQ(runs.size(), 6u);
  const double expected[6][2] = {{1, 10}, {1, 20}, {2, 10}, {2, 20}, {3, 10}, {3, 20}};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(runs[i].number, i + 1);
    EXPECT_EQ(runs[i].values[0], expected[i][0]);
    EXPECT_EQ(runs[i].values[1], expected[i][1]);
  }
}

TEST(Plan, SameSeedSameRunsOtherSeedOtherRuns) {
  for (auto kind : {Design::Kind::MonteCarlo, Design::Kind::LatinHypercube}) {
    Study s = two_parameter_study(kind, 20);
    const auto x = plan_runs(s), y = plan_runs(s);
    s.design.seed = 12;
    const auto z = plan_runs(s);
    for (std::size_t i = 0; i < x.size(); ++i) {
      EXPECT_EQ(x[i].values, y[i].values);
      EXPECT_NE(x[i].values, z[i].values);
    }
  }
}

TEST(Plan, SobolDesignSkipsTheOrigin) {
  const auto runs = plan_runs(two_parameter_study(Design::Kind::Sobol, 3));
  // Points 1, 2, 3 of the sequence: (1/2, 1/2), (3/4, 1/4), (1/4, 3/4).
  EXPECT_DOUBLE_EQ(runs[0].values[0], 5.0);
  EXPECT_DOUBLE_EQ(runs[0].values[1], 5.0);
  EXPECT_DOUBLE_EQ(runs[1].values[0], 7.5);
  EXPECT_NEAR(runs[1].values[1], 5.0 - 0.6744897501960817, 1e-14);
  EXPECT_DOUBLE_EQ(runs[2].values[0], 2.5);
}

TEST(Plan, SaltelliSampleHasABAndTheMixedMatrices) {
  const auto runs = plan_runs(two_parameter_study(Design::Kind::Saltelli, 4));
  ASSERT_EQ(runs.size(), 4u * (2 + 2));
  for (int j = 0; j < 4; ++j) {
    const auto& a = runs[4 * j];
    const auto& b = runs[4 * j + 1];
    const auto& ab1 = runs[4 * j + 2];
    const auto& ab2 = runs[4 * j + 3];
    EXPECT_EQ(a.design_role, "A");
    EXPECT_EQ(b.design_role, "B");
    EXPECT_EQ(ab1.design_role, "AB1");
    EXPECT_EQ(ab2.design_role, "AB2");
    for (const auto* r : {&a, &b, &ab1, &ab2}) EXPECT_EQ(r->design_row, j + 1);
    EXPECT_EQ(ab1.values[0], b.values[0]);
    EXPECT_EQ(ab1.values[1], a.values[1]);
    EXPECT_EQ(ab2.values[0], a.values[0]);
    EXPECT_EQ(ab2.values[1], b.values[1]);
  }
}

TEST(Plan, DesignsWithoutRunsOrDistributionsAreErrors) {
  Study s = two_parameter_study(Design::Kind::Cases, 0);
  EXPECT_THROW(plan_runs(s), StudyError);
  s = two_parameter_study(Design::Kind::MonteCarlo, 5);
  s.parameters[1].distribution.reset();
  EXPECT_THROW(plan_runs(s), StudyError);
  s = two_parameter_study(Design::Kind::Grid, 0);
  s.parameters[0].levels.clear();
  EXPECT_THROW(plan_runs(s), StudyError);
}

TEST(Plan, AValueNotFiniteIsAnErrorNamingTheParameter) {
  // A Study built in code, not read (the reader refuses these ends already): e^1000 overflows.
  Study s = two_parameter_study(Design::Kind::MonteCarlo, 3);
  s.parameters[1].name = "stiffness";
  s.parameters[1].distribution = Distribution{Distribution::Kind::Lognormal, 1000, 1, 0, 0};
  try {
    plan_runs(s);
    ADD_FAILURE() << "planned";
  } catch (const StudyError& e) {
    EXPECT_NE(std::string(e.what()).find("stiffness's distribution gives inf at the probability"),
              std::string::npos)
        << e.what();
  }
}

TEST(Shards, SlicesCoverEveryRunOnce) {
  const auto runs = plan_runs(two_parameter_study(Design::Kind::MonteCarlo, 23));
  std::vector<std::int64_t> seen;
  for (int k = 1; k <= 5; ++k)
    for (const auto& r : shard_runs(runs, Shard{k, 5})) seen.push_back(r.number);
  ASSERT_EQ(seen.size(), 23u);
  for (std::size_t i = 0; i < seen.size(); ++i)
    EXPECT_EQ(seen[i], static_cast<std::int64_t>(i) + 1);
}
