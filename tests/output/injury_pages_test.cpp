// The printed injury pages (output/injury_pages.h) and the injury JSON summary of the hand-built
// run of tests/injury/injury_test_run.h.
#include "hsri3d/output/injury_pages.h"

#include <gtest/gtest.h>

#include <sstream>

#include "injury/injury_test_run.h"

using namespace hsri3d;
using namespace hsri3d::injury_test;

TEST(InjuryPages, TheFiveInjuryPages) {
  const RunResult run = test_run();
  const InjuryReport r = evaluate_injury(run);
  std::ostringstream out;
  PageWriter pw(out, run.model.title, "JAN 01, 2025");
  write_injury_pages(pw, run, r);
  const std::string s = out.str();
  EXPECT_EQ(pw.page(), 5);  // tolerances, angles, excursions, probability, modern criteria
  EXPECT_NE(s.find("SUMMARY OF TOLERANCE DATA USED IN INJURY CRITERIA"), std::string::npos);
  EXPECT_NE(s.find("1. 100"), std::string::npos);  // the severity index tolerance as given
  EXPECT_NE(s.find("5. 1800 LB COMBINED"), std::string::npos);
  EXPECT_NE(s.find("6. 800 LB COMBINED"), std::string::npos);
  EXPECT_NE(s.find("9. 16/26"), std::string::npos);
  EXPECT_NE(s.find("VAN KIRK"), std::string::npos);
  // page 3: hip flexion = upper limit 30 + 90 = 120 deg, hyperextension -(-90 + 90) = 0
  EXPECT_NE(s.find("FLEXION             120 DEG"), std::string::npos);
  EXPECT_NE(s.find("STIFF TORSO"), std::string::npos);
  // page 4: the first head side line
  std::istringstream lines(s);
  std::string line;
  int side = 0;
  while (std::getline(lines, line))
    if (line.rfind(" HEAD SIDE ACCELERATION", 0) == 0) {
      std::istringstream f(line.substr(29));
      double peak, tp, dur, t0, t1;
      std::string unit;
      int wc;
      f >> peak >> unit >> tp >> dur >> t0 >> t1 >> wc;
      if (side == 0) {
        EXPECT_DOUBLE_EQ(peak, 60.0);
        EXPECT_EQ(unit, "G");
        EXPECT_DOUBLE_EQ(tp, 0.02);
        EXPECT_DOUBLE_EQ(dur, 0.0047);  // 20 ms x (1 - 46/60) = 4.67 ms
        EXPECT_DOUBLE_EQ(t0, 0.0177);
        EXPECT_DOUBLE_EQ(t1, 0.0223);
        EXPECT_EQ(wc, 1);
      }
      ++side;
    }
  EXPECT_EQ(side, 2);
  EXPECT_NE(s.find("1. PROBABILITY OF FRONT COLLISION - 0.3900"), std::string::npos);
  EXPECT_NE(s.find("PROBABILITY OF OCCURRENCE - 0.0052"), std::string::npos);
  EXPECT_NE(s.find("HIC15"), std::string::npos);
  EXPECT_NE(s.find("G**2.5 SEC"), std::string::npos);

  const nlohmann::json j = injury_to_json(r);
  EXPECT_EQ(j["modern"][0]["name"], "HIC15");
  EXPECT_EQ(j["modern"][0]["unit"], "G**2.5 SEC");
  EXPECT_EQ(j["severity_index"]["unit"], "g^2.5 s");
  EXPECT_NEAR(j["probability"]["product"].get<double>(), 0.39 * 0.292 * 0.046, 1e-15);
  EXPECT_EQ(j["checks"].size(), r.checks.size());
}
