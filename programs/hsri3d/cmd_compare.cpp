// hsri3d compare DECK --reference DIR: runs the deck and prints its agreement with the report's
// printed tables (CSV files of the reference folder, scan slips listed in slips.csv excluded).
#include <iostream>
#include <memory>

#include "command.h"
#include "hsri3d/deck/deck.h"
#include "hsri3d/output/reference_comparison.h"
#include "hsri3d/scenario/scenario.h"
#include "hsri3d/simulation/simulate.h"

namespace hsri3d::cli {
namespace {

struct CompareArgs {
  std::string deck, reference;
  int starter = -1, predictor_corrector = -1;
  double min_within_one = 0.0, min_within_five = 0.0;
};

const RegisterCommand reg(
    "compare", "Agreement of a run with printed reference tables", [](CLI::App* sub) {
      auto a = std::make_shared<CompareArgs>();
      sub->add_option("deck", a->deck, "card deck or scenario (its first data deck is run)")
          ->required()
          ->check(CLI::ExistingFile);
      sub->add_option("--reference", a->reference, "folder of reference CSV files and slips.csv")
          ->required()
          ->check(CLI::ExistingDirectory);
      sub->add_option("--starter", a->starter, "override R card field 3 (0, 1, 2)")
          ->check(CLI::Range(0, 2));
      sub->add_option("--predictor-corrector", a->predictor_corrector,
                      "override R card field 4 (0, 1)")
          ->check(CLI::Range(0, 1));
      sub->add_option("--min-within-one", a->min_within_one,
                      "fail (exit 4) below this share (0-1)");
      sub->add_option("--min-within-five", a->min_within_five,
                      "fail (exit 4) below this share (0-1)");
      sub->callback([a] {
        DeckSet set;
        try {
          set = read_model_file(a->deck);
        } catch (const DeckError& e) {
          for (const auto& d : e.diagnostics()) std::cerr << d.text() << '\n';
          fail("bad deck; nothing compared", kExitBadInput);
        }
        if (set.decks.empty()) fail(a->deck + ": no data deck", kExitBadInput);
        Model m = set.decks.front();
        if (a->starter >= 0) m.controls.starter = a->starter;
        if (a->predictor_corrector >= 0) m.controls.predictor_corrector = a->predictor_corrector;
        const RunResult r = simulate(m);
        const Agreement ag = compare_with_reference(r, a->reference);
        std::cout << agreement_markdown(ag);
        end_if_stopped(r, a->deck);
        if (ag.share_within_one() < a->min_within_one ||
            ag.share_within_five() < a->min_within_five)
          fail("agreement below the required share", kExitBelowGate);
      });
    });

}  // namespace
}  // namespace hsri3d::cli
