// hsri3d run DECK: the simulator. Reads every data deck of the file (each ended by a Z card),
// runs each, and writes the printed output (input data, output data, injury data pages), the
// machine-readable results, and the recording files of the R card.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>

#include "command.h"
#include "exit_codes.h"
#include "hsri3d/deck/deck.h"
#include "hsri3d/injury/injury.h"
#include "hsri3d/output/movie_file.h"
#include "hsri3d/output/results_csv.h"
#include "hsri3d/output/results_json.h"
#include "hsri3d/output/run_printout.h"
#include "hsri3d/output/summary_file.h"
#include "hsri3d/scenario/scenario.h"
#include "hsri3d/simulation/simulate.h"
#include "unit_map.h"

namespace fs = std::filesystem;

namespace hsri3d::cli {
namespace {

struct RunArgs {
  std::string deck;
  std::string output = ".";
  std::vector<std::string> units;
  std::string date;
  bool literal_negative_force = false;
  bool quiet = false;
  int recording = -1;  // overrides R card field 6 when >= 0
};

int run(const RunArgs& a) {
  const std::map<int, std::string> units = parse_unit_map(a.units);
  DeckSet set;
  try {
    set = read_model_file(a.deck, units);
  } catch (const DeckError& e) {
    for (const auto& d : e.diagnostics()) std::cerr << d.text() << '\n';
    std::cerr << "hsri3d: " << e.error_count() << " error(s) in " << a.deck
              << "; no run was started\n";
    return kExitBadInput;
  }
  for (const auto& w : set.warnings) std::cerr << w.text() << '\n';
  if (set.decks.empty()) fail(a.deck + ": no data deck (a deck ends with a Z card)", kExitBadInput);

  fs::create_directories(a.output);
  const std::string stem = fs::path(a.deck).stem().string();
  const std::string date = a.date.empty() ? printout_date() : a.date;
  const bool several = set.decks.size() > 1;
  int exit_code = kExitDone;
  // One printout for all decks of the file, as the report's SPRINT, written whole when the last
  // deck is done. With several decks each deck's pages are also written whole (NAME-N.txt) as
  // soon as that deck is done, so that a run killed part-way keeps the pages of every deck that
  // finished, and no file is ever left half written (docs/printed-output.md).
  std::string printout;
  for (size_t i = 0; i < set.decks.size(); ++i) {
    const Model& model = set.decks[i];
    const std::string name = several ? stem + "-" + std::to_string(i + 1) : stem;
    const fs::path base = fs::path(a.output) / name;

    // Debug printout (4.3) on logical unit 6 when a P card set any switch.
    std::unique_ptr<std::ofstream> debug_file;
    std::unique_ptr<DebugOutput> debug;
    bool any_debug = false;
    for (const auto& w : model.debug_words) any_debug |= w.word != 0;
    if (any_debug || units.count(6)) {
      const std::string path = units.count(6) ? units.at(6) : base.string() + ".debug";
      debug_file = std::make_unique<std::ofstream>(path);
      if (!*debug_file)
        fail(path + ": cannot write the debug output (logical unit 6)", kExitFailure);
      debug = std::make_unique<DebugOutput>(debug_file.get(), model.debug_words);
    }

    // R card field 6: movie file (logical unit 1) and summary file (logical unit 2), written as
    // the run goes so that a run that stops part-way keeps what it had.
    const int rec = a.recording >= 0 ? a.recording : model.controls.recording;
    std::unique_ptr<MovieFileWriter> movie;
    std::unique_ptr<SummaryFileWriter> summary;
    if (rec == 1 || rec == 3)
      movie = std::make_unique<MovieFileWriter>(
          units.count(1) ? units.at(1) : base.string() + ".movie", model);
    if (rec == 2 || rec == 3)
      summary = std::make_unique<SummaryFileWriter>(
          units.count(2) ? units.at(2) : base.string() + ".summary", model);

    RunOptions options;
    options.debug = debug.get();
    options.literal_negative_force_rule = a.literal_negative_force;
    options.on_print_point = [&](const PrintPoint& p) {
      if (movie) movie->add(p);
      if (summary) summary->record(p);
    };
    const RunResult result = simulate(model, options);
    for (const auto& m : result.messages) std::cerr << name << ": " << m.text << '\n';

    // Printed output (4.2): input data (unless T field 3), output data, injury data.
    InjuryOptions injury_options;
    injury_options.debug = debug.get();
    InjuryReport injury = evaluate_injury(result, injury_options);
    const std::string deck_printout = run_printout(model, result, injury, date);
    if (several) write_file_atomically(base.string() + ".txt", deck_printout);
    printout += deck_printout;

    const nlohmann::json injury_json = injury_to_json(injury);
    write_results(base.string() + ".json", result, injury_json);
    if (movie) movie->finish();
    if (summary) summary->finish(result, injury_json);
    if (!a.quiet) {
      std::cout << name << ": " << result.points.size()
                << " print points to t = " << result.stop_time << " s, " << result.statistics.steps
                << " steps, " << result.statistics.evaluations << " evaluations"
                << (result.completed ? "" : " - STOPPED: " + result.stop_reason) << '\n';
    }
    if (!result.completed) exit_code = kExitRunStopped;
  }
  write_file_atomically((fs::path(a.output) / (stem + ".txt")).string(), printout);
  return exit_code;
}

const RegisterCommand reg(
    "run", "Run the simulator on a card deck (report parts 2, 4)", [](CLI::App* sub) {
      auto args = std::make_shared<RunArgs>();
      sub->add_option("deck", args->deck,
                      "80-column card deck (several decks, each ended by Z) or scenario (YAML)")
          ->required()
          ->check(CLI::ExistingFile);
      sub->add_option("-o,--output", args->output, "Folder for the outputs (default: .)");
      sub->add_option("--unit", args->units,
                      "Logical unit N=FILE (Q card input units 0-9; 1 movie, 2 summary, 6 debug)");
      sub->add_option("--date", args->date, "Date in the page headings (default: today)");
      sub->add_flag("--literal-negative-force", args->literal_negative_force,
                    "Add the deflection at zero force to the permanent set (report 2.4 literally)");
      sub->add_flag("-q,--quiet", args->quiet, "No summary line per deck");
      sub->add_option("--recording", args->recording,
                      "Override R card field 6: 0 none, 1 movie file, 2 summary file, 3 both")
          ->check(CLI::Range(0, 3));
      sub->callback([args] {
        const int code = run(*args);
        if (code != 0) throw CLI::RuntimeError("", code);
      });
    });

}  // namespace
}  // namespace hsri3d::cli
