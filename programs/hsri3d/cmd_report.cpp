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
};

void run(const ReportArgs& a) {
  DeckSet set;
  try {
    set = read_model_file(a.deck);
  } catch (const DeckError& e) {
    for (const auto& d : e.diagnostics()) std::cerr << d.text() << '\n';
    fail(a.deck + ": the deck has errors; no report was written", 2);
  }
  if (set.decks.empty()) fail(a.deck + ": no data deck (a deck ends with a Z card)", 2);
  if (a.deck_number < 1 || a.deck_number > static_cast<int>(set.decks.size()))
    fail(a.deck + ": --deck-number " + std::to_string(a.deck_number) + " but the file has " +
             std::to_string(set.decks.size()) + " deck(s)",
         2);
  // Fail before the run when the bundle is missing.
  report::ReportOptions options;
  options.bundle_path = a.bundle;
  options.reference_dir = a.reference_dir;
  options.omega = a.omega;
  options.generator = std::string("hsri3d ") + HSRI3D_VERSION;
  try {
    report::load_web_bundle(a.bundle);
  } catch (const report::ReportError& e) {
    fail(e.what(), 2);
  }
  if (!a.reference_dir.empty() && !fs::is_directory(a.reference_dir))
    fail("--reference " + a.reference_dir + ": not a folder", 2);
  const RunResult result = simulate(set.decks[a.deck_number - 1]);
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
}

const RegisterCommand reg([](CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* sub = app.add_subcommand(
      "report", "Run a deck and write a self-contained HTML report (charts, injury, 3D motion)");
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
  sub->add_option("--omega", args->omega, "Stick-figure cross-bar length OMEGA (in, default 3)")
      ->check(CLI::PositiveNumber);
  sub->callback([args] { run(*args); });
});

}  // namespace
}  // namespace hsri3d::cli
