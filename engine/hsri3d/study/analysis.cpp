// Correlation, rank regression and Sobol indices of a study's runs (analysis.h).

#include "hsri3d/study/analysis.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace hsri3d::study {

std::vector<double> ranks(const std::vector<double>& x) {
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> r(x.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && x[order[j + 1]] == x[order[i]]) ++j;
    const double mean = 0.5 * static_cast<double>(i + j) + 1.0;
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = mean;
    i = j + 1;
  }
  return r;
}

double pearson(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 2) return std::numeric_limits<double>::quiet_NaN();
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) mx += x[i], my += y[i];
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (sxx <= 0 || syy <= 0) return std::numeric_limits<double>::quiet_NaN();
  return sxy / std::sqrt(sxx * syy);
}

double spearman(const std::vector<double>& x, const std::vector<double>& y) {
  return pearson(ranks(x), ranks(y));
}

namespace {

std::vector<double> standardized(const std::vector<double>& v) {
  const double n = static_cast<double>(v.size());
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / n;
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  const double sd = std::sqrt(ss / n);
  std::vector<double> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = sd > 0 ? (v[i] - mean) / sd : 0.0;
  return out;
}

}  // namespace

RankRegression rank_regression(const std::vector<std::vector<double>>& x,
                               const std::vector<double>& y) {
  RankRegression out;
  const std::size_t n = y.size();
  const std::size_t k = x.empty() ? 0 : x.front().size();
  out.srrc.assign(k, std::numeric_limits<double>::quiet_NaN());
  out.r2 = std::numeric_limits<double>::quiet_NaN();
  if (n < k + 2 || k == 0) return out;
  Eigen::MatrixXd a(n, k);
  for (std::size_t j = 0; j < k; ++j) {
    std::vector<double> col(n);
    for (std::size_t i = 0; i < n; ++i) col[i] = x[i][j];
    const std::vector<double> z = standardized(ranks(col));
    for (std::size_t i = 0; i < n; ++i)
      a(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = z[i];
  }
  const std::vector<double> yz = standardized(ranks(y));
  const Eigen::VectorXd b =
      Eigen::Map<const Eigen::VectorXd>(yz.data(), static_cast<Eigen::Index>(n));
  if (b.squaredNorm() == 0) return out;
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < static_cast<Eigen::Index>(k)) return out;  // a parameter constant or collinear
  const Eigen::VectorXd beta = qr.solve(b);
  for (std::size_t j = 0; j < k; ++j) out.srrc[j] = beta(static_cast<Eigen::Index>(j));
  out.r2 = 1.0 - (a * beta - b).squaredNorm() / b.squaredNorm();
  return out;
}

SobolIndices sobol_indices(const std::vector<double>& fa, const std::vector<double>& fb,
                           const std::vector<std::vector<double>>& fab) {
  SobolIndices out;
  const std::size_t k = fab.size();
  const std::size_t n = fa.size();
  out.first.assign(k, std::numeric_limits<double>::quiet_NaN());
  out.total = out.first;
  out.base_points = n;
  if (n < 2) return out;
  double mean = 0;
  for (std::size_t j = 0; j < n; ++j) mean += fa[j] + fb[j];
  mean /= static_cast<double>(2 * n);
  double var = 0;
  for (std::size_t j = 0; j < n; ++j)
    var += (fa[j] - mean) * (fa[j] - mean) + (fb[j] - mean) * (fb[j] - mean);
  var /= static_cast<double>(2 * n - 1);
  if (!(var > 0)) return out;
  for (std::size_t i = 0; i < k; ++i) {
    double s = 0, t = 0;
    for (std::size_t j = 0; j < n; ++j) {
      s += fb[j] * (fab[i][j] - fa[j]);
      t += (fa[j] - fab[i][j]) * (fa[j] - fab[i][j]);
    }
    out.first[i] = s / static_cast<double>(n) / var;
    out.total[i] = t / (2.0 * static_cast<double>(n)) / var;
  }
  return out;
}

}  // namespace hsri3d::study
