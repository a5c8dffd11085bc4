#pragma once
// The study's HTML report (docs/studies.md "Report"): one self-contained page of the run
// report's front end (web/): the sortable table of runs, each response against each parameter,
// histograms, correlations, standardized rank regression coefficients (tornado chart), Sobol
// indices for a Saltelli design, and links to chosen runs' own reports, written beside it.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hsri3d/study/database.h"

namespace hsri3d::study {

struct StudyReportOptions {
  std::string bundle_path;  // empty: report::default_bundle_path()
  // Runs whose own report is written into <page stem>.runs/run-N.html and linked; empty: the
  // runs with the lowest and the highest value of each response.
  std::vector<std::int64_t> run_reports;
  std::string generator = "hsri3d";
};

// The data the front end draws (also for tests).
nlohmann::json study_report_data(const Database& db, const std::vector<std::int64_t>& linked,
                                 const std::string& runs_folder);

// The runs of the default links: lowest and highest of each response, in run order.
std::vector<std::int64_t> extreme_runs(const Database& db);

// Writes the page (to a temporary name, then renamed) and the linked runs' reports (each run
// made again from the database's study and its base, which must be unchanged). Runs asked for
// by number that cannot be made are an error (StudyError); the default runs are then left out
// and `note` says why.
struct StudyReportWritten {
  std::vector<std::int64_t> run_reports;  // the runs whose reports were written
  std::string note;                       // why the default run reports were not
};
StudyReportWritten write_study_report(const Database& db, const std::string& path,
                                      const StudyReportOptions& options);

}  // namespace hsri3d::study
