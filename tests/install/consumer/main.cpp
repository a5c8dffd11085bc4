// Reads a deck, runs it, and prints whether it reached T_max and the peak combined lap belt load
// (lb) over the print points: the report's Table 12, column sum_lap.
#include <hsri3d/deck/deck.h>
#include <hsri3d/simulation/simulate.h>

#include <algorithm>
#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const hsri3d::RunResult run = hsri3d::simulate(hsri3d::read_deck_file(argv[1]).decks.at(0));
  double peak = 0.0;
  for (const auto& p : run.points) peak = std::max(peak, p.belts[2].force + p.belts[3].force);
  std::printf("%s %zu %.1f\n", run.completed ? "completed" : "stopped", run.points.size(), peak);
}
