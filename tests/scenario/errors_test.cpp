// A bad scenario: every problem of the file in one pass, each with file:line:column, key path,
// the field's meaning, what was expected and what was found; did-you-mean for near misses; the
// deck compiler's own range checks; nothing runs (exit code 2).

#include <gtest/gtest.h>

#include "hsri3d/scenario/scenario.h"
#include "run_command.h"

namespace hsri3d {
namespace {

const char* const kBadMessages =
    "bad.yaml:4:17: error: segments.torso.mass (mass, lb s^2/in): expected a mass in lb s^2/in, "
    "lbf s^2/in, kg, found \"0.234\" without a unit\n"
    "bad.yaml:8:41: error: segments.legs.inertia: expected a list of 3 values, found 2\n"
    "bad.yaml:9:45: error: segments.legs.upper_joint (distance from c.g. to upper joint, in): "
    "expected a length in in, m, mm, cm, ft, found \"11.75 kg\"\n"
    "bad.yaml:10:3: error: segments.arm: the 1971 model has three segments (torso, head, legs); "
    "found \"arm\"\n"
    "bad.yaml:13:5: warning: card L: belt segment 1 (LEFT SHOULDER) has an L card but no M card: "
    "its spring constants are zero\n"
    "bad.yaml:15:5: error: belts.left_shoulder.slak: unknown key (did you mean slack?)\n"
    "bad.yaml:16:14: error: belts.left_shoulder.damping (linear damping coefficient, lb s/in): "
    "must not be negative, found -1.\n"
    "bad.yaml:19:13: error: contacts.seat.origin (side of the origin (negative: behind, positive: "
    "in front)): expected behind or in_front, found \"sideways\"\n"
    "bad.yaml:25:3: error: vehicle.pulse: unknown key (did you mean pulses?)";

TEST(ScenarioErrors, EveryProblemOfTheFileInOnePass) {
  const std::string path = std::string(HSRI3D_SOURCE_DIR) + "/tests/fixtures/scenarios/bad.yaml";
  std::string out;
  const int code = test::run_command(
      "cd " + path.substr(0, path.rfind('/')) + " && " + HSRI3D_BINARY + " check bad.yaml 2>&1",
      out);
  EXPECT_EQ(code, 2);
  EXPECT_EQ(out,
            std::string("hsri3d: ") + kBadMessages + "\n8 error(s); no deck of bad.yaml can run\n");
  // Nothing runs on a bad file.
  EXPECT_EQ(test::run_command("cd " + path.substr(0, path.rfind('/')) + " && " + HSRI3D_BINARY +
                                  " run bad.yaml -o /nonexistent/dir 2>&1",
                              out),
            2);
}

// Every message of reading `text`, one a line (a file without segments also lacks its A cards).
std::string errors(const std::string& text) {
  try {
    read_scenario_text(text, "s.yaml");
  } catch (const DeckError& e) {
    return e.what();
  }
  return "no error";
}

bool has(const std::string& all, const std::string& line) {
  return ("\n" + all + "\n").find("\n" + line + "\n") != std::string::npos;
}

TEST(ScenarioErrors, MissingUnitsWrongQuantitiesAndYamlSyntax) {
  std::string e = errors("hsri3d_scenario: 1\nrun: {duration: 200 ms, gravity: 9.81 m/s}\n");
  EXPECT_TRUE(has(e,
                  "s.yaml:2:34: error: run.gravity (gravity, ft/s^2 (negative: 32.2)): expected an "
                  "acceleration in g, ft/s^2, in/s^2, m/s^2, found \"9.81 m/s\""))
      << e;
  e = errors("hsri3d_scenario: 2\n");
  EXPECT_TRUE(has(e,
                  "s.yaml:1:18: error: hsri3d_scenario: expected the format version 1, found "
                  "\"2\""))
      << e;
  e = errors("hsri3d_scenario: 1\nrun: [duration\n");
  EXPECT_EQ(e, "s.yaml:3:1: error: (yaml): end of sequence flow not found");
  // The deck compiler's own checks, spoken in the scenario's terms.
  e = errors(
      "hsri3d_scenario: 1\nintegration: {max_step: 0.001 s}\noutput: {print_step: 0.0015 s}\n"
      "run: {duration: 0.1 s}\n");
  EXPECT_TRUE(has(e,
                  "s.yaml:3:22: error: output.print_step (print time step, s): the print time step "
                  "must be an integral multiple of the maximum time step 0.001 s, found 0.0015 s"))
      << e;
}

// Keys given twice (YAML allows a key once a map), keys left out that a card needs, and values
// of the wrong shape: each at its line and column, with what was found.
TEST(ScenarioErrors, DuplicateAndMissingKeysAndWrongShapes) {
  const std::string e = errors(
      "hsri3d_scenario: 1\n"
      "segments:\n"
      "  torso: {mass: 0.234 lb s^2/in, inertia: [12.78 lb in s^2, 11.5 lb in s^2, 3.65 lb in "
      "s^2]}\n"
      "  head: {inertia: [0.3672 lb in s^2, 0.442 lb in s^2, 0.221 lb in s^2]}\n"
      "  legs: {mass: 0.13 lb s^2/in, mass: 0.14 lb s^2/in}\n"
      "output: {list_input: true}\n"
      "vehicle: {pulses: {x: {delete: [0.1 s], points: [0 s]}}}\n"
      "runs: 3\n");
  EXPECT_EQ(e,
            "s.yaml:1:1: error: run.duration (length of simulation T_max, s): missing: a value > 0 "
            "is needed\n"
            "s.yaml:4:9: error: segments.head.mass (mass, lb s^2/in): missing: a value > 0 is "
            "needed\n"
            "s.yaml:5:9: error: segments.legs.inertia (moment of inertia about i, lb in s^2 (or "
            "thickness t, in)): missing: a value > 0 is needed\n"
            "s.yaml:5:32: error: segments.legs.mass: duplicate key: given on line 5 already; a map "
            "holds each key once\n"
            "s.yaml:7:33: error: vehicle.pulses.x.delete[0]: expected [lowest time, highest time], "
            "found \"0.1 s\"\n"
            "s.yaml:7:50: error: vehicle.pulses.x.points[0] (acceleration, g (tables 1-3) or "
            "deg/s^2 (tables 4-6)): expected a point [time, value], found \"0 s\"\n"
            "s.yaml:8:7: error: runs: expected a list of runs, each with what it changes, found "
            "\"3\"");
}

// A scenario of a body the format can name but the 1971 model cannot compile: four segments,
// a shoulder joint, five belt segments. The format has no such limits (the JSON Schema takes
// any names); the 1971 model says what it has, at the key, with its line and column.
TEST(ScenarioErrors, FourSegmentsAreTheModelsLimitNotTheFormats) {
  const std::string text =
      "hsri3d_scenario: 1\n"
      "segments:\n"
      "  torso: {mass: 0.234 lb s^2/in, inertia: [12.78 lb in s^2, 11.5 lb in s^2, 3.65 lb in "
      "s^2]}\n"
      "  head: {parent: torso, joint: neck, mass: 0.0408 lb s^2/in, inertia: [0.3672 lb in s^2, "
      "0.442 lb in s^2, 0.221 lb in s^2]}\n"
      "  legs: {parent: torso, joint: hip, mass: 0.13 lb s^2/in, inertia: [1.572 lb in s^2, 2.59 "
      "lb in s^2, 3.54 lb in s^2]}\n"
      "  left_arm: {parent: torso, joint: left_shoulder, mass: 0.03 lb s^2/in}\n"
      "joints:\n"
      "  left_shoulder: {parent: torso, child: left_arm}\n"
      "belts:\n"
      "  lap_centre: {slack: 0 in}\n"
      "run: {duration: 0.1 s}\n";
  const std::string e = errors(text);
  EXPECT_EQ(e,
            "s.yaml:6:3: error: segments.left_arm: the 1971 model has three segments (torso, head, "
            "legs); found \"left_arm\"\n"
            "s.yaml:8:3: error: joints.left_shoulder: the 1971 model has two joints (neck, hip); "
            "found \"left_shoulder\"\n"
            "s.yaml:10:3: error: belts.lap_centre: the 1971 model has four belt segments "
            "(left_shoulder, right_shoulder, left_lap, right_lap); found \"lap_centre\"");
  // A near miss of one of the report's names is suggested.
  EXPECT_TRUE(has(errors("hsri3d_scenario: 1\nsegments:\n  tosro: {mass: 1 kg}\n"),
                  "s.yaml:3:3: error: segments.tosro: the 1971 model has three segments (torso, "
                  "head, legs); found \"tosro\" (did you mean torso?)"));
}

TEST(ScenarioErrors, TheReportsLimitsAreChecksOfThe1971Model) {
  std::string text = "hsri3d_scenario: 1\nellipsoids:\n";
  for (int i = 1; i <= 11; ++i)
    text += "  e" + std::to_string(i) +
            ": {segment: torso, center: [0 m, 0 m, 0 m], semiaxes: [0.1 m, 0.1 m, 0.1 m]}\n";
  try {
    read_scenario_text(text, "many.yaml");
    FAIL() << "eleven ellipsoids compiled";
  } catch (const DeckError& e) {
    EXPECT_TRUE(has(e.what(),
                    "many.yaml:13:8: error: ellipsoids.e11 (ellipsoid number): expected a whole "
                    "number 1-10 (the 1971 model has 10 ellipsoids), found 11."))
        << e.what();
  }
  // 26 contacts: the 26th is refused by the compiler at its key, the others are not.
  text = "hsri3d_scenario: 1\ncontacts:\n";
  for (int i = 1; i <= 26; ++i)
    text += "  c" + std::to_string(i) +
            ": {k1: 100 lb/in, corners: [{time: 0 s, middle: [0 in, 0 in, 0 in], second: [1 in, 0 "
            "in, 0 in], third: [0 in, 1 in, 0 in]}]}\n";
  const std::string all = errors(text);
  EXPECT_TRUE(has(all,
                  "s.yaml:28:8: error: contacts.c26 (contact number): expected a whole number 1-25 "
                  "(the 1971 model has 25 contact surfaces), found 26."))
      << all;
  EXPECT_EQ(all.find("contacts.c25"), std::string::npos) << all;
}

}  // namespace
}  // namespace hsri3d
