// hsri3d injury: the injury data of a run (report Table 15 pages 2-5 and the modern criteria), or
// the criteria of one channel of a CSV file (HIC, severity index, 3 ms clips, CFC filtering).
//   hsri3d injury DECK [--basis steps|print] [--severity resultant|ap] [--head-pitch euler|body]
//                      [--crossing linear|1971] [--as-1971] [--json FILE]
//   hsri3d injury --csv FILE --column NAME [--time-column t] [--scale S] [--cfc N]
//                 [--filtered FILE]
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "command.h"
#include "hsri3d/deck/deck.h"
#include "hsri3d/injury/injury.h"
#include "hsri3d/output/injury_pages.h"
#include "hsri3d/output/results_csv.h"
#include "hsri3d/scenario/scenario.h"
#include "hsri3d/simulation/simulate.h"

namespace hsri3d::cli {
namespace {

struct InjuryArgs {
  std::string deck, csv, column, time_column = "t", json, filtered, basis = "steps";
  std::string severity = "resultant";
  std::string head_pitch = "euler";
  std::string crossing = "linear";
  bool as_1971 = false;
  double scale = 1.0;
  int cfc = 0;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

// One channel of a CSV file (header line first; lines starting with '#' skipped).
injury::Series read_channel(const InjuryArgs& a) {
  std::ifstream in(a.csv);
  if (!in) fail(a.csv + ": cannot read", kExitBadInput);
  std::string line;
  std::vector<std::string> head;
  int ct = -1, cx = -1;
  injury::Series s;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    const auto cells = split(line);
    if (head.empty()) {
      head = cells;
      for (std::size_t i = 0; i < head.size(); ++i) {
        if (head[i] == a.time_column) ct = static_cast<int>(i);
        if (head[i] == a.column) cx = static_cast<int>(i);
      }
      if (ct < 0)
        fail(fmt::format("{}: no column \"{}\" (time, s)", a.csv, a.time_column), kExitBadInput);
      if (cx < 0) fail(fmt::format("{}: no column \"{}\"", a.csv, a.column), kExitBadInput);
      continue;
    }
    try {
      s.t.push_back(std::stod(cells.at(static_cast<std::size_t>(ct))));
      s.x.push_back(std::stod(cells.at(static_cast<std::size_t>(cx))) * a.scale);
    } catch (const std::exception&) {
      fail(fmt::format("{}:{}: expected numbers in columns \"{}\" and \"{}\"", a.csv, lineno,
                       a.time_column, a.column),
           kExitBadInput);
    }
  }
  if (s.size() < 2) fail(a.csv + ": fewer than two samples", kExitBadInput);
  return s;
}

void channel_criteria(const InjuryArgs& a) {
  injury::Series s = read_channel(a);
  if (a.cfc != 0 && !injury::is_standard_cfc(a.cfc))
    std::cerr << "hsri3d: note: CFC " << a.cfc << " is not one of 60, 180, 600, 1000\n";
  const injury::Series f = injury::filter_series(s, a.cfc);
  if (!a.filtered.empty()) {
    // written whole or not at all (a failed write never leaves half a file over a good one)
    std::string text = "t," + a.column + "_cfc" + std::to_string(a.cfc) + "\n";
    for (std::size_t k = 0; k < f.size(); ++k)
      text += fmt::format("{:.9g},{:.12g}\n", f.t[k], f.x[k]);
    write_file_atomically(a.filtered, text);
  }
  std::cout << fmt::format("channel \"{}\" of {} x {} (taken as g), {}, {} samples\n", a.column,
                           a.csv, a.scale,
                           a.cfc ? fmt::format("CFC {} (J211/1, zero phase, uniform step {:.3g} s)",
                                               a.cfc, f.t[1] - f.t[0])
                                 : std::string("unfiltered"),
                           f.size());
  const auto h15 = injury::hic(f, 0.015), h36 = injury::hic(f, 0.036);
  std::cout << fmt::format(
      "HIC15 = {:.2f} g^2.5 s, window {:.5f} to {:.5f} s "
      "(max over t2-t1 <= 15 ms of (t2-t1)[mean a]^2.5)\n",
      h15.value, h15.t1, h15.t2);
  std::cout << fmt::format(
      "HIC36 = {:.2f} g^2.5 s, window {:.5f} to {:.5f} s "
      "(max over t2-t1 <= 36 ms of (t2-t1)[mean a]^2.5)\n",
      h36.value, h36.t1, h36.t2);
  std::cout << fmt::format("severity index = {:.2f} g^2.5 s (integral of |a|^2.5 dt)\n",
                           injury::severity_index(f));
  std::cout << fmt::format("3 ms clip = {:.3f} g (highest level exceeded continuously for 3 ms)\n",
                           injury::clip_single(f, 0.003));
  std::cout << fmt::format(
      "3 ms cumulative = {:.3f} g (highest level exceeded for a total of 3 ms)\n",
      injury::clip_cumulative(f, 0.003));
  const auto pk = injury::peak_magnitude(f);
  std::cout << fmt::format("peak = {:.3f} g at {:.5f} s\n", pk.value, pk.time);
}

const RegisterCommand reg(
    "injury", "Injury data of a run (Table 15 pages 2-5, HIC, 3 ms clip), or of a CSV channel",
    [](CLI::App* sub) {
      auto a = std::make_shared<InjuryArgs>();
      sub->add_option("deck", a->deck, "card deck or scenario (its first data deck is run)")
          ->check(CLI::ExistingFile);
      sub->add_option("--basis", a->basis, "samples of the report's quantities: steps or print")
          ->check(CLI::IsMember({"steps", "print"}));
      sub->add_option("--severity", a->severity,
                      "severity index of the head resultant or of its A-P component (1971 STASH)")
          ->check(CLI::IsMember({"resultant", "ap"}));
      sub->add_option(
             "--head-pitch", a->head_pitch,
             "page 4 head pitch acceleration: euler (pitch angle, as the report) or body (j2)")
          ->check(CLI::IsMember({"euler", "body"}));
      sub->add_option(
             "--crossing", a->crossing,
             "start of a magnitude excursion: linear or 1971 (the report's EXCES arithmetic)")
          ->check(CLI::IsMember({"linear", "1971"}));
      sub->add_flag("--as-1971", a->as_1971,
                    "as the 1971 program: --basis print --crossing 1971 --severity ap");
      sub->add_option("--json", a->json, "write the machine-readable summary here");
      sub->add_option("--csv", a->csv, "criteria of one channel of this CSV file instead of a run")
          ->check(CLI::ExistingFile);
      sub->add_option("--column", a->column,
                      "channel column (acceleration; times --scale gives g)");
      sub->add_option("--time-column", a->time_column, "time column, s (default t)");
      sub->add_option("--scale", a->scale, "factor to g (1/386.4 for in/s^2)");
      sub->add_option("--cfc", a->cfc, "SAE J211/1 channel class 60, 180, 600, 1000 (0: none)")
          ->check(CLI::NonNegativeNumber);
      sub->add_option("--filtered", a->filtered, "write the filtered channel as CSV here");
      sub->callback([a] {
        if (!a->csv.empty()) {
          if (a->column.empty()) fail("--csv needs --column", kExitBadInput);
          channel_criteria(*a);
          return;
        }
        if (a->deck.empty()) fail("give a DECK or --csv FILE --column NAME", kExitBadInput);
        DeckSet set;
        try {
          set = read_model_file(a->deck);
        } catch (const DeckError& e) {
          for (const auto& d : e.diagnostics()) std::cerr << d.text() << '\n';
          fail("bad deck; nothing run", kExitBadInput);
        }
        if (set.decks.empty()) fail(a->deck + ": no data deck", kExitBadInput);
        const RunResult r = simulate(set.decks.front());
        InjuryOptions o;
        o.basis = a->basis == "print" || a->as_1971 ? InjuryBasis::PrintPoints : InjuryBasis::Steps;
        o.severity_from_resultant = a->severity == "resultant" && !a->as_1971;
        o.head_pitch = a->head_pitch == "euler" ? HeadPitch::EulerAngle : HeadPitch::BodyAxis;
        o.crossing = a->crossing == "1971" || a->as_1971 ? injury::Crossing::Report1971
                                                         : injury::Crossing::Linear;
        InjuryReport rep;
        try {
          rep = evaluate_injury(r, o);
        } catch (const InjuryInputError& e) {
          for (const auto& m : e.messages) std::cerr << a->deck << ": " << m << '\n';
          fail("bad injury input", kExitBadInput);
        }
        PageWriter pw(std::cout, r.model.title, "");
        write_injury_pages(pw, r, rep);
        if (!a->json.empty()) {
          write_file_atomically(a->json, injury_to_json(rep).dump(2) + "\n");
        }
        end_if_stopped(r, a->deck);
      });
    });

}  // namespace
}  // namespace hsri3d::cli
