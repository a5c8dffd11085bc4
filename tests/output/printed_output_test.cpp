#include "hsri3d/output/printed_output.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "output/page_text.h"

namespace hsri3d {
namespace {

using test::Page;
using test::split_pages;
using test::title;

InteractionState interaction(int e, int k, double force, double defl, double rate, double x,
                             double y, bool producing = true) {
  InteractionState s;
  s.ellipsoid = e;
  s.contact = k;
  s.force = force;
  s.deflection = defl;
  s.rate = rate;
  s.impact_x = x;
  s.impact_y = y;
  s.producing_force = producing;
  return s;
}

Model small_model() {
  Model m;
  m.title = "2-D VS. 3-D COMPARISON. TEST NO. A-045, SATURATION TEST";
  m.switches.energy = true;
  const char* ellipsoids[6] = {"CHEST", "HIP", "KNEE", "HEAD", "RIGHT SIDE", "LEFT SIDE"};
  for (int n = 1; n <= 6; ++n) {
    m.ellipsoids[n - 1].present = true;
    m.ellipsoids[n - 1].number = n;
    m.ellipsoids[n - 1].name = ellipsoids[n - 1];
  }
  const char* contacts[6] = {"SEAT BACK",      "SEAT CUSHION",   "LEFT PAN EDGE",
                             "RIGHT PAN EDGE", "LEFT BACK EDGE", "RIGHT BACK EDGE"};
  for (int k = 1; k <= 6; ++k) {
    m.contacts[k - 1].present = true;
    m.contacts[k - 1].number = k;
    m.contacts[k - 1].name = contacts[k - 1];
  }
  m.inhibitions.push_back({4, 6, 1});  // head at right back edge: computed, not printed
  return m;
}

// Three print points with chosen values.
RunResult small_run() {
  RunResult r;
  r.model = small_model();
  for (int i = 0; i < 3; ++i) {
    PrintPoint p;
    p.time = 0.005 * i;
    r.points.push_back(p);
  }
  PrintPoint& p0 = r.points[0];
  p0.vehicle.velocity[0] = 536.1;
  PrintPoint& p1 = r.points[1];
  p1.vehicle.displacement[0] = 2.6049;
  p1.vehicle.velocity[0] = 502.27;
  p1.vehicle.acceleration[0] = -10.0 * kStandardGravity;
  p1.vehicle.displacement[3] = 1.5 * kDegree;   // yaw
  p1.vehicle.acceleration[5] = -2.0 * kDegree;  // roll acceleration, deg/s^2

  auto& torso0 = p0.segments[0];
  torso0.position_v = Vec3(19.4, 0.0, 18.0);
  torso0.velocity = Vec3(536.1, 0.0, 0.0);
  torso0.acceleration = Vec3(-0.21543, -0.3771e-3, 0.50634) * kStandardGravity;
  torso0.angles = Vec3(0.0, 20.0 * kDegree, 0.0);
  torso0.angle_accelerations = Vec3(0.0, 86.88 * kDegree, 1.210 * kDegree);
  auto& torso1 = p1.segments[0];
  torso1.position_v = Vec3(19.48, -0.001, 18.0);
  torso1.velocity = Vec3(535.65, -0.004, 1.04);
  torso1.acceleration = Vec3(-0.2794, -0.3763e-3, 0.6249) * kStandardGravity;

  p1.belts[2].force = 12.54;
  p1.belts[3].force = 12.46;
  PrintPoint& p2 = r.points[2];
  p2.belts[0].force = 120.2;
  p2.belts[1].force = 0.04;
  p2.belts[0].direction_angles = Vec3(33.6, 68.1, 65.9) * kDegree;
  p2.joints[0].elastic_moment = Vec3(-0.001, 0.4, 0.0);
  p2.joints[0].stop_moment = Vec3(0.0, 12251.1, 0.0);
  p2.joints[0].relative_angles = Vec3(0.0, -35.0 * kDegree, -0.01 * kDegree);
  p2.hip_position_v = Vec3(22.26, -0.001, 25.87);

  // Interactions: hip and knee at the cushion and knee at the pan edge from the start; right
  // side at the cushion from the second point; left side at the left back edge at the third;
  // chest at the seat back touches but never produces force; head at the right back edge
  // produces force but is W-inhibited for printing.
  p0.interactions = {interaction(3, 3, 0.24, 18.0, -0.3, 1.7, -2.0),
                     interaction(2, 2, 38.4, 0.15, 0.0, 11.0, 14.8),
                     interaction(3, 2, 146.6, 1.02, 0.2, 11.0, 26.6),
                     interaction(1, 1, 0.0, 0.0, 0.0, 0.0, 0.0, false),
                     interaction(4, 6, 12.0, 0.1, 1.0, 1.0, 1.0)};
  p1.interactions = {interaction(2, 2, 44.2, 0.17, 3.6, 11.0, 14.9),
                     interaction(5, 2, 1307.6, 2.3, -45.4, -0.04, 3.0),
                     interaction(1, 1, 0.0, 0.0, 0.0, 0.0, 0.0, false)};
  p2.interactions = {interaction(6, 5, 0.49, 0.01, 2.0, 5.0, 6.0),
                     interaction(2, 2, 0.0, 0.0, 0.0, 0.0, 0.0, false)};

  p0.energy.translational = {33626.1, 5863.4, 18681.2};
  p0.energy.rotational = {0.2, 0.3, 0.4};
  return r;
}

std::vector<Page> print(const RunResult& run) {
  std::ostringstream out;
  PageWriter pages(out, run.model.title, "FEB 23, 1971");
  write_output_pages(pages, run);
  return split_pages(out.str());
}

std::vector<std::string> titles(const std::vector<Page>& pages) {
  std::vector<std::string> t;
  for (const auto& p : pages) t.push_back(title(p));
  return t;
}

TEST(PrintedOutput, PageHeadingsNumberThePagesOfTheOutputData) {
  const auto pages = print(small_run());
  ASSERT_EQ(pages.size(), 15u);
  for (std::size_t i = 0; i < pages.size(); ++i) {
    const std::string first = pages[i][0];
    EXPECT_EQ(first.rfind(" THREE DIMENSIONAL CRASH VICTIM SIMULATOR OUTPUT DATA", 0), 0u);
    EXPECT_NE(first.find("FEB 23, 1971   PAGE " + std::to_string(i + 1)), std::string::npos);
    EXPECT_EQ(pages[i][1], " 2-D VS. 3-D COMPARISON. TEST NO. A-045, SATURATION TEST");
    EXPECT_EQ(pages[i][2], " UNITS ARE INCHES, DEGREES, POUNDS, AND SECONDS UNLESS NOTED.");
  }
}

TEST(PrintedOutput, PagesComeInTheReportsOrder) {
  const auto t = titles(print(small_run()));
  const std::vector<std::string> expected = {
      " VEHICLE KINEMATICS", " VEHICLE KINEMATICS", " BODY KINEMATICS", " BODY KINEMATICS",
      " BODY KINEMATICS",    " BODY KINEMATICS",    " BODY KINEMATICS", " BODY KINEMATICS",
      " BELT LOADS",         " BELT ANGLES",        " JOINT FORCES"};
  ASSERT_EQ(t.size(), 15u);
  EXPECT_EQ(std::vector<std::string>(t.begin(), t.begin() + 11), expected);
  // The pages without a title start with their group headings, as in the report.
  EXPECT_NE(t[11].find("RELATIVE EULER ANGLES"), std::string::npos);
  EXPECT_NE(t[12].find("HIP AT SEAT CUSHION"), std::string::npos);
  EXPECT_NE(t[13].find("LEFT SIDE AT LEFT BACK EDGE"), std::string::npos);
  EXPECT_EQ(t[14], " BODY KINETIC ENERGY");
  const auto pages = print(small_run());
  EXPECT_EQ(pages[2][5], " TORSO");
  EXPECT_EQ(pages[4][5], " HEAD");
  EXPECT_EQ(pages[6][5], " LEGS");
}

TEST(PrintedOutput, EveryLineFitsTheLinePrinter) {
  const auto pages = print(small_run());
  ASSERT_EQ(pages.size(), 15u);  // so that the loop below cannot pass on no pages
  std::size_t lines = 0;
  for (const auto& page : pages) {
    lines += page.size();
    for (const auto& line : page) EXPECT_LE(line.size(), 132u) << line;
  }
  EXPECT_GT(lines, 15u * 10u);
}

TEST(PrintedOutput, VehicleKinematicsPage1) {
  const Page p = print(small_run())[0];
  ASSERT_EQ(p.size(), 11u);
  EXPECT_EQ(p[5], " LINEAR ACCELERATIONS IN G-UNITS (1 G = 386.4 IN/SEC/SEC)");
  EXPECT_EQ(p[7],
            "      TIME     X-DISP.      X-VEL.    X-ACCEL.     Y-DISP.      Y-VEL.    Y-ACCEL."
            "     Z-DISP.      Z-VEL.    Z-ACCEL.");
  EXPECT_EQ(p[8],
            "       0.0         0.0      536.10         0.0         0.0         0.0         0.0"
            "         0.0         0.0         0.0");
  EXPECT_EQ(p[9],
            "    0.0050        2.60      502.27 -0.1000E 02         0.0         0.0         0.0"
            "         0.0         0.0         0.0");
  EXPECT_EQ(p[10].substr(0, 11), "    0.0100 ");
}

TEST(PrintedOutput, VehicleKinematicsPage2InDegrees) {
  const Page p = print(small_run())[1];
  EXPECT_EQ(p[6],
            "                          YAW                                PITCH                 "
            "               ROLL");
  EXPECT_EQ(p[7],
            "      TIME       DISP.        VEL.      ACCEL.       DISP.        VEL.      ACCEL."
            "       DISP.        VEL.      ACCEL.");
  EXPECT_EQ(p[9],
            "    0.0050        1.50         0.0         0.0         0.0         0.0         0.0"
            "         0.0         0.0 -0.2000E 01");
}

TEST(PrintedOutput, TorsoPagesDisplacementVelocityAndGUnits) {
  const auto pages = print(small_run());
  const Page& linear = pages[2];
  EXPECT_EQ(linear[6], " LINEAR ACCELERATIONS IN G-UNITS (1 G = 386.4 IN/SEC/SEC)");
  EXPECT_EQ(linear[9],
            "       0.0       19.40      536.10 -0.2154E 00         0.0         0.0 -0.3771E-03"
            "       18.00         0.0  0.5063E 00");
  EXPECT_EQ(linear[10],
            "    0.0050       19.48      535.65 -0.2794E 00       -0.00       -0.00 -0.3763E-03"
            "       18.00        1.04  0.6249E 00");
  const Page& angular = pages[3];
  EXPECT_EQ(angular[9],
            "       0.0         0.0         0.0         0.0       20.00         0.0  0.8688E 02"
            "         0.0         0.0  0.1210E 01");
}

TEST(PrintedOutput, BeltLoadsAndSums) {
  const Page p = print(small_run())[8];
  EXPECT_EQ(p[6],
            "      TIME  LEFT SHOULDER  RIGHT SHOULDER  LEFT SEAT BELT  RIGHT SEAT BELT  SUM OF "
            "SHOULDER RESTRAINTS  SUM OF SEAT BELTS");
  EXPECT_EQ(p[8],
            "    0.0050            0.0             0.0            12.5             12.5         "
            "                0.0               25.0");
  EXPECT_EQ(p[9],
            "    0.0100          120.2             0.0             0.0              0.0         "
            "              120.2                0.0");
}

TEST(PrintedOutput, BeltAnglesInDegrees) {
  const Page p = print(small_run())[9];
  EXPECT_EQ(p[6],
            "                 LEFT SHOULDER             RIGHT SHOULDER             LEFT SEAT BELT"
            "             RIGHT SEAT BELT");
  EXPECT_EQ(p[10].substr(0, 37), "    0.0100     33.6     68.1     65.9");
}

TEST(PrintedOutput, JointMomentsAndRelativeAngles) {
  const auto pages = print(small_run());
  const Page& moments = pages[10];
  EXPECT_EQ(moments[6],
            "                     MOMENTS DUE TO JOINT ELASTICITY                          MOMENTS"
            " DUE TO JOINT STOP");
  EXPECT_EQ(moments[7],
            "                     NECK                        HIP                       NECK    "
            "                    HIP");
  EXPECT_EQ(moments[11],
            "    0.0100     -0.0      0.4      0.0      0.0      0.0      0.0      0.0  12251.1"
            "      0.0      0.0      0.0      0.0");
  const Page& relative = pages[11];
  EXPECT_EQ(
      relative[4],
      "                          RELATIVE EULER ANGLES                    RELATIVE HIP POSITION");
  EXPECT_EQ(relative[5], "                     HEAD                       LEGS");
  EXPECT_EQ(relative[6],
            "      TIME      YAW    PITCH     ROLL      YAW    PITCH     ROLL        X        Y"
            "        Z");
  EXPECT_EQ(relative[9],
            "    0.0100      0.0    -35.0     -0.0      0.0      0.0      0.0    22.26    -0.00"
            "    25.87");
}

TEST(PrintedOutput, ReportedInteractionsInTheOrderTheyFirstProduceForce) {
  const auto r = reported_interactions(small_run());
  ASSERT_EQ(r.size(), 5u);
  const std::pair<int, int> expected[5] = {{2, 2}, {3, 2}, {3, 3}, {5, 2}, {6, 5}};
  const std::size_t first[5] = {0, 0, 0, 1, 2};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(std::pair(r[i].ellipsoid, r[i].contact), expected[i]) << i;
    EXPECT_EQ(r[i].first_point, first[i]) << i;
  }
}

TEST(PrintedOutput, AtMostFortyInteractionsAreReported) {
  RunResult run = small_run();
  run.points[0].interactions.clear();
  for (int e = 1; e <= 10; ++e)
    for (int k = 1; k <= 5; ++k)
      run.points[0].interactions.push_back(interaction(e, k, 1.0, 0.1, 0.0, 0.0, 0.0));
  const auto r = reported_interactions(run);
  ASSERT_EQ(r.size(), 40u);
  EXPECT_EQ(std::pair(r.back().ellipsoid, r.back().contact), std::pair(8, 5));
}

TEST(PrintedOutput, ContactPagesFourInteractionsAPage) {
  const auto pages = print(small_run());
  const Page& first = pages[12];
  EXPECT_EQ(
      first[4],
      "              HIP AT SEAT CUSHION           KNEE AT SEAT CUSHION           KNEE AT LEFT"
      " PAN EDGE       RIGHT SIDE AT SEAT CUSHION");
  EXPECT_EQ(
      first[5],
      "          FORCE DEFLECTION    IMPACT     FORCE DEFLECTION    IMPACT     FORCE DEFLECTION"
      "    IMPACT     FORCE DEFLECTION    IMPACT");
  EXPECT_EQ(
      first[6],
      "    TIME        VALUE  RATE     X     Y        VALUE  RATE     X     Y        VALUE  RATE"
      "     X     Y        VALUE  RATE     X     Y");
  // Forces rounded to the pound (0.24 -> 0., 38.4 -> 38., 146.6 -> 147., 1307.6 -> 1308.);
  // zeros where an interaction produces no force.
  EXPECT_EQ(
      first[7],
      "     0.0    38.  0.15    0.  11.0  14.8   147.  1.02    0.  11.0  26.6     0. 18.00   -0."
      "   1.7  -2.0     0.   0.0    0.   0.0   0.0");
  EXPECT_EQ(
      first[8],
      "  0.0050    44.  0.17    4.  11.0  14.9     0.   0.0    0.   0.0   0.0     0.   0.0    0."
      "   0.0   0.0  1308.  2.30  -45.  -0.0   3.0");
  const Page& second = pages[13];
  EXPECT_EQ(second[4], "          LEFT SIDE AT LEFT BACK EDGE");
  EXPECT_EQ(second[9], "  0.0100     0.  0.01    2.   5.0   6.0");
  for (const auto& page : pages)
    for (const auto& line : page) {
      EXPECT_EQ(line.find("CHEST AT"), std::string::npos);  // never produced force
      EXPECT_EQ(line.find("HEAD AT"), std::string::npos);   // W-inhibited for printing
    }
}

TEST(PrintedOutput, KineticEnergyTotals) {
  const Page p = print(small_run())[14];
  EXPECT_EQ(p[6],
            "                     TRANSLATIONAL                         ROTATIONAL                 "
            "           TOTAL");
  EXPECT_EQ(p[7],
            "      TIME    TORSO     HEAD     LEGS      ALL    TORSO     HEAD     LEGS      ALL"
            "    TORSO     HEAD     LEGS      ALL");
  EXPECT_EQ(p[8],
            "       0.0   33626.    5863.   18681.   58171.       0.       0.       0.       1."
            "   33626.    5864.   18682.   58172.");
}

TEST(PrintedOutput, NoEnergyPageWithoutTCardField6) {
  RunResult run = small_run();
  run.model.switches.energy = false;
  const auto t = titles(print(run));
  EXPECT_EQ(t.size(), 14u);
  EXPECT_EQ(std::count(t.begin(), t.end(), " BODY KINETIC ENERGY"), 0);
}

TEST(PrintedOutput, SummaryInhibitionLevels) {
  struct Level {
    int t4;
    std::size_t pages, vehicle, body, belt_angles;
  } levels[] = {{0, 15, 2, 6, 1}, {1, 14, 2, 6, 0}, {2, 12, 0, 6, 0}, {3, 9, 0, 3, 0}};
  for (const auto& l : levels) {
    RunResult run = small_run();
    run.model.switches.summary_inhibition = l.t4;
    const auto pages = print(run);
    const auto t = titles(pages);
    EXPECT_EQ(pages.size(), l.pages) << l.t4;
    EXPECT_EQ(std::count(t.begin(), t.end(), " VEHICLE KINEMATICS"), l.vehicle) << l.t4;
    EXPECT_EQ(std::count(t.begin(), t.end(), " BODY KINEMATICS"), l.body) << l.t4;
    EXPECT_EQ(std::count(t.begin(), t.end(), " BELT ANGLES"), l.belt_angles) << l.t4;
    EXPECT_EQ(std::count(t.begin(), t.end(), " BELT LOADS"), 1) << l.t4;
    EXPECT_EQ(std::count(t.begin(), t.end(), " JOINT FORCES"), 1) << l.t4;
    // With the body angle pages left out, only the linear pages (with the g note) remain.
    for (const auto& p : pages) {
      if (title(p) == " BODY KINEMATICS" && l.t4 >= 3) {
        EXPECT_EQ(p[6], " LINEAR ACCELERATIONS IN G-UNITS (1 G = 386.4 IN/SEC/SEC)");
      }
    }
  }
}

TEST(PrintedOutput, PageSetsOf41PointsOverlapByOne) {
  auto sets = page_sets(81);
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0].first, 0u);
  EXPECT_EQ(sets[0].last, 40u);
  EXPECT_EQ(sets[1].first, 40u);
  EXPECT_EQ(sets[1].last, 80u);
  sets = page_sets(82);
  ASSERT_EQ(sets.size(), 3u);
  EXPECT_EQ(sets[2].first, 80u);
  EXPECT_EQ(sets[2].last, 81u);
  ASSERT_EQ(page_sets(41).size(), 1u);
  EXPECT_EQ(page_sets(41)[0].last, 40u);
  ASSERT_EQ(page_sets(1).size(), 1u);
  EXPECT_EQ(page_sets(1)[0].last, 0u);
  EXPECT_TRUE(page_sets(0).empty());
}

TEST(PrintedOutput, LongRunPrintsCompleteSetsStartingWithTheLastPoint) {
  RunResult run = small_run();
  run.points.resize(81);
  for (std::size_t i = 3; i < run.points.size(); ++i) run.points[i].time = 0.005 * i;
  run.points[80].interactions = {interaction(1, 4, 100.0, 1.0, 0.0, 0.0, 0.0)};
  const auto pages = print(run);
  // Two complete sets of 15 pages; the chest at the right pan edge first produces force at
  // point 80, so only the second set reports it (its second contact page).
  ASSERT_EQ(pages.size(), 15u + 15u);
  const Page& first_vehicle = pages[0];
  EXPECT_EQ(first_vehicle.size(), 8u + 41u);
  EXPECT_EQ(first_vehicle.back().substr(0, 10), "    0.2000");
  const Page& second_vehicle = pages[15];
  EXPECT_EQ(title(second_vehicle), " VEHICLE KINEMATICS");
  EXPECT_EQ(second_vehicle.size(), 8u + 41u);
  EXPECT_EQ(second_vehicle[8].substr(0, 10), "    0.2000");
  EXPECT_EQ(second_vehicle.back().substr(0, 10), "    0.4000");
  // The first set's contact pages do not show the interaction that starts at point 80.
  for (int i = 12; i <= 13; ++i) EXPECT_EQ(pages[i][4].find("CHEST AT"), std::string::npos);
  EXPECT_NE(pages[15 + 13][4].find("CHEST AT RIGHT PAN EDGE"), std::string::npos);
}

}  // namespace
}  // namespace hsri3d
