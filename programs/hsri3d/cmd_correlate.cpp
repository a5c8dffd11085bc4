// hsri3d correlate RUN TEST: our channels rated against a test's by ISO/TS 18571
// (docs/test-data.md). TEST: an ISO-MME data set (folder, .mme file or .zip) or a CSV file. The
// pairs come from --map, else from the ISO channel codes both sides carry. Exit 4 when a rating
// is below --min-rating.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <memory>

#include "command.h"
#include "hsri3d/correlation/correlate.h"
#include "hsri3d/injury/injury.h"
#include "hsri3d/output/results_csv.h"
#include "hsri3d/output/results_json.h"
#include "hsri3d/report/report.h"
#include "hsri3d/testdata/export_channels.h"
#include "run_input.h"
#include "test_comparison.h"

namespace hsri3d::cli {
namespace {

struct CorrelateArgs {
  std::string run, test, map, report, json, bundle;
  int deck_number = 1;
  double start = std::numeric_limits<double>::quiet_NaN();
  double end = std::numeric_limits<double>::quiet_NaN();
  double min_rating = -1.0;
  bool no_match_filter = false;
  bool summary = false;
  std::string position = "1";
};

void print_table(const correlation::Correlation& c) {
  std::cout << fmt::format("{:<18} {:<30} {:>8} {:>8} {:>8} {:>8} {:>8}  {}\n", "OURS", "TEST",
                           "CORRIDOR", "PHASE", "MAGN.", "SLOPE", "RATING", "GRADE");
  for (const auto& r : c.channels)
    std::cout << fmt::format("{:<18} {:<30} {:>8.3f} {:>8.3f} {:>8.3f} {:>8.3f} {:>8.3f}  {}\n",
                             r.ours_code, r.test_code.empty() ? r.test_name : r.test_code,
                             r.rating.corridor, r.rating.phase, r.rating.magnitude, r.rating.slope,
                             r.rating.rating, correlation::grade_name(r.rating.grade));
  std::cout << fmt::format(
      "{} channel(s); mean rating {:.3f} ({}), lowest {:.3f}\n", c.channels.size(), c.mean_rating,
      correlation::grade_name(correlation::grade_of(c.mean_rating)), c.min_rating);
}

void run(const CorrelateArgs& a) {
  if (!a.report.empty()) {
    try {
      report::load_web_bundle(a.bundle);
    } catch (const report::ReportError& e) {
      fail(e.what(), kExitBadInput);
    }
  }
  TestComparison tc;
  tc.test = a.test;
  tc.map = a.map;
  tc.position = a.position.empty() ? '1' : a.position[0];
  tc.options.t_start = a.start;
  tc.options.t_end = a.end;
  tc.options.match_filter = !a.no_match_filter;
  if (!a.map.empty() && !std::filesystem::is_regular_file(a.map))
    fail("--map " + a.map + ": no such file", kExitBadInput);
  const testdata::TestData test = read_test_or_fail(a.test);
  if (a.summary && std::filesystem::path(a.run).extension() != ".json")
    fail("--summary: RUN must be the run's JSON summary (run.json), where the ratings go",
         kExitBadInput);
  RunInput in = load_run_input(a.run, a.deck_number);
  if (!a.report.empty() && !in.run)
    fail("-o/--report: the HTML report needs RUN to be a deck (it shows the motion)",
         kExitBadInput);
  const correlation::Correlation result =
      rate_against_test(in.table, in.run ? &*in.run : nullptr, test, tc);
  const correlation::CorrelationOptions& co = tc.options;
  print_table(result);
  if (!a.json.empty())
    write_file_atomically(a.json, correlation_to_json(result, co).dump(2) + "\n");
  if (a.summary) {
    in.table.correlation = correlation_to_json(result, co);
    write_results_json(a.run, in.table);
  }
  if (!a.report.empty()) {
    report::ReportOptions ro;
    ro.bundle_path = a.bundle;
    ro.generator = std::string("hsri3d ") + HSRI3D_VERSION;
    ro.correlation = correlation_to_json(result, co, true);
    const nlohmann::json injury = injury_to_json(evaluate_injury(*in.run));
    try {
      report::write_report(a.report, *in.run, injury, ro);
    } catch (const report::ReportError& e) {
      fail(e.what(), kExitBadInput);
    }
    std::cout << a.report << ": report with " << result.channels.size() << " test overlays\n";
  }
  if (in.run) end_if_stopped(*in.run, a.run);
  if (a.min_rating >= 0.0 && result.min_rating < a.min_rating)
    fail(fmt::format("lowest rating {:.3f} is below --min-rating {:.3f}", result.min_rating,
                     a.min_rating),
         kExitBelowGate);
}

const RegisterCommand reg(
    "correlate", "Rate a run's channels against a test's by ISO/TS 18571 (ISO-MME or CSV)",
    [](CLI::App* sub) {
      auto args = std::make_shared<CorrelateArgs>();
      sub->add_option("run", args->run, "Results CSV/JSON, or a deck (which is then run)")
          ->required();
      sub->add_option("test", args->test, "ISO-MME data set (folder, .mme, .zip) or CSV file")
          ->required();
      sub->add_option("--map", args->map, "Mapping file: \"OUR CHANNEL = TEST CHANNEL\" per line");
      sub->add_option("-o,--report", args->report, "HTML report with the test curves overlaid");
      sub->add_option("--json", args->json, "Ratings as JSON");
      sub->add_flag("--summary", args->summary,
                    "Also put the ratings into RUN, the run's JSON summary (key \"correlation\")");
      sub->add_option("--deck-number", args->deck_number, "Which deck of the file (default 1)");
      sub->add_option("--start", args->start, "Start of the interval of evaluation, s");
      sub->add_option("--end", args->end, "End of the interval of evaluation, s");
      sub->add_option("--min-rating", args->min_rating,
                      "Exit 4 when any channel's rating is below this (0-1)")
          ->check(CLI::Range(0.0, 1.0));
      sub->add_flag("--no-match-filter", args->no_match_filter,
                    "Do not filter our channel with the test channel's CFC");
      sub->add_option("--position", args->position, "Seat position digit of our codes (default 1)");
      sub->add_option("--bundle", args->bundle, "Front-end bundle of the report");
      sub->callback([args] { run(*args); });
    });

}  // namespace
}  // namespace hsri3d::cli
