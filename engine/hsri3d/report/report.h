#pragma once
// The self-contained HTML report of a run: the input summary, the time-history charts (zoom,
// values under the cursor), the injury tables, and an interactive 3D view of the motion (orbit
// camera, play, pause, scrub). One file: the front end (web/, bundled by esbuild to
// web/dist/report.bundle.js) and the data are embedded; nothing is fetched when it is viewed.

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "hsri3d/simulation/time_history.h"

namespace hsri3d::report {

class ReportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReportOptions {
  std::string bundle_path;           // empty: default_bundle_path()
  std::string reference_dir;         // when set: overlay the printed values of these CSVs
  double omega = 3.0;                // in, stick-figure cross-bar length (report 5.1)
  std::string generator = "hsri3d";  // e.g. "hsri3d 0.1.0", written in the page footer
  // When set: ISO/TS 18571 ratings of the run against a test, with each pair's two curves
  // (correlation_to_json with curves, correlation/correlate.h): a ratings table and one chart per
  // pair, the test curve drawn as a reference.
  nlohmann::json correlation;
};

// The bundle's text; throws ReportError naming the command that builds it when it is missing.
std::string load_web_bundle(const std::string& path = {});
// Where the bundle is looked for, in order (docs/install.md): the HSRI3D_WEB_BUNDLE environment
// variable; the source tree's web/dist for a program of the build tree; <exe dir>/../share/hsri3d
// for an installed program; the configured install prefix for a user's own program.
std::vector<std::string> bundle_candidates();
// The first candidate that exists, else the first candidate.
std::string default_bundle_path();

// The data the front end draws: {"title", "charts": [...], "motion": {...}}.
nlohmann::json report_data(const RunResult& run, const ReportOptions& options);

// The whole page. `injury` is the caller's injury object (rendered as tables; null for none).
std::string report_html(const RunResult& run, const nlohmann::json& injury,
                        const ReportOptions& options);
void write_report(const std::string& path, const RunResult& run, const nlohmann::json& injury,
                  const ReportOptions& options);

// Text made safe inside HTML elements and attributes.
std::string html_escape(const std::string& s);

// A whole self-contained page of the report's front end: `body` (HTML), then `data` in
// <script id="hsri3d-data"> and the bundle inline; the front end draws what `data` holds (a
// run's report, or a study's when data["kind"] is "study"). Nothing is fetched at view time.
std::string html_page(const std::string& title, const std::string& body, const nlohmann::json& data,
                      const std::string& bundle);

}  // namespace hsri3d::report
