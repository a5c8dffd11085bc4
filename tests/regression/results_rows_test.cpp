// The results table's rows formatted once (tabulate with rows, output/results_csv.h): the CSV text
// made from the digits the rounding formatted must be the text csv_rows() writes from the rounded
// table, for the sample run and for values where a 10-digit decimal does not read back as itself
// (subnormal numbers, a rounding that overflows).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "hsri3d/deck/deck.h"
#include "hsri3d/output/results_csv.h"
#include "hsri3d/simulation/simulate.h"

namespace hsri3d {
namespace {

RunResult sample_run() {
  const Model m =
      read_deck_file(std::string(HSRI3D_SOURCE_DIR) + "/examples/a045.deck").decks.at(0);
  return simulate(m);
}

TEST(ResultsRows, FormattedOnceTheyAreTheTextOfTheRoundedTable) {
  const RunResult run = sample_run();
  std::string rows;
  const ResultsFile t = tabulate(run, &rows);
  ASSERT_EQ(t.times.size(), 41u);
  EXPECT_GT(rows.size(), 100000u);
  EXPECT_EQ(rows, csv_rows(t));
  EXPECT_EQ(rows, csv_rows(tabulate(run)));
}

TEST(ResultsRows, TheFingerprintHashedAsTheRowsAreMadeIsThatOfTheWholeText) {
  const RunResult run = sample_run();
  std::string rows, fingerprint;
  const ResultsFile t = tabulate(run, &rows, &fingerprint);
  EXPECT_EQ(fingerprint, csv_fingerprint(rows));
  EXPECT_EQ(fingerprint, results_fingerprint(t));
  ASSERT_EQ(fingerprint.size(), 16u);
  // FNV-1a's published values (64 bits): of no text, and of "a" (the hash in one piece and in
  // several is the same).
  EXPECT_EQ(csv_fingerprint(""), "cbf29ce484222325");
  EXPECT_EQ(csv_fingerprint("a"), "af63dc4c8601ec8c");
  Fnv1a pieces;
  pieces.add(std::string_view(rows).substr(0, 1000));
  pieces.add("");
  pieces.add(std::string_view(rows).substr(1000));
  EXPECT_EQ(fmt::format("{:016x}", pieces.value()), fingerprint);
  // A changed digit changes it.
  std::string edited = rows;
  edited[edited.size() / 2] = edited[edited.size() / 2] == '1' ? '2' : '1';
  EXPECT_NE(csv_fingerprint(edited), fingerprint);
}

TEST(ResultsRows, SubnormalAndOverflowingValuesAreWrittenAsTheirRoundedValue) {
  RunResult run = sample_run();
  // The energy channels print a PrintPoint field as it is: the torso's translational energy.
  run.points.at(3).energy.translational[0] = 1.234567890123e-320;  // subnormal: 3 digits of its own
  run.points.at(4).energy.translational[0] = std::numeric_limits<double>::max();  // rounds beyond
  run.points.at(5).energy.translational[0] = -std::numeric_limits<double>::denorm_min();
  std::string rows;
  const ResultsFile t = tabulate(run, &rows);
  EXPECT_EQ(rows, csv_rows(t));
  EXPECT_NE(rows.find(",inf,"), std::string::npos);  // the overflow reads back as infinity
}

}  // namespace
}  // namespace hsri3d
