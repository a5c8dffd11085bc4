// Sensitivity measures against known values: the Sobol indices of the Ishigami function in
// closed form, exact rank regressions, ranks with ties, correlations.
#include "hsri3d/study/analysis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hsri3d/study/design.h"

using namespace hsri3d::study;

TEST(SobolIndices, IshigamiFunctionInClosedForm) {
  // Ishigami and Homma (1990): f = sin x1 + a sin^2 x2 + b x3^4 sin x1, x_i ~ U(-pi, pi),
  // a = 7, b = 0.1. Variances: V1 = (1 + b pi^4 / 5)^2 / 2, V2 = a^2 / 8, V3 = 0,
  // V13 = b^2 pi^8 (1/18 - 1/50) = 8 b^2 pi^8 / 225, V = V1 + V2 + V13.
  const double pi = std::numbers::pi, a = 7, b = 0.1;
  const double v1 = 0.5 * std::pow(1 + b * std::pow(pi, 4) / 5, 2), v2 = a * a / 8;
  const double v13 = 8 * b * b * std::pow(pi, 8) / 225, v = v1 + v2 + v13;
  Study s;
  for (const char* name : {"x1", "x2", "x3"}) {
    Parameter p;
    p.name = name;
    p.distribution = Distribution{Distribution::Kind::Uniform, -pi, pi, 0, 0};
    s.parameters.push_back(p);
  }
  s.design.kind = Design::Kind::Saltelli;
  s.design.runs = 1 << 13;
  const auto runs = plan_runs(s);
  auto f = [&](const std::vector<double>& x) {
    return std::sin(x[0]) + a * std::pow(std::sin(x[1]), 2) +
           b * std::pow(x[2], 4) * std::sin(x[0]);
  };
  std::vector<double> fa, fb;
  std::vector<std::vector<double>> fab(3);
  for (std::size_t r = 0; r < runs.size(); r += 5) {
    fa.push_back(f(runs[r].values));
    fb.push_back(f(runs[r + 1].values));
    for (int i = 0; i < 3; ++i) fab[i].push_back(f(runs[r + 2 + i].values));
  }
  const SobolIndices si = sobol_indices(fa, fb, fab);
  // 8192 base points of the Sobol sequence: within 0.01 of the closed form.
  EXPECT_NEAR(si.first[0], v1 / v, 0.01);  // 0.3139
  EXPECT_NEAR(si.first[1], v2 / v, 0.01);  // 0.4424
  EXPECT_NEAR(si.first[2], 0.0, 0.01);
  EXPECT_NEAR(si.total[0], (v1 + v13) / v, 0.01);  // 0.5576
  EXPECT_NEAR(si.total[1], v2 / v, 0.01);          // 0.4424
  EXPECT_NEAR(si.total[2], v13 / v, 0.01);         // 0.2437
  EXPECT_EQ(si.base_points, 8192u);
}

TEST(SobolIndices, AdditiveLinearFunction) {
  // f = 2 x1 + x2 on independent uniforms of equal variance: S = ST = (4/5, 1/5).
  Study s;
  for (const char* name : {"x1", "x2"}) {
    Parameter p;
    p.name = name;
    p.distribution = Distribution{Distribution::Kind::Uniform, 0, 1, 0, 0};
    s.parameters.push_back(p);
  }
  s.design.kind = Design::Kind::Saltelli;
  s.design.runs = 4096;
  const auto runs = plan_runs(s);
  std::vector<double> fa, fb;
  std::vector<std::vector<double>> fab(2);
  auto f = [](const std::vector<double>& x) { return 2 * x[0] + x[1]; };
  for (std::size_t r = 0; r < runs.size(); r += 4) {
    fa.push_back(f(runs[r].values));
    fb.push_back(f(runs[r + 1].values));
    for (int i = 0; i < 2; ++i) fab[i].push_back(f(runs[r + 2 + i].values));
  }
  const SobolIndices si = sobol_indices(fa, fb, fab);
  EXPECT_NEAR(si.first[0], 0.8, 0.005);
  EXPECT_NEAR(si.first[1], 0.2, 0.005);
  EXPECT_NEAR(si.total[0], 0.8, 0.005);
  EXPECT_NEAR(si.total[1], 0.2, 0.005);
}

TEST(Ranks, TiesShareTheirMeanRank) {
  EXPECT_EQ(ranks({3.0, 1.0, 4.0, 1.0, 5.0}), (std::vector<double>{3, 1.5, 4, 1.5, 5}));
}

TEST(Correlation, KnownValues) {
  EXPECT_NEAR(pearson({1, 2, 3, 4}, {2, 4, 6, 8}), 1.0, 1e-15);
  EXPECT_NEAR(pearson({1, 2, 3, 4}, {8, 6, 4, 2}), -1.0, 1e-15);
  // x = 1..5, y = (2, 1, 4, 3, 5): sxy = 8, sxx = syy = 10.
  EXPECT_NEAR(pearson({1, 2, 3, 4, 5}, {2, 1, 4, 3, 5}), 0.8, 1e-15);
  // A monotone but non-linear relation: Spearman 1, Pearson below.
  EXPECT_NEAR(spearman({1, 2, 3, 4, 5}, {1, 8, 27, 64, 125}), 1.0, 1e-15);
  EXPECT_LT(pearson({1, 2, 3, 4, 5}, {1, 8, 27, 64, 125}), 0.99);
  EXPECT_TRUE(std::isnan(pearson({1, 1, 1}, {1, 2, 3})));
}

TEST(RankRegression, CoefficientsOfUncorrelatedRankColumns) {
  // Two rank columns with zero correlation (sum of (r1 - 2.5)(r2 - 2.5) = 0): the regression
  // coefficients of the standardized ranks of y are y's rank correlations with each column.
  const std::vector<std::vector<double>> x = {{1, 2}, {2, 4}, {3, 1}, {4, 3}};
  // A response whose ranks are those of column 1: SRRC (1, 0), r2 = 1.
  const RankRegression one = rank_regression(x, {10, 20, 30, 40});
  EXPECT_NEAR(one.srrc[0], 1.0, 1e-12);
  EXPECT_NEAR(one.srrc[1], 0.0, 1e-12);
  EXPECT_NEAR(one.r2, 1.0, 1e-12);
  // y = 3 r1 + r2 = (5, 10, 10, 15), ranks (1, 2.5, 2.5, 4) with a tie.
  const RankRegression two = rank_regression(x, {5, 10, 10, 15});
  EXPECT_NEAR(two.srrc[0], pearson({1, 2, 3, 4}, {1, 2.5, 2.5, 4}), 1e-12);
  EXPECT_NEAR(two.srrc[1], pearson({2, 4, 1, 3}, {1, 2.5, 2.5, 4}), 1e-12);
  EXPECT_NEAR(two.r2, two.srrc[0] * two.srrc[0] + two.srrc[1] * two.srrc[1], 1e-12);
  // A constant parameter has no coefficient.
  EXPECT_TRUE(std::isnan(rank_regression({{1, 7}, {2, 7}, {3, 7}, {4, 7}}, {1, 2, 3, 4}).srrc[0]));
}
