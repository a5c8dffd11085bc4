// The study's HTML report (study_report.h).

#include "hsri3d/study/study_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "hsri3d/injury/injury.h"
#include "hsri3d/report/report.h"
#include "hsri3d/simulation/simulate.h"
#include "hsri3d/study/analysis.h"
#include "hsri3d/study/runner.h"
#include "hsri3d/study/study_file.h"

namespace hsri3d::study {

namespace {

using json = nlohmann::json;

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json columns(const std::vector<StudyInfo::Column>& cs) {
  json out = json::array();
  for (const auto& c : cs)
    out.push_back({{"name", c.name}, {"unit", c.unit}, {"definition", c.definition}});
  return out;
}

// Sobol indices of each response from the runs of a Saltelli design; base points with a missing
// value are left out.
json sobol_data(const StudyInfo& info, const std::vector<RunRow>& rows) {
  const std::size_t k = info.parameters.size();
  json out = json::array();
  for (std::size_t r = 0; r < info.responses.size(); ++r) {
    std::map<std::int64_t, std::map<std::string, double>> points;
    std::map<std::int64_t, bool> bad;
    for (const RunRow& row : rows) {
      if (!row.recorded || !row.responses[r]) {
        bad[row.design_row] = true;
        continue;
      }
      points[row.design_row][row.design_role] = *row.responses[r];
    }
    std::vector<double> fa, fb;
    std::vector<std::vector<double>> fab(k);
    for (const auto& [j, p] : points) {
      if (bad[j] || p.size() != k + 2) continue;
      fa.push_back(p.at("A"));
      fb.push_back(p.at("B"));
      for (std::size_t i = 0; i < k; ++i) fab[i].push_back(p.at("AB" + std::to_string(i + 1)));
    }
    const SobolIndices s = sobol_indices(fa, fb, fab);
    json first = json::array(), total = json::array();
    for (std::size_t i = 0; i < k; ++i) {
      first.push_back(number_or_null(s.first[i]));
      total.push_back(number_or_null(s.total[i]));
    }
    out.push_back({{"response", info.responses[r].name},
                   {"first", first},
                   {"total", total},
                   {"base_points", s.base_points}});
  }
  return out;
}

}  // namespace

std::vector<std::int64_t> extreme_runs(const Database& db) {
  std::set<std::int64_t> out;
  const auto rows = db.rows();
  const std::size_t nr = rows.empty() ? 0 : rows.front().responses.size();
  for (std::size_t r = 0; r < nr; ++r) {
    const RunRow* lo = nullptr;
    const RunRow* hi = nullptr;
    for (const RunRow& row : rows) {
      if (!row.responses[r]) continue;
      if (!lo || *row.responses[r] < *lo->responses[r]) lo = &row;
      if (!hi || *row.responses[r] > *hi->responses[r]) hi = &row;
    }
    if (lo) out.insert(lo->run);
    if (hi) out.insert(hi->run);
  }
  return {out.begin(), out.end()};
}

json study_report_data(const Database& db, const std::vector<std::int64_t>& linked,
                       const std::string& runs_folder) {
  const StudyInfo info = db.info();
  const auto rows = db.rows();
  const std::set<std::int64_t> links(linked.begin(), linked.end());
  json data = {{"kind", "study"},
               {"title", info.name},
               {"design", info.design},
               {"runs_total", info.runs_total},
               {"study_file", info.study_file},
               {"base_file", info.base_file},
               {"generator", info.generator},
               {"parameters", columns(info.parameters)},
               {"responses", columns(info.responses)}};
  json runs = json::array();
  for (const RunRow& row : rows) {
    json values = json::array(), responses = json::array();
    for (double v : row.values) values.push_back(v);
    for (const auto& v : row.responses) responses.push_back(v ? json(*v) : json(nullptr));
    runs.push_back(
        {{"run", row.run},
         {"status", row.recorded ? row.status : "pending"},
         {"message", row.message},
         {"values", values},
         {"responses", responses},
         {"report", links.count(row.run) ? json(fmt::format("{}/run-{}.html", runs_folder, row.run))
                                         : json(nullptr)}});
  }
  data["runs"] = runs;
  // Correlations and rank regression over the runs with every response.
  const std::size_t k = info.parameters.size();
  json pearson_m = json::array(), spearman_m = json::array(), srrc = json::array();
  for (std::size_t r = 0; r < info.responses.size(); ++r) {
    std::vector<std::vector<double>> x;
    std::vector<double> y;
    for (const RunRow& row : rows)
      if (row.responses[r]) {
        x.push_back(row.values);
        y.push_back(*row.responses[r]);
      }
    json pr = json::array(), sr = json::array();
    for (std::size_t j = 0; j < k; ++j) {
      std::vector<double> col;
      for (const auto& xi : x) col.push_back(xi[j]);
      pr.push_back(number_or_null(pearson(col, y)));
      sr.push_back(number_or_null(spearman(col, y)));
    }
    pearson_m.push_back(pr);
    spearman_m.push_back(sr);
    const RankRegression reg = rank_regression(x, y);
    json coef = json::array();
    for (double c : reg.srrc) coef.push_back(number_or_null(c));
    srrc.push_back({{"response", info.responses[r].name},
                    {"srrc", coef},
                    {"r2", number_or_null(reg.r2)},
                    {"runs", y.size()}});
  }
  data["pearson"] = pearson_m;
  data["spearman"] = spearman_m;
  data["srrc"] = srrc;
  data["sobol"] = info.design == "saltelli" ? sobol_data(info, rows) : json(nullptr);
  return data;
}

namespace {

// Writes the reports of `runs`, each made again from the study and base the database holds.
std::vector<std::int64_t> write_run_reports(const Database& db,
                                            const std::vector<std::int64_t>& runs,
                                            const std::filesystem::path& folder,
                                            const StudyReportOptions& options) {
  if (runs.empty()) return {};
  const StudyInfo info = db.info();
  Study study = read_study_text(info.study_text, info.study_file);
  study.base_path = info.base_file;
  const PreparedStudy prepared = prepare_study(study);
  if (study_fingerprint(prepared.study) != info.fingerprint)
    throw StudyError(info.base_file +
                     ": the base has changed since the study ran; its runs' "
                     "reports cannot be made again");
  std::map<std::int64_t, std::vector<double>> values;
  for (const RunRow& row : db.rows()) values[row.run] = row.values;
  std::filesystem::create_directories(folder);
  report::ReportOptions ro;
  ro.bundle_path = options.bundle_path;
  ro.generator = options.generator;
  std::vector<std::int64_t> written;
  for (std::int64_t n : runs) {
    const auto it = values.find(n);
    if (it == values.end()) throw StudyError(fmt::format("the database has no run {}", n));
    Model model = prepared.base->model_for(it->second);
    model.title = fmt::format("{} run {}", info.name, n);
    const RunResult run = simulate(model);
    json injury;
    try {
      injury = injury_to_json(evaluate_injury(run));
    } catch (const std::exception&) {
      injury = nullptr;
    }
    const std::string path = (folder / fmt::format("run-{}.html", n)).string();
    report::write_report(path + ".partial", run, injury, ro);
    std::filesystem::rename(path + ".partial", path);
    written.push_back(n);
  }
  return written;
}

std::string body_html(const json& data) {
  std::string h = "<h1>Study " + report::html_escape(data.value("title", "")) + "</h1>\n";
  h += fmt::format(
      "<p>Design {}, {} runs of {}; study file {}. Drawn from its results database by the run "
      "report's front end.</p>\n",
      report::html_escape(data.value("design", "")), data.at("runs").size(),
      report::html_escape(data.value("base_file", "")),
      report::html_escape(data.value("study_file", "")));
  h += "<h2 id=\"runs\">Runs</h2>\n<p>Click a heading to sort. A run's report opens from its "
       "link.</p>\n<div id=\"run-table\"></div>\n";
  h += "<h2 id=\"scatter\">Responses against parameters</h2>\n<div id=\"scatters\"></div>\n";
  h += "<h2 id=\"histograms\">Histograms</h2>\n<div id=\"histogram-charts\"></div>\n";
  h += "<h2 id=\"correlation\">Correlation</h2>\n<p>Pearson (linear) and Spearman (rank) "
       "correlation of each response with each parameter, over the runs with a value.</p>\n"
       "<div id=\"correlation-table\"></div>\n";
  h += "<h2 id=\"srrc\">Standardized rank regression coefficients</h2>\n<p>The ranks of each "
       "response regressed on the ranks of the parameters, all standardized: a coefficient says "
       "how much and which way a parameter moves the response; R<sup>2</sup> how much of it the "
       "linear rank model explains.</p>\n<div id=\"tornado\"></div>\n";
  if (!data.at("sobol").is_null())
    h += "<h2 id=\"sobol\">Sobol indices</h2>\n<p>First-order (S) and total (ST) indices from "
         "the Saltelli sample (Saltelli 2010, Jansen).</p>\n<div id=\"sobol-table\"></div>\n";
  h += "<footer>Written by " + report::html_escape(data.value("generator", "hsri3d")) +
       ".</footer>\n";
  return h;
}

}  // namespace

StudyReportWritten write_study_report(const Database& db, const std::string& path,
                                      const StudyReportOptions& options) {
  std::string bundle;
  try {
    bundle = report::load_web_bundle(options.bundle_path);
  } catch (const report::ReportError& e) {
    throw StudyError(e.what());
  }
  const std::filesystem::path page(path);
  const std::string folder_name = page.stem().string() + ".runs";
  const std::vector<std::int64_t> wanted =
      options.run_reports.empty() ? extreme_runs(db) : options.run_reports;
  StudyReportWritten out;
  try {
    out.run_reports = write_run_reports(db, wanted, page.parent_path() / folder_name, options);
  } catch (const StudyError& e) {
    if (!options.run_reports.empty()) throw;
    out.note = std::string("no run reports: ") + e.what();
  }
  const json data = study_report_data(db, out.run_reports, folder_name);
  const std::string html =
      report::html_page("Study " + data.value("title", ""), body_html(data), data, bundle);
  const std::string temp = path + ".partial";
  {
    std::ofstream out(temp, std::ios::binary);
    out << html;
    if (!out.flush()) throw StudyError(path + ": cannot write");
  }
  std::filesystem::rename(temp, path);
  return out;
}

}  // namespace hsri3d::study
