#pragma once
// The report's sample run (examples/a045.deck) as the benchmarks use it: read once, run once.

#include <string>

#include "hsri3d/deck/deck.h"
#include "hsri3d/simulation/simulate.h"

namespace hsri3d::bench {

inline const std::string kSampleDeck = std::string(HSRI3D_SOURCE_DIR) + "/examples/a045.deck";

inline const Model& sample_model() {
  static const Model m = read_deck_file(kSampleDeck).decks.front();
  return m;
}

inline const RunResult& sample_run() {
  static const RunResult r = simulate(sample_model());
  return r;
}

}  // namespace hsri3d::bench
