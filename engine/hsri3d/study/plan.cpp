// The runs of each design (design.h, docs/studies.md "Designs").

#include <fmt/format.h>

#include <cmath>

#include "hsri3d/study/design.h"

namespace hsri3d::study {

namespace {

// The most runs a design may have: every run is planned (its values held) before the first is
// made, so a design beyond this would exhaust the memory rather than the patience (ten million
// runs of the sample deck take about two days on one core).
constexpr std::int64_t kMostRuns = 10'000'000;

void need_distributions(const Study& s, const char* design) {
  for (const Parameter& p : s.parameters)
    if (!p.distribution)
      throw StudyError(p.where, std::string("a ") + design +
                                    " design draws every parameter: give range: [min, max] or a "
                                    "distribution");
}

PlannedRun run_of(std::int64_t number, std::vector<double> values) {
  PlannedRun r;
  r.number = number;
  r.design_row = number;
  r.values = std::move(values);
  return r;
}

// The parameters' values at the design's point u. The study reader refuses a distribution whose
// ends are not finite; a Study built in code (a test, a program on the library) comes here unread,
// so a value that is not finite is refused here too, naming the parameter.
std::vector<double> quantiles(const Study& s, const std::vector<double>& u) {
  std::vector<double> v(u.size());
  for (std::size_t j = 0; j < u.size(); ++j) {
    const Parameter& p = s.parameters[j];
    v[j] = p.distribution->quantile(u[j]);
    if (!std::isfinite(v[j]))
      throw StudyError(p.where, fmt::format("{}'s distribution gives {} at the probability {:g}: "
                                            "a value must be finite",
                                            p.name, v[j], u[j]));
  }
  return v;
}

}  // namespace

std::vector<PlannedRun> plan_runs(const Study& s) {
  const Design& d = s.design;
  const auto k = static_cast<int>(s.parameters.size());
  std::vector<PlannedRun> runs;
  // Saltelli: N base points give N (k + 2) runs.
  const std::int64_t sampled_runs = d.kind == Design::Kind::Saltelli ? d.runs * (k + 2) : d.runs;
  if (d.kind != Design::Kind::Grid && d.kind != Design::Kind::Cases && sampled_runs > kMostRuns)
    throw StudyError(d.where,
                     fmt::format("the design has {} runs, more than the {} a study may have",
                                 sampled_runs, kMostRuns));
  switch (d.kind) {
    case Design::Kind::Grid: {
      // Full factorial, the first parameter slowest (as nested loops in the file's order).
      std::int64_t total = 1;
      for (const Parameter& p : s.parameters) {
        if (p.levels.empty())
          throw StudyError(p.where, "a grid design needs the levels of every parameter");
        total *= static_cast<std::int64_t>(p.levels.size());
        if (total > kMostRuns)
          throw StudyError(d.where, fmt::format("the grid has more than {} runs", kMostRuns));
      }
      std::vector<std::size_t> at(static_cast<std::size_t>(k), 0);
      for (std::int64_t n = 1; n <= total; ++n) {
        std::vector<double> v;
        for (int j = 0; j < k; ++j) v.push_back(s.parameters[j].levels[at[j]]);
        runs.push_back(run_of(n, std::move(v)));
        for (int j = k - 1; j >= 0; --j) {
          if (++at[j] < s.parameters[j].levels.size()) break;
          at[j] = 0;
        }
      }
      break;
    }
    case Design::Kind::Cases:
      if (d.cases.empty()) throw StudyError(d.where, "a design with no runs");
      for (std::size_t i = 0; i < d.cases.size(); ++i)
        runs.push_back(run_of(static_cast<std::int64_t>(i) + 1, d.cases[i]));
      break;
    case Design::Kind::MonteCarlo: {
      need_distributions(s, "Monte Carlo");
      Random rng(d.seed);
      for (std::int64_t n = 1; n <= d.runs; ++n) {
        std::vector<double> u(static_cast<std::size_t>(k));
        for (double& x : u) x = rng.uniform();
        runs.push_back(run_of(n, quantiles(s, u)));
      }
      break;
    }
    case Design::Kind::LatinHypercube: {
      need_distributions(s, "Latin hypercube");
      Random rng(d.seed);
      const auto u = latin_hypercube(d.runs, k, rng);
      for (std::int64_t n = 1; n <= d.runs; ++n)
        runs.push_back(run_of(n, quantiles(s, u[static_cast<std::size_t>(n - 1)])));
      break;
    }
    case Design::Kind::Sobol: {
      need_distributions(s, "Sobol");
      if (k > SobolSequence::kMaxDimensions)
        throw StudyError(d.where, fmt::format("a Sobol design varies at most {} parameters",
                                              SobolSequence::kMaxDimensions));
      // Point 0, the origin, is left out: its 0 is no quantile of an unbounded distribution.
      SobolSequence seq(k);
      for (std::int64_t n = 1; n <= d.runs; ++n)
        runs.push_back(run_of(n, quantiles(s, seq.point(static_cast<std::uint64_t>(n)))));
      break;
    }
    case Design::Kind::Saltelli: {
      need_distributions(s, "Saltelli");
      if (2 * k > SobolSequence::kMaxDimensions)
        throw StudyError(d.where, fmt::format("a Saltelli design varies at most {} parameters",
                                              SobolSequence::kMaxDimensions / 2));
      // Saltelli (2010): matrices A and B from the first and last k coordinates of one Sobol
      // point in 2k dimensions; AB_i is A with its column i from B. Each base point gives the
      // runs A, B, AB_1 .. AB_k, in that order.
      // The first points of the sequence are left out, as many as the power of two at or
      // above N (Owen's advice, SALib's default): the first points' coordinates repeat one
      // another (point 1 is all 1/2, so A = B), which spoils small samples.
      SobolSequence seq(2 * k);
      std::uint64_t skip = 1;
      while (skip < static_cast<std::uint64_t>(d.runs)) skip <<= 1;
      std::int64_t n = 0;
      for (std::int64_t j = 1; j <= d.runs; ++j) {
        const std::vector<double> x = seq.point(skip + static_cast<std::uint64_t>(j) - 1);
        const std::vector<double> a(x.begin(), x.begin() + k), b(x.begin() + k, x.end());
        auto add = [&](const std::vector<double>& u, std::string role) {
          PlannedRun r = run_of(++n, quantiles(s, u));
          r.design_row = j;
          r.design_role = std::move(role);
          runs.push_back(std::move(r));
        };
        add(a, "A");
        add(b, "B");
        for (int i = 0; i < k; ++i) {
          std::vector<double> ab = a;
          ab[static_cast<std::size_t>(i)] = b[static_cast<std::size_t>(i)];
          add(ab, "AB" + std::to_string(i + 1));
        }
      }
      break;
    }
  }
  if (runs.empty()) throw StudyError(d.where, "a design with no runs");
  return runs;
}

}  // namespace hsri3d::study
