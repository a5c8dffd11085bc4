// The report's injury quantities and input checks (injury/injury.h) on the hand-built run of
// injury_test_run.h.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "hsri3d/injury/injury.h"
#include "injury/injury_test_run.h"

using namespace hsri3d;
using namespace hsri3d::injury_test;

namespace {

const ToleranceCheck* find(const InjuryReport& r, const std::string& q) {
  for (const auto& c : r.checks)
    if (c.quantity == q) return &c;
  return nullptr;
}

}  // namespace

TEST(InjuryQuantities, ExcursionsOfTheReportQuantities) {
  const RunResult run = test_run();
  const InjuryReport r = evaluate_injury(run);
  EXPECT_EQ(r.basis, InjuryBasis::Steps);
  EXPECT_EQ(r.samples, 201u);

  // Head side acceleration, tolerance 46 g in magnitude: two lines.
  const ToleranceCheck* side = find(r, "HEAD SIDE ACCELERATION");
  ASSERT_TRUE(side);
  ASSERT_EQ(side->excursions.size(), 2u);
  EXPECT_NEAR(side->excursions[0].start, 0.010 + 0.010 * 46 / 60, 1e-12);
  EXPECT_NEAR(side->excursions[0].end, 0.030 - 0.010 * 46 / 60, 1e-12);
  EXPECT_NEAR(side->excursions[0].peak, 60.0, 1e-12);
  EXPECT_NEAR(side->excursions[0].t_peak, 0.020, 1e-12);
  EXPECT_NEAR(side->excursions[1].duration(), 2 * 0.005 * (1 - 46.0 / 50), 1e-12);
  EXPECT_EQ(side->weighting, 1);

  // Severity index, tolerance 100: rising half of the first triangle gives
  // S = 60^2.5 (10 ms)/3.5 = 79.7; the falling half adds S (1 - (1 - tau/h)^3.5) after the peak,
  // so the index crosses 100 at 20 ms + tau with (1 - tau/h)^3.5 = 2 - 100/S. The running index
  // is interpolated linearly between steps (0.5 ms): 2e-5 s.
  const double S = std::pow(60.0, 2.5) * 0.010 / 3.5;
  const double tau = 0.010 * (1 - std::pow(2 - 100 / S, 1 / 3.5));
  const ToleranceCheck* si = find(r, "SEVERITY INDEX");
  ASSERT_TRUE(si);
  ASSERT_EQ(si->excursions.size(), 1u);
  EXPECT_NEAR(si->excursions[0].start, 0.020 + tau, 2e-5);
  EXPECT_DOUBLE_EQ(si->excursions[0].end, 0.1);
  const double total = 2 * S + std::pow(50.0, 2.5) * 0.010 / 3.5;
  EXPECT_NEAR(r.severity_index, total, 1e-9 * total);
  EXPECT_NEAR(si->excursions[0].peak, total, 1e-9 * total);
  EXPECT_NEAR(si->excursions[0].t_peak, 0.060, 1e-12);  // first sample at the final value

  // Neck pitch below -60 deg from 30 + 10 x 25/40 ms to 50 - 10 x 25/40 ms.
  const ToleranceCheck* neck = find(r, "NECK PITCH ANGLE");
  ASSERT_TRUE(neck);
  ASSERT_EQ(neck->excursions.size(), 1u);
  EXPECT_NEAR(neck->excursions[0].start, 0.03625, 1e-12);
  EXPECT_NEAR(neck->excursions[0].end, 0.04375, 1e-12);
  EXPECT_NEAR(neck->excursions[0].peak, -75.0, 1e-9);
  // hip roll stays at 0 against its stiff-torso limits 0 and 0: not beyond (strict test)
  EXPECT_TRUE(find(r, "HIP ROLL ANGLE")->excursions.empty());

  // Combined shoulder belts: 1900 lb peak against 1800 lb.
  const ToleranceCheck* sh = find(r, "SHOULDER BELT LOAD");
  ASSERT_TRUE(sh);
  EXPECT_DOUBLE_EQ(sh->tolerance, 1800.0);
  ASSERT_EQ(sh->excursions.size(), 1u);
  EXPECT_NEAR(sh->excursions[0].start, 0.03 + 0.02 * 1800 / 1900, 1e-12);
  EXPECT_NEAR(sh->excursions[0].peak, 1900.0, 1e-9);
  // Lap belts: combined tolerance is the given 800 lb (the only M field 8 given in the pair);
  // the right lap belt is also checked alone against its 800 lb.
  const ToleranceCheck* lap = find(r, "PELVIC BELT LOAD");
  ASSERT_TRUE(lap);
  EXPECT_DOUBLE_EQ(lap->tolerance, 800.0);
  ASSERT_EQ(lap->excursions.size(), 1u);
  EXPECT_NEAR(lap->excursions[0].start, 0.038, 1e-12);
  EXPECT_NEAR(lap->excursions[0].end, 0.062, 1e-12);
  const ToleranceCheck* rl = find(r, "RIGHT SEAT BELT LOAD");
  ASSERT_TRUE(rl);
  ASSERT_EQ(rl->excursions.size(), 1u);
  EXPECT_NEAR(rl->excursions[0].start, 0.046, 1e-12);

  // Knee: 1600 lb plateau against 1500 lb, crossings on the 0.5 ms ramps.
  const ToleranceCheck* knee = find(r, "KNEE LOAD");
  ASSERT_TRUE(knee);
  ASSERT_EQ(knee->excursions.size(), 1u);
  EXPECT_NEAR(knee->excursions[0].start, 0.0795 + 0.0005 * 1500 / 1600, 1e-12);
  EXPECT_NEAR(knee->excursions[0].end, 0.0900 + 0.0005 * 100 / 1600, 1e-12);
  EXPECT_EQ(knee->weighting, 12);

  // Chest: A-P 30 g below 45 g; S-I 30 g above 25 g from 65 + 5 x 25/30 ms.
  EXPECT_TRUE(find(r, "CHEST FORWARD ACCELERATION")->excursions.empty());
  EXPECT_NEAR(find(r, "CHEST FORWARD ACCELERATION")->peak.value, -30.0, 1e-12);
  const ToleranceCheck* csi = find(r, "CHEST S-I ACCELERATION");
  ASSERT_EQ(csi->excursions.size(), 1u);
  EXPECT_NEAR(csi->excursions[0].start, 0.065 + 0.005 * 25 / 30, 1e-12);
  EXPECT_TRUE(find(r, "CHEST LOAD")->excursions.empty());

  // Page 5: 0.39 x 0.292 x 0.046.
  EXPECT_NEAR(r.probability, 0.39 * 0.292 * 0.046, 1e-15);
}

// Modern criteria on the same run. Unfiltered, the head resultant is the two triangles: HIC is the
// first one's (4D/7)(5/7)^2.5 A^2.5 with D = 20 ms, A = 60 g (the windows are shorter than the
// 20 ms gap). CFC 1000 changes a 20 ms triangle by well under 1 %. Chest resultant
// sqrt(30^2 + z^2) with z the 10 ms S-I triangle: held for 3 ms where z >= 30 (1 - 3/10) = 21 g.
TEST(InjuryQuantities, ModernCriteria) {
  const RunResult run = test_run();
  InjuryOptions raw;
  raw.head_cfc = 0;
  raw.chest_cfc = 0;
  raw.belt_cfc = 0;
  const InjuryReport r = evaluate_injury(run, raw);
  const double hic = 4 * 0.020 / 7 * std::pow(5.0 / 7, 2.5) * std::pow(60.0, 2.5);
  ASSERT_GE(r.modern.size(), 7u);
  EXPECT_EQ(r.modern[0].name, "HIC15");
  EXPECT_NEAR(r.modern[0].value, hic, 1e-9 * hic);
  EXPECT_NEAR(r.modern[0].t1, 0.020 - 2 * 0.020 / 7, 1e-9);
  EXPECT_EQ(r.modern[1].name, "HIC36");
  EXPECT_NEAR(r.modern[1].value, hic, 1e-9 * hic);
  EXPECT_EQ(r.modern[2].name, "HEAD PEAK");
  EXPECT_NEAR(r.modern[2].value, 60.0, 1e-9);
  EXPECT_EQ(r.modern[5].name, "CHEST 3 MS CLIP");
  EXPECT_NEAR(r.modern[5].value, std::sqrt(900.0 + 21.0 * 21.0), 1e-9);
  EXPECT_EQ(r.modern[6].name, "CHEST 3 MS CUMULATIVE");
  EXPECT_NEAR(r.modern[6].value, std::sqrt(900.0 + 21.0 * 21.0), 1e-9);

  const InjuryReport f = evaluate_injury(run);  // defaults: CFC 1000 / 180 / 60
  EXPECT_EQ(f.modern[0].cfc, 1000);
  EXPECT_NE(f.modern[0].value, r.modern[0].value);
  EXPECT_NEAR(f.modern[0].value, hic, 0.01 * hic);
  EXPECT_NE(f.modern[0].definition.find("CFC 1000"), std::string::npos);
  // belt peak, CFC 60 on a 40 ms triangle of 1000 lb: rounded a little
  bool found = false;
  for (const auto& c : f.modern)
    if (c.name == "LEFT SHOULDER BELT PEAK") {
      found = true;
      EXPECT_EQ(c.unit, "LB");
      EXPECT_LT(c.value, 1000.0);
      EXPECT_GT(c.value, 950.0);
    }
  EXPECT_TRUE(found);
}

// The modern criteria asked for by name (as a study asks for its responses'): those and no
// other, each the very value (and window, definition, class) of the evaluation of all, the
// report's checks made all the same; none asked, none made.
TEST(InjuryQuantities, ModernCriteriaByName) {
  const RunResult run = test_run();
  const InjuryReport all = evaluate_injury(run);
  ASSERT_EQ(all.modern.size(), 12u);  // 8 of the head and chest, 4 belt peaks
  for (const auto& asked : std::vector<std::vector<std::string>>{
           {"HIC36"},
           {"CHEST 3 MS CLIP", "HIC15"},
           {"HEAD ANGULAR ACCEL PEAK", "RIGHT SEAT BELT PEAK", "HEAD 3 MS CUMULATIVE"},
           {}}) {
    InjuryOptions o;
    o.modern_criteria = asked;
    const InjuryReport r = evaluate_injury(run, o);
    ASSERT_EQ(r.modern.size(), asked.size());
    for (const auto& c : r.modern) {
      EXPECT_NE(std::find(asked.begin(), asked.end(), c.name), asked.end()) << c.name;
      const auto same = std::find_if(all.modern.begin(), all.modern.end(),
                                     [&](const auto& a) { return a.name == c.name; });
      ASSERT_NE(same, all.modern.end()) << c.name;
      EXPECT_EQ(c.value, same->value) << c.name;
      EXPECT_EQ(c.t1, same->t1) << c.name;
      EXPECT_EQ(c.t2, same->t2) << c.name;
      EXPECT_EQ(c.definition, same->definition) << c.name;
      EXPECT_EQ(c.cfc, same->cfc) << c.name;
    }
    const nlohmann::json j = injury_to_json(r), jall = injury_to_json(all);
    EXPECT_EQ(j.at("checks"), jall.at("checks"));
    EXPECT_EQ(j.at("severity_index"), jall.at("severity_index"));
  }
}

TEST(InjuryQuantities, PrintPointBasisUsesTheStepsAtPrintTimes) {
  const RunResult run = test_run();
  InjuryOptions o;
  o.basis = InjuryBasis::PrintPoints;
  const InjuryReport r = evaluate_injury(run, o);
  EXPECT_EQ(r.basis, InjuryBasis::PrintPoints);
  EXPECT_EQ(r.samples, 21u);
  // the head side triangles have their knots on print times: same excursions
  const ToleranceCheck* side = find(r, "HEAD SIDE ACCELERATION");
  ASSERT_EQ(side->excursions.size(), 2u);
  EXPECT_NEAR(side->excursions[0].start, 0.010 + 0.010 * 46 / 60, 1e-12);
  // the neck triangle too (30, 40, 50 ms)
  EXPECT_NEAR(find(r, "NECK PITCH ANGLE")->excursions[0].start, 0.03625, 1e-12);
}

// Head components from a print point alone, by (2.3.3): pitch +90 deg turns i2 to -K, so an
// inertial K acceleration of 1000 in/s^2 reads -1000 along i2; yaw +90 deg turns j2 to -I.
TEST(InjuryQuantities, SampleFromPrintPointRotatesIntoSegmentComponents) {
  Model m = test_model();
  PrintPoint p;
  p.time = 0.01;
  p.segments[1].acceleration = Vec3(0.0, 0.0, 1000.0);
  p.segments[1].angles = Vec3(0.0, kPi / 2, 0.0);
  p.segments[0].acceleration = Vec3(1000.0, 0.0, 0.0);
  p.segments[0].angles = Vec3(kPi / 2, 0.0, 0.0);
  InteractionState a;
  a.ellipsoid = 1;
  a.contact = 1;
  a.force = 120.0;
  InteractionState b = a;
  b.contact = 2;
  b.force = 30.0;
  p.interactions = {a, b};
  p.belts[2].force = 55.0;
  const StepSample s = sample_from_print_point(m, p);
  EXPECT_NEAR(s.head_acceleration_b.x(), -1000.0, 1e-9);
  EXPECT_NEAR(s.head_acceleration_b.y(), 0.0, 1e-9);
  EXPECT_NEAR(s.head_acceleration_b.z(), 0.0, 1e-9);
  EXPECT_NEAR(s.chest_acceleration_b.x(), 0.0, 1e-9);
  EXPECT_NEAR(s.chest_acceleration_b.y(), -1000.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.ellipsoid_force[0], 150.0);
  EXPECT_DOUBLE_EQ(s.chest_force, 150.0);
  EXPECT_DOUBLE_EQ(s.belt_force[2], 55.0);
}

TEST(InjuryInput, BadInputNamesCardAndField) {
  Model m = test_model();
  EXPECT_TRUE(injury_input_errors(m).empty());
  m.probabilities.p[1] = 1.2;
  m.tolerances.head_side_accel = -5.0;
  m.designations.chest = 7;
  m.designations.forward_contacts = {2, 9};
  m.belts[1].tolerance = -10.0;
  m.belts[1].where = {"run.deck", 44, 72, 80};
  m.tolerances.angle_lower[1][1] = 40.0;  // hip pitch lower above its upper 30
  const auto e = injury_input_errors(m);
  ASSERT_EQ(e.size(), 6u);
  auto has = [&](const std::string& s) {
    for (const auto& x : e)
      if (x.find(s) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(has("Y card, field 2 (probability of event two"));
  EXPECT_TRUE(has("1.2 is outside 0 to 1"));
  EXPECT_TRUE(has("X card (field 1 = 0), field 4 (head side acceleration, g): -5 is negative"));
  EXPECT_TRUE(has("K card, field 3 (chest ellipsoid): ellipsoid 7 is not defined"));
  EXPECT_TRUE(has("K card, field 6 (forward vehicle structure contact): contact 9 is not defined"));
  EXPECT_TRUE(has("run.deck:44: M card for belt 2 (RIGHT SHOULDER), field 8"));
  EXPECT_TRUE(has("field 6 (hip pitch lower limit): 40 deg is above the upper limit 30 deg"));
  RunResult run = test_run();
  run.model = m;
  EXPECT_THROW(evaluate_injury(run), InjuryInputError);
}

TEST(InjuryInput, Defaults) {
  const AngleLimits stiff = default_angle_limits(false);
  const AngleLimits flex = default_angle_limits(true);
  const InjuryTolerances t;  // model.h defaults = the stiff torso of Table 7
  EXPECT_EQ(stiff.lower, t.angle_lower);
  EXPECT_EQ(stiff.upper, t.angle_upper);
  EXPECT_DOUBLE_EQ(flex.lower[0][1], -100.0);  // neck pitch, flexible [[-100.]]
  EXPECT_DOUBLE_EQ(flex.upper[1][1], 50.0);    // hip pitch, flexible [[50.]]
  Model m = test_model();
  m.belts[3].tolerance = 0.0;
  EXPECT_DOUBLE_EQ(combined_belt_tolerance(m, 0), 1800.0);
  EXPECT_DOUBLE_EQ(combined_belt_tolerance(m, 1), 5000.0);
  m.belts[0].tolerance = 1000.0;
  m.belts[1].tolerance = 1200.0;
  EXPECT_DOUBLE_EQ(combined_belt_tolerance(m, 0), 2200.0);
}

// The 1971 STASH accumulated the index from the head A-P component (XHPP); the test run's head
// moves only sideways, so that index is 0 while the resultant's is the triangles' (see above).
TEST(InjuryQuantities, SeverityIndexFromTheAnteriorPosteriorComponent) {
  const RunResult run = test_run();
  InjuryOptions o;
  o.severity_from_resultant = false;
  EXPECT_DOUBLE_EQ(evaluate_injury(run, o).severity_index, 0.0);
  EXPECT_GT(evaluate_injury(run).severity_index, 200.0);
}

TEST(InjuryQuantities, HeadPitchIsTheEulerPitchAccelerationOrTheBodyAxisOne) {
  // Euler pitch acceleration 3000 rad/s^2 at 20 ms (10-30 ms); about j2 2400 rad/s^2 (as when the
  // head also yaws and rolls). Tolerance 2000 rad/s^2 = 114591.6 deg/s^2 in magnitude.
  RunResult run = test_run();
  for (auto& s : run.steps) {
    s.head_angle_accelerations = Vec3(0.0, tri(s.time, 0.010, 0.020, 0.030, 3000.0), 0.0);
    s.head_angular_acceleration_b = Vec3(0.0, tri(s.time, 0.010, 0.020, 0.030, 2400.0), 0.0);
  }
  InjuryOptions o;
  const InjuryReport er = evaluate_injury(run, o);
  const ToleranceCheck* euler = find(er, "HEAD PITCH ACCELERATION");
  ASSERT_NE(euler, nullptr);
  ASSERT_EQ(euler->excursions.size(), 1u);
  EXPECT_NEAR(euler->excursions[0].peak, 3000.0 / kDegree, 1e-6);
  // beyond 2000 for the middle third of the triangle: 0.010 s x (1 - 2000/3000) x 2
  EXPECT_NEAR(euler->excursions[0].duration(), 0.020 / 3.0, 1e-12);
  o.head_pitch = HeadPitch::BodyAxis;
  const InjuryReport br = evaluate_injury(run, o);
  const ToleranceCheck* body = find(br, "HEAD PITCH ACCELERATION");
  ASSERT_NE(body, nullptr);
  ASSERT_EQ(body->excursions.size(), 1u);
  EXPECT_NEAR(body->excursions[0].peak, 2400.0 / kDegree, 1e-6);
  EXPECT_NEAR(body->excursions[0].duration(), 0.020 * (1.0 - 2000.0 / 2400.0), 1e-12);
  // the modern page's rotational peak is the resultant of the body-axis one
  o.head_cfc = 0;
  bool found = false;
  for (const auto& c : evaluate_injury(run, o).modern)
    if (c.name == "HEAD ANGULAR ACCEL PEAK") {
      found = true;
      EXPECT_NEAR(c.value, 2400.0, 1e-9);
      EXPECT_NEAR(c.t1, 0.020, 1e-12);
      EXPECT_EQ(c.unit, "RAD/SEC**2");
    }
  EXPECT_TRUE(found);
}
