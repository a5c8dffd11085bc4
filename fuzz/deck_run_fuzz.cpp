// A fuzzed deck compiled and run for a few milliseconds of simulated time, then every output
// made from the run (printed pages, results CSV/JSON, summary file, movie file). The run must
// finish or stop with a named fatal error (Table 19, simulation/finite_check.h), and no output
// may carry NaN or Inf.
#include <fstream>
#include <sstream>

#include "fuzz_common.h"
#include "hsri3d/deck/deck.h"
#include "hsri3d/injury/injury.h"
#include "hsri3d/output/injury_pages.h"
#include "hsri3d/output/movie_file.h"
#include "hsri3d/output/page.h"
#include "hsri3d/output/printed_input.h"
#include "hsri3d/output/printed_output.h"
#include "hsri3d/output/results_json.h"
#include "hsri3d/output/summary_file.h"
#include "hsri3d/simulation/simulate.h"

namespace {

using hsri3d::fuzz::finding;

// Simulated and CPU time of one run: a few milliseconds, and at most 0.3 s of CPU (the S card's
// execution time limit, whose stop is Table 19's RUN TIME LIMIT EXCEED).
constexpr double kMaxSimulatedTime = 0.004;    // s
constexpr double kMaxCpuMinutes = 0.3 / 60.0;  // min

bool letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

// A "nan" or "inf" word in a text output (case-insensitive, not part of a longer word).
void check_text(const std::string& what, const std::string& text) {
  for (size_t i = 0; i + 3 <= text.size(); ++i) {
    const char a = static_cast<char>(std::tolower(static_cast<unsigned char>(text[i])));
    const char b = static_cast<char>(std::tolower(static_cast<unsigned char>(text[i + 1])));
    const char c = static_cast<char>(std::tolower(static_cast<unsigned char>(text[i + 2])));
    const bool word = (a == 'n' && b == 'a' && c == 'n') || (a == 'i' && b == 'n' && c == 'f');
    if (!word) continue;
    if (i > 0 && letter(text[i - 1])) continue;
    size_t end = i + 3;
    if (a == 'i' && text.compare(i, 8, "infinity") == 0) end = i + 8;
    if (end < text.size() && letter(text[end])) continue;
    finding(what + " carries '" + text.substr(i, end - i) + "': ..." +
            text.substr(i > 60 ? i - 60 : 0, 120) + "...");
  }
}

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void check_json_numbers(const std::string& what, const nlohmann::json& j) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) finding(what + " holds " + j.dump());
  if (j.is_structured())
    for (const auto& v : j) check_json_numbers(what, v);
}

void run_one(hsri3d::Model model) {
  // Names are the deck's text, not numbers: blank them so that a name "NAN" is no finding.
  model.title = "FUZZ";
  for (auto& e : model.ellipsoids) e.name = "E";
  for (auto& c : model.contacts) c.name = "C";
  for (auto& n : model.probabilities.names) n = "P";
  model.debug_words.clear();
  model.switches.t_max = std::min(model.switches.t_max, kMaxSimulatedTime);
  double& cpu = model.controls.execution_time_limit_min;
  if (!(cpu > 0.0) || cpu > kMaxCpuMinutes) cpu = kMaxCpuMinutes;

  std::ostringstream movie_text;
  hsri3d::MovieFileWriter movie(movie_text, model);
  hsri3d::RunOptions options;
  options.on_print_point = movie.callback();
  const hsri3d::RunResult run = hsri3d::simulate(model, options);
  // A stopped run names its reason with one of Table 19's messages (or hsri3d's additions in
  // its style, all "FATAL ERROR, ...").
  if (!run.completed && run.stop_reason.find("FATAL ERROR") == std::string::npos &&
      run.stop_reason.find("RUN TIME LIMIT EXCEED") == std::string::npos)
    finding("a run that stopped without a named fatal error: '" + run.stop_reason + "'");
  if (run.completed && !run.stop_reason.empty()) finding("a completed run with a stop reason");
  if (!std::isfinite(run.stop_time)) finding("a run's stop time is not finite");
  check_text("the movie file", movie_text.str());

  std::ostringstream printout;
  hsri3d::PageWriter pages(printout, model.title, "JAN 1, 1971");
  hsri3d::write_input_pages(pages, model);
  hsri3d::write_output_pages(pages, run);
  const hsri3d::InjuryReport injury = hsri3d::evaluate_injury(run);
  hsri3d::write_injury_pages(pages, run, injury);
  check_text("the printed pages", printout.str());

  const nlohmann::json injury_json = hsri3d::injury_to_json(injury);
  check_json_numbers("the injury summary", injury_json);
  const hsri3d::ResultsFile table = hsri3d::tabulate(run);
  for (const auto& row : table.rows)
    for (double v : row)
      if (!std::isfinite(v)) finding("the results table holds a value that is not finite");
  const std::string stem = (hsri3d::fuzz::scratch_dir() / "run").string();
  hsri3d::write_results(stem + ".json", run, injury_json);
  hsri3d::write_summary_file(stem + ".summary", run, injury_json);
  check_text("the results CSV", file_text(stem + ".csv"));
  check_text("the results JSON", file_text(stem + ".json"));
  check_text("the summary file", file_text(stem + ".summary"));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  hsri3d::DeckSet set;
  try {
    set = hsri3d::read_deck_text(hsri3d::fuzz::as_text(data, size), "fuzz.deck");
  } catch (const hsri3d::DeckError&) {
    return 0;  // the deck reader's business (deck_compile_fuzz)
  }
  // The first two decks: a second deck changes only what its cards name (report 4.1).
  try {
    for (size_t i = 0; i < set.decks.size() && i < 2; ++i) run_one(set.decks[i]);
  } catch (...) {
    hsri3d::fuzz::unexpected_exception();
  }
  return 0;
}
