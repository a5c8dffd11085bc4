// The report's limits at their edge (4.1, Table 7), all in one run: 10 ellipsoids x 25 contact
// surfaces (250 pairs), 300 contact time points, 100 points in an acceleration table, 2 s of
// simulated time (tests/fixtures/decks/report_limits.deck, made by make_report_limits.py). The
// added pairs are tested at every evaluation but never touch, so the first 0.2 s are the sample
// run's: a cross-check that the added pairs cost time and change nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "hsri3d/deck/deck.h"
#include "hsri3d/integration/step_context.h"
#include "hsri3d/simulation/simulate.h"

namespace hsri3d {
namespace {

const std::string kSource = HSRI3D_SOURCE_DIR;

TEST(ReportLimits, TheDeckIsAtEveryLimit) {
  const Model m = read_deck_file(kSource + "/tests/fixtures/decks/report_limits.deck").decks.at(0);
  int ellipsoids = 0, contacts = 0;
  std::size_t time_points = 0;
  for (int e = 1; e <= 10; ++e) ellipsoids += m.ellipsoid(e) != nullptr;
  for (int c = 1; c <= 25; ++c)
    if (const auto* s = m.contact(c)) {
      ++contacts;
      time_points += s->keyframes.size();
    }
  EXPECT_EQ(ellipsoids, 10);
  EXPECT_EQ(contacts, 25);
  EXPECT_EQ(time_points, 300u);
  EXPECT_EQ(m.acceleration_tables[1].points.size(), 100u);
  EXPECT_DOUBLE_EQ(m.switches.t_max, 2.0);
  EXPECT_EQ(m.controls.max_subdivisions, kMaxSubdivisions);
}

TEST(ReportLimits, TheDeckReaderAllowsTheHalvingsTheIntegratorCanMake) {
  // S card field 3 is checked against kMaxSubdivisions when read; the integrator's time grid has
  // that many levels, so a deck that reads is a deck that runs.
  static_assert(kMaxSubdivisions == TimeGrid::kFinestLevel);
  std::string deck;
  for (std::ifstream in(kSource + "/tests/fixtures/decks/report_limits.deck"); in;) {
    std::string line;
    if (!std::getline(in, line)) break;
    if (line.rfind("S.005", 0) == 0) line.replace(20, 3, "21.");
    deck += line + "\n";
  }
  try {
    read_deck_text(deck, "s21.deck");
    FAIL() << "21 halvings accepted";
  } catch (const DeckError& e) {
    ASSERT_EQ(e.error_count(), 1);
    EXPECT_EQ(e.diagnostics().at(0).where.line, 519);
    EXPECT_NE(e.diagnostics().at(0).text().find("expected a whole number 0-20, found 21"),
              std::string::npos)
        << e.diagnostics().at(0).text();
  }
}

TEST(ReportLimits, TwoSecondsWithTwoHundredFiftyPairs) {
  const Model m = read_deck_file(kSource + "/tests/fixtures/decks/report_limits.deck").decks.at(0);
  const RunResult r = simulate(m);
  ASSERT_TRUE(r.completed) << r.stop_reason;
  ASSERT_EQ(r.points.size(), 401u);  // 0 to 2 s by 0.005 s
  EXPECT_NEAR(r.points.back().time, 2.0, 1e-12);
  // No added pair ever makes force ...
  for (const auto& p : r.points)
    for (const auto& i : p.interactions)
      if (i.ellipsoid >= 7 || i.contact >= 7) {
        EXPECT_EQ(i.force, 0.0) << "ellipsoid " << i.ellipsoid << " contact " << i.contact;
      }
  // ... and the state stays finite to the end.
  for (const auto& s : r.points.back().segments) {
    EXPECT_TRUE(s.position.allFinite());
    EXPECT_TRUE(s.velocity.allFinite());
  }
  // So the first 0.2 s are the sample run's (same equations, same steps).
  const Model sample = read_deck_file(kSource + "/examples/a045.deck").decks.at(0);
  const RunResult a045 = simulate(sample);
  ASSERT_EQ(a045.points.size(), 41u);
  for (std::size_t k = 0; k < a045.points.size(); ++k)
    for (int s = 0; s < 3; ++s) {
      const auto& x = r.points[k].segments[s];
      const auto& y = a045.points[k].segments[s];
      EXPECT_NEAR((x.position - y.position).norm(), 0.0, 1e-9)
          << "t " << a045.points[k].time << " segment " << s;
      EXPECT_NEAR((x.velocity - y.velocity).norm(), 0.0, 1e-9)
          << "t " << a045.points[k].time << " segment " << s;
    }
}

}  // namespace
}  // namespace hsri3d
