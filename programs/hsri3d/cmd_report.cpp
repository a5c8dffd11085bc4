// hsri3d report DECK: runs a deck and writes one self-contained HTML report (input summary,
// charts, injury tables, 3D motion; docs/report.md), and optionally the charts as SVG and PNG
// files like the report's Figures 20-39.
#include <filesystem>
#include <iostream>
#include <memory>

#include "command.h"
#include "hsri3d/deck/deck.h"
#include "hsri3d/injury/injury.h"
#include "hsri3d/picture/plot.h"
#include "hsri3d/report/report.h"
#include "hsri3d/scenario/scenario.h"
#include "hsri3d/simulation/simulate.h"
#include "test_comparison.h"

namespace fs = std::filesystem;

namespace hsri3d::cli {
namespace {

struct ReportArgs {
  std::string deck;
  std::string output;
  int deck_number = 1;
  std::string reference_dir;
  std::string bundle;
  std::string plots_dir;
  double omega = 3.0;
  std::string test;  // ISO-MME data set or CSV: overlaid with ISO/TS 18571 ratings
  std::string map;
};

void run(const ReportArgs& a) {
  DeckSet set;
  try {
    set = read_model_file(a.deck);
  } catch (const DeckError& e) {
    for (const auto& d : e.diagnostics()) std::cerr << d.text() << '\n';
    fail(a.deck + ": the deck has errors; no report was written", kExitBadInput);
  }
  if (set.decks.empty()) fail(a.deck + ": no data deck (a deck ends with a Z card)", kExitBadInput);
  if (a.deck_number < 1 || a.deck_number > static_cast<int>(set.decks.size()))
    fail(a.deck + ": --deck-number " + std::to_string(a.deck_number) + " but the file has " +
             std::to_string(set.decks.size()) + " deck(s)",
         kExitBadInput);
  // Fail before the run when the bundle is missing.
  report::ReportOptions options;
  options.bundle_path = a.bundle;
  options.reference_dir = a.reference_dir;
  options.omega = a.omega;
  options.generator = std::string("hsri3d ") + HSRI3D_VERSION;
  try {
    report::load_web_bundle(a.bundle);
  } catch (const report::ReportError& e) {
    fail(e.what(), kExitBadInput);
  }
  if (!a.reference_dir.empty() && !fs::is_directory(a.reference_dir))
    fail("--reference " + a.reference_dir + ": not a folder", kExitBadInput);
  testdata::TestData test;
  if (!a.test.empty()) test = read_test_or_fail(a.test);
  const RunResult result = simulate(set.decks[a.deck_number - 1]);
  if (!a.test.empty()) {
    TestComparison tc;
    tc.test = a.test;
    tc.map = a.map;
    const auto rated = rate_against_test(tabulate(result), &result, test, tc);
    options.correlation = correlation::correlation_to_json(rated, tc.options, true);
  }
  const nlohmann::json injury = injury_to_json(evaluate_injury(result));
  const std::string out = a.output.empty() ? fs::path(a.deck).stem().string() + ".html" : a.output;
  report::write_report(out, result, injury, options);
  std::cout << out << ": report of " << result.points.size()
            << " print points to t = " << result.stop_time << " s\n";
  if (!a.plots_dir.empty()) {
    fs::create_directories(a.plots_dir);
    auto charts = picture::run_charts(result);
    if (!a.reference_dir.empty()) {
      auto ref = picture::reference_charts(result, a.reference_dir);
      charts.insert(charts.end(), ref.begin(), ref.end());
    }
    for (const auto& c : charts) {
      picture::write_chart_svg(a.plots_dir + "/" + c.id + ".svg", c);
      picture::write_chart_png(a.plots_dir + "/" + c.id + ".png", c);
    }
    std::cout << a.plots_dir << ": " << charts.size() << " charts (SVG and PNG)\n";
  }
  end_if_stopped(result, a.deck);
}

const RegisterCommand reg(
    "report", "Run a deck and write a self-contained HTML report (charts, injury, 3D motion)",
    [](CLI::App* sub) {
      auto args = std::make_shared<ReportArgs>();
      sub->add_option("deck", args->deck, "80-column card deck or scenario (YAML)")
          ->required()
          ->check(CLI::ExistingFile);
      sub->add_option("-o,--output", args->output, "HTML file (default: DECK-stem.html)");
      sub->add_option("--deck-number", args->deck_number, "Which deck of the file (default 1)");
      sub->add_option("--reference", args->reference_dir,
                      "Folder of printed values to overlay (e.g. data/reference/a045)");
      sub->add_option("--bundle", args->bundle,
                      "Front-end bundle (default: web/dist/report.bundle.js)");
      sub->add_option("--plots", args->plots_dir, "Also write every chart as SVG and PNG here");
      sub->add_option("--test", args->test,
                      "Test data (ISO-MME data set or CSV) to overlay, rated by ISO/TS 18571");
      sub->add_option("--map", args->map, "Mapping file of --test: \"OURS = TEST\" per line");
      sub->add_option("--omega", args->omega, "Stick-figure cross-bar length OMEGA (in, default 3)")
          ->check(CLI::PositiveNumber);
      sub->callback([args] { run(*args); });
    });

}  // namespace
}  // namespace hsri3d::cli
