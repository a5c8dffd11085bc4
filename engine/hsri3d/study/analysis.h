#pragma once
// What a study's runs say (docs/studies.md "Report"): correlations of each response with each
// parameter, standardized rank regression coefficients (SRRC, the tornado chart) and, for a
// Saltelli design, first-order and total Sobol indices.

#include <optional>
#include <string>
#include <vector>

namespace hsri3d::study {

// Ranks 1..n, ties given their mean rank.
std::vector<double> ranks(const std::vector<double>& x);
// Pearson's correlation; NaN when either has no variance or fewer than 2 values.
double pearson(const std::vector<double>& x, const std::vector<double>& y);
double spearman(const std::vector<double>& x, const std::vector<double>& y);

// Least squares of the ranks of y on the ranks of the columns of x (x[i][j]: run i, parameter
// j), all standardized: the coefficients are the SRRC; r2 says how much of the ranks' variance
// the linear model explains (SRRC mean little when it is small).
struct RankRegression {
  std::vector<double> srrc;
  double r2 = 0.0;
};
RankRegression rank_regression(const std::vector<std::vector<double>>& x,
                               const std::vector<double>& y);

// Sobol indices from a Saltelli sample (Saltelli et al. 2010): f(A), f(B) and f(AB_i) for each
// base point. First order S_i = mean(f(B) (f(AB_i) - f(A))) / V (their eq. (b)), total
// ST_i = mean((f(A) - f(AB_i))^2) / (2 V) (Jansen), V the variance of f(A) and f(B) together.
struct SobolIndices {
  std::vector<double> first, total;
  std::size_t base_points = 0;  // used (those with every value)
};
SobolIndices sobol_indices(const std::vector<double>& fa, const std::vector<double>& fb,
                           const std::vector<std::vector<double>>& fab);

}  // namespace hsri3d::study
