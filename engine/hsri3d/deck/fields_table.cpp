// The table of card fields (Table 7 of the report), card by card: deck/fields.h says what
// each entry holds. Written in the order a scenario is written (and a deck made from it).

#include "hsri3d/deck/fields_table.h"

#include <cmath>
#include <vector>

#include "hsri3d/deck/fields.h"

namespace hsri3d::deck_detail {

namespace {

using R = FieldRange;

// Shorthands for the table below.
FieldSpec num(int n, const char* key, const char* meaning, const char* unit, R range = R::Any,
              double fallback = 0.0) {
  FieldSpec f;
  f.number = n;
  f.key = key;
  f.meaning = meaning;
  f.unit = unit;
  f.range = range;
  f.fallback = fallback;
  return f;
}
FieldSpec whole(int n, const char* key, const char* meaning, int lo, int hi, const char* choices,
                double fallback = 0.0) {
  FieldSpec f = num(n, key, meaning, "", R::Whole, fallback);
  f.lo = lo;
  f.hi = hi;
  f.choices = choices;
  return f;
}
// Field 1 selecting the object: a whole number lo..hi; `note` says where the limit comes from.
FieldSpec id(int n, const char* meaning, int lo, int hi, const char* note) {
  FieldSpec f = num(n, "", meaning, "", R::Identifier);
  f.lo = lo;
  f.hi = hi;
  f.note = note;
  return f;
}
// A field read as zero/non-zero (Switch) or by its sign (Sign, NonZero), named in a scenario.
FieldSpec read_by(R range, int n, const char* key, const char* meaning, const char* choices,
                  double fallback = 0.0) {
  FieldSpec f = num(n, key, meaning, "", range, fallback);
  f.choices = choices;
  return f;
}
// A pitch angle: Table 7, it "may not be exactly ninety degrees in magnitude" (the Euler angle
// rates of (2.3.5) are singular there).
FieldSpec pitch(int n, const char* key, const char* meaning) {
  FieldSpec f = num(n, key, meaning, "deg", R::Pitch);
  f.note = "Table 7: the Euler angle rates are singular there; e.g. 89.99";
  return f;
}
FieldSpec text(int n, const char* key, const char* meaning) {
  return num(n, key, meaning, "", R::Text);
}
const char* const kEllipsoidLimit = "the 1971 model has 10 ellipsoids";
const char* const kContactLimit = "the 1971 model has 25 contact surfaces";
// The number of a contact or an ellipsoid; lo 0 where 0 means none.
FieldSpec ref(int n, const char* key, const char* meaning, const char* to, int lo) {
  const bool contacts = to[0] == 'c';
  FieldSpec f = whole(n, key, meaning, lo, contacts ? kMaxContacts : kMaxEllipsoids, "");
  f.refers_to = to;
  f.note = contacts ? kContactLimit : kEllipsoidLimit;
  return f;
}

CardSpec card(char letter, CardKind kind, const char* variant, const char* object,
              const char* names, const char* summary, std::vector<FieldSpec> fields) {
  CardSpec c;
  c.letter = letter;
  c.kind = kind;
  c.variant = variant;
  c.object = object;
  c.names = names;
  c.summary = summary;
  c.fields = std::move(fields);
  return c;
}

const char* const kSegmentNumber =
    "body segment number (1 torso, 2 head, 3 legs; negative: fields 3-5 are body dimensions)";
const char* const kSegmentNames = "torso|head|legs";
const char* const kJointLimit = "the 1971 model has two joints";
const char* const kBeltLimit = "the 1971 model has four belt segments";
const char* const kJoints = "neck|hip";
const char* const kBelts = "left_shoulder|right_shoulder|left_lap|right_lap";
const char* const kPulses = "x|y|z|yaw|pitch|roll";

// The occupant: title (V), segments (A), ellipsoids (B), joints (C, D), initial conditions (E-I).
void occupant_cards(std::vector<CardSpec>& s) {
  using K = CardKind;
  s.push_back(card('V', K::Title, "", "", "", "title of the run (V card and its title card)",
                   {text(1, "title", "run title")}));
  for (const char* variant : {"inertia", "dimensions"}) {
    const bool dims = variant[0] == 'd';
    s.push_back(card(
        'A', K::Standard, variant, "segments.{}", kSegmentNames,
        dims ? "a body segment: mass, body dimensions (the program computes the moments of "
               "inertia), joint distances"
             : "a body segment: mass, principal moments of inertia, joint distances",
        {id(1, kSegmentNumber, 1, kSegments, "the 1971 model has three segments"),
         num(2, "mass", "mass, lb s^2/in", "lb s^2/in", R::Positive),
         num(3, dims ? "dimensions[0]" : "inertia[0]",
             "moment of inertia about i, lb in s^2 (or thickness t, in)", dims ? "in" : "lb in s^2",
             R::Positive),
         num(4, dims ? "dimensions[1]" : "inertia[1]",
             "moment of inertia about j, lb in s^2 (or length h, in)", dims ? "in" : "lb in s^2",
             R::Positive),
         num(5, dims ? "dimensions[2]" : "inertia[2]",
             "moment of inertia about k, lb in s^2 (or width w, in)", dims ? "in" : "lb in s^2",
             R::Positive),
         num(6, "lower_joint", "distance from c.g. to lower joint, in", "in", R::NonNegative),
         num(7, "upper_joint", "distance from c.g. to upper joint, in", "in", R::NonNegative)}));
  }
  s.push_back(card('B', K::Standard, "", "ellipsoids.{}", "",
                   "a contact ellipsoid fixed in a body segment, axes parallel to the segment's",
                   {id(1, "ellipsoid number", 1, kMaxEllipsoids, kEllipsoidLimit),
                    whole(2, "segment", "body segment number (0 removes the ellipsoid)", 0, 3,
                          "removed=0|torso=1|head=2|legs=3"),
                    num(3, "center[0]", "center x in the segment system, in", "in"),
                    num(4, "center[1]", "center y in the segment system, in", "in"),
                    num(5, "center[2]", "center z in the segment system, in", "in"),
                    num(6, "semiaxes[0]", "semiaxis a along i, in", "in", R::Positive),
                    num(7, "semiaxes[1]", "semiaxis b along j, in", "in", R::Positive),
                    num(8, "semiaxes[2]", "semiaxis c along k, in", "in", R::Positive)}));
  s.push_back(card('B', K::EllipsoidName, "", "ellipsoids.{}", "", "the ellipsoid's name card",
                   {text(1, "label", "ellipsoid name")}));
  s.push_back(card(
      'C', K::Standard, "", "joints.{}", kJoints, "a joint's yaw and roll springs, stops, damping",
      {id(1, "joint index (1 neck, 2 hip)", 1, 2, kJointLimit),
       num(2, "yaw.spring", "yaw elastic constant, in lb/rad", "in lb/rad", R::NonNegative),
       num(3, "yaw.stop_spring", "yaw stop elastic constant, in lb/rad", "in lb/rad",
           R::NonNegative),
       num(4, "yaw.stop_angle", "yaw stop angle, deg", "deg", R::NonNegative),
       num(5, "roll.spring", "roll elastic constant, in lb/rad", "in lb/rad", R::NonNegative),
       num(6, "roll.stop_spring", "roll stop elastic constant, in lb/rad", "in lb/rad",
           R::NonNegative),
       num(7, "roll.stop_angle", "roll stop angle, deg", "deg", R::NonNegative),
       num(8, "yaw.damping", "yaw damping coefficient, in lb s/rad", "in lb s/rad",
           R::NonNegative)}));
  s.push_back(card(
      'D', K::Standard, "", "joints.{}", kJoints, "a joint's pitch spring, stops and damping",
      {id(1, "joint index (1 neck, 2 hip)", 1, 2, kJointLimit),
       num(2, "pitch.spring", "pitch elastic constant, in lb/rad", "in lb/rad", R::NonNegative),
       num(3, "pitch.upper_stop_spring", "upper pitch stop elastic constant, in lb/rad",
           "in lb/rad", R::NonNegative),
       num(4, "pitch.upper_stop_angle", "upper pitch stop angle, deg", "deg"),
       num(5, "pitch.lower_stop_spring", "lower pitch stop elastic constant, in lb/rad",
           "in lb/rad", R::NonNegative),
       num(6, "pitch.lower_stop_angle", "lower pitch stop angle, deg", "deg"),
       num(7, "pitch.damping", "pitch damping coefficient, in lb s/rad", "in lb s/rad",
           R::NonNegative),
       num(8, "roll.damping", "roll damping coefficient, in lb s/rad", "in lb s/rad",
           R::NonNegative)}));
  s.push_back(card('E', K::Standard, "", "initial", "", "initial torso position and velocity",
                   {num(1, "torso.position[0]", "initial torso x, in", "in"),
                    num(2, "torso.velocity[0]", "initial torso x velocity, in/s", "in/s"),
                    num(3, "torso.position[1]", "initial torso y, in", "in"),
                    num(4, "torso.velocity[1]", "initial torso y velocity, in/s", "in/s"),
                    num(5, "torso.position[2]", "initial torso z, in", "in"),
                    num(6, "torso.velocity[2]", "initial torso z velocity, in/s", "in/s"),
                    num(7, "torso.angles[0]", "initial torso yaw, deg", "deg"),
                    num(8, "torso.rates[0]", "initial torso yaw rate, deg/s", "deg/s")}));
  s.push_back(card('F', K::Standard, "", "initial", "", "initial torso and head angles",
                   {pitch(1, "torso.angles[1]", "initial torso pitch, deg"),
                    num(2, "torso.rates[1]", "initial torso pitch rate, deg/s", "deg/s"),
                    num(3, "torso.angles[2]", "initial torso roll, deg", "deg"),
                    num(4, "torso.rates[2]", "initial torso roll rate, deg/s", "deg/s"),
                    num(5, "head.angles[0]", "initial head yaw, deg", "deg"),
                    num(6, "head.rates[0]", "initial head yaw rate, deg/s", "deg/s"),
                    pitch(7, "head.angles[1]", "initial head pitch, deg"),
                    num(8, "head.rates[1]", "initial head pitch rate, deg/s", "deg/s")}));
  s.push_back(card('G', K::Standard, "", "initial", "", "initial head and legs angles",
                   {num(1, "head.angles[2]", "initial head roll, deg", "deg"),
                    num(2, "head.rates[2]", "initial head roll rate, deg/s", "deg/s"),
                    num(3, "legs.angles[0]", "initial legs yaw, deg", "deg"),
                    num(4, "legs.rates[0]", "initial legs yaw rate, deg/s", "deg/s"),
                    pitch(5, "legs.angles[1]", "initial legs pitch, deg"),
                    num(6, "legs.rates[1]", "initial legs pitch rate, deg/s", "deg/s"),
                    num(7, "legs.angles[2]", "initial legs roll, deg", "deg"),
                    num(8, "legs.rates[2]", "initial legs roll rate, deg/s", "deg/s")}));
  s.push_back(card('H', K::Standard, "", "initial", "", "initial vehicle position and velocity",
                   {num(1, "vehicle.position[0]", "initial vehicle x, in", "in"),
                    num(2, "vehicle.velocity[0]", "initial vehicle x velocity, in/s", "in/s"),
                    num(3, "vehicle.position[1]", "initial vehicle y, in", "in"),
                    num(4, "vehicle.velocity[1]", "initial vehicle y velocity, in/s", "in/s"),
                    num(5, "vehicle.position[2]", "initial vehicle z, in", "in"),
                    num(6, "vehicle.velocity[2]", "initial vehicle z velocity, in/s", "in/s")}));
  s.push_back(card('I', K::Standard, "", "initial", "", "initial vehicle angles and rates",
                   {num(1, "vehicle.angles[0]", "initial vehicle yaw, deg", "deg"),
                    num(2, "vehicle.rates[0]", "initial vehicle yaw rate, deg/s", "deg/s"),
                    pitch(3, "vehicle.angles[1]", "initial vehicle pitch, deg"),
                    num(4, "vehicle.rates[1]", "initial vehicle pitch rate, deg/s", "deg/s"),
                    num(5, "vehicle.angles[2]", "initial vehicle roll, deg", "deg"),
                    num(6, "vehicle.rates[2]", "initial vehicle roll rate, deg/s", "deg/s")}));
}

// Contact surfaces (J), designations (K), belt segments (L, M).
void contact_and_belt_cards(std::vector<CardSpec>& s) {
  using K = CardKind;
  s.push_back(card(
      'J', K::Standard, "", "contacts.{}", "",
      "a contact surface (parallelogram) attached to the vehicle and its load-deflection law",
      {id(1, "contact number", 1, kMaxContacts, kContactLimit),
       [] {
         FieldSpec f = whole(2, "", "number of time points (0 removes the contact)", 0,
                             kMaxContactTimePoints, "");
         f.note = "Table 7: 300 time points at most";
         return f;
       }(),
       read_by(R::NonZero, 3, "origin", "side of the origin (negative: behind, positive: in front)",
               "behind=-1|in_front=1", -1),
       num(4, "k1", "linear elastic coefficient k1, lb/in", "lb/in"),
       num(5, "k2", "quadratic elastic coefficient k2, lb/in^2", "lb/in^2"),
       num(6, "k3", "cubic elastic coefficient k3, lb/in^3", "lb/in^3"),
       num(7, "damping", "linear damping coefficient, lb s/in", "lb s/in", R::NonNegative),
       num(8, "penetration_limit", "penetration limit, in", "in", R::NonNegative)}));
  s.push_back(card(
      'J', K::ContactName, "", "contacts.{}", "",
      "the contact's name card: name, edge constant, saturation",
      {text(1, "label", "contact name"),
       [] {
         FieldSpec f = num(2, "edge_constant", "edge constant lambda", "", R::AboveAtMost, 0.5);
         f.lo = 0.0;
         f.hi = 0.5;
         f.note = "equation 2.5.2";
         return f;
       }(),
       num(3, "saturation_force", "maximum force Fmax, lb (0: no saturation)", "lb",
           R::NonNegative),
       num(4, "unloading_slope", "saturation unloading slope D, lb/in", "lb/in", R::NonNegative)}));
  s.push_back(card(
      'J', K::ContactTimePoint, "", "contacts.{}.corners[#]", "",
      "one time point of the contact's three corners, vehicle components",
      {num(1, "time", "time, s", "s", R::NonNegative),
       num(2, "middle[0]", "corner 1 (middle) x, in", "in"),
       num(3, "middle[1]", "corner 1 (middle) y, in", "in"),
       num(4, "middle[2]", "corner 1 (middle) z, in", "in"),
       num(5, "second[0]", "corner 2 x, in", "in"), num(6, "second[1]", "corner 2 y, in", "in"),
       num(7, "second[2]", "corner 2 z, in", "in"), num(8, "third[0]", "corner 3 x, in", "in"),
       num(9, "third[1]", "corner 3 y, in", "in"), num(10, "third[2]", "corner 3 z, in", "in")}));
  s.push_back(
      card('K', K::Standard, "full", "injury.designations", "",
           "which contacts and ellipsoids the injury data reads (seat, chest, knee, forward)",
           {ref(1, "seat_back", "seat back contact number", "contacts", 0),
            ref(2, "seat_cushion", "seat cushion contact number", "contacts", 0),
            ref(3, "chest", "chest ellipsoid number", "ellipsoids", 0),
            ref(4, "knee", "knee ellipsoid number", "ellipsoids", 0),
            ref(5, "forward_structure[0]", "forward structure contact number", "contacts", 0),
            ref(6, "forward_structure[1]", "forward structure contact number", "contacts", 0),
            ref(7, "forward_structure[2]", "forward structure contact number", "contacts", 0),
            ref(8, "forward_structure[3]", "forward structure contact number", "contacts", 0)}));
  {
    std::vector<FieldSpec> f{num(1, "", "seat back contact number (0: this form)", "")};
    static const char* keys[] = {"forward_structure[0]", "forward_structure[1]",
                                 "forward_structure[2]", "forward_structure[3]",
                                 "forward_structure[4]", "forward_structure[5]",
                                 "forward_structure[6]"};
    for (int n = 2; n <= 8; ++n)
      f.push_back(ref(n, keys[n - 2], "forward structure contact number", "contacts", 0));
    s.push_back(card('K', K::Standard, "forward", "injury.designations", "",
                     "forward structure contacts only (K field 1 = 0)", std::move(f)));
  }
  s.push_back(card(
      'L', K::Standard, "", "belts.{}", kBelts, "a belt segment's anchor and attachment points",
      {id(1, "belt segment index (1 left shoulder, 2 right shoulder, 3 left lap, 4 right lap)", 1,
          kBeltSegments, kBeltLimit),
       num(2, "anchor[0]", "anchor x in the vehicle, in", "in"),
       num(3, "anchor[1]", "anchor y in the vehicle, in", "in"),
       num(4, "anchor[2]", "anchor z in the vehicle, in", "in"),
       num(5, "attachment[0]", "attachment x on the torso, in", "in"),
       num(6, "attachment[1]", "attachment y on the torso, in", "in"),
       num(7, "attachment[2]", "attachment z on the torso, in", "in"),
       num(8, "", "saturation switch (non-zero: a saturation card follows)", "", R::Switch)}));
  s.push_back(
      card('L', K::BeltSaturation, "", "belts.{}", kBelts,
           "the belt segment's saturation card (when L field 8 is non-zero)",
           {num(1, "saturation_force", "maximum force Fmax, lb", "lb", R::NonNegative),
            num(2, "unloading_slope", "unloading slope D, lb/in", "lb/in", R::NonNegative)}));
  s.push_back(
      card('M', K::Standard, "", "belts.{}", kBelts,
           "a belt segment's load-deflection law, slack, use and injury tolerance",
           {id(1, "belt segment index (1-4)", 1, kBeltSegments, kBeltLimit),
            num(2, "k1", "linear spring coefficient, lb/in", "lb/in"),
            num(3, "k2", "quadratic spring coefficient, lb/in^2", "lb/in^2"),
            num(4, "k3", "cubic spring coefficient, lb/in^3", "lb/in^3"),
            num(5, "damping", "linear damping coefficient, lb s/in", "lb s/in", R::NonNegative),
            num(6, "slack", "slack at t=0, in (negative preloads)", "in"),
            read_by(R::Switch, 7, "unused", "unused switch (0 used, non-zero not used)",
                    "false=0|true=1"),
            num(8, "injury_tolerance", "injury tolerance, lb", "lb", R::NonNegative)}));
  // N: tables 1-3 linear (g), 4-6 angular (deg/s^2); points as [time, value].
}

// The vehicle's pulses (N, O, U) and the debug words (O, P).
void table_cards(std::vector<CardSpec>& s) {
  using K = CardKind;
  for (const char* variant : {"linear", "angular"}) {
    const bool linear = variant[0] == 'l';
    s.push_back(card('N', K::Standard, variant, "vehicle.pulses.{}", kPulses,
                     linear ? "one point of a linear vehicle acceleration pulse (tables 1-3)"
                            : "one point of an angular vehicle acceleration pulse (tables 4-6)",
                     {id(1, "acceleration table number (1-6)", 1, 6,
                         "tables 1-6 are the vehicle's pulses, 7 its debug words"),
                      num(2, "points[#][0]", "time, s", "s", R::NonNegative),
                      num(3, "points[#][1]", "acceleration, g (tables 1-3) or deg/s^2 (tables 4-6)",
                          linear ? "g" : "deg/s^2")}));
  }
  s.push_back(card('O', K::Standard, "pulse", "vehicle.pulses.{}", kPulses,
                   "deletes the points of a pulse in a closed time range (later decks)",
                   {id(1, "table number (1-6 acceleration, 7 debug words)", 1, 7,
                       "the 1971 model has seven tables"),
                    num(2, "delete[#][0]", "lowest time to delete, s", "s"),
                    num(3, "delete[#][1]", "highest time to delete, s", "s")}));
  s.push_back(card('O', K::Standard, "debug", "output.debug", "",
                   "deletes debug words in a closed time range (O card, table 7)",
                   {id(1, "table number (1-6 acceleration, 7 debug words)", 1, 7,
                       "the 1971 model has seven tables"),
                    num(2, "delete[#][0]", "lowest time to delete, s", "s"),
                    num(3, "delete[#][1]", "highest time to delete, s", "s")}));
  s.push_back(
      card('P', K::DebugWord, "", "output.debug.words[#]", "",
           "a debug control word taking effect at its time (P card, report 4.3)",
           {num(2, "time", "effective time, s (negative ends the sequence)", "s", R::NonNegative),
            text(3, "word", "8-digit hexadecimal debug control word")}));
  s.push_back(
      card('U', K::Standard, "", "vehicle.pulses", "", "multipliers of the six pulses (U card)",
           {num(1, "x.multiplier", "X acceleration table multiplier", "", R::Any, 1.0),
            num(2, "y.multiplier", "Y acceleration table multiplier", "", R::Any, 1.0),
            num(3, "z.multiplier", "Z acceleration table multiplier", "", R::Any, 1.0),
            num(4, "yaw.multiplier", "yaw acceleration table multiplier", "", R::Any, 1.0),
            num(5, "pitch.multiplier", "pitch acceleration table multiplier", "", R::Any, 1.0),
            num(6, "roll.multiplier", "roll acceleration table multiplier", "", R::Any, 1.0)}));
}

// Integration and run controls (R, S, T).
void control_cards(std::vector<CardSpec>& s) {
  using K = CardKind;
  s.push_back(card(
      'R', K::Standard, "", "", "", "integration controls and recording (R card, report 4.4)",
      {num(1, "integration.max_step", "maximum integration time step, s", "s", R::Positive, 0.0005),
       num(2, "output.print_step", "print time step, s", "s", R::Positive, 0.005),
       whole(3, "integration.starter",
             "starting method (0 Euler, 1 modified Runge-Kutta, 2 Runge-Kutta)", 0, 2,
             "euler=0|modified_runge_kutta=1|runge_kutta=2", 1),
       whole(4, "integration.predictor_corrector",
             "predictor-corrector (0 Adams-Moulton, 1 Milne-Hamming)", 0, 1,
             "adams_moulton=0|milne_hamming=1", 1),
       num(5, "integration.acceleration_minimum", "acceleration minimum magnitude", "",
           R::NonNegative),
       whole(6, "output.recording", "recording control (0 none, 1 movie, 2 summary, 3 both)", 0, 3,
             "none=0|movie=1|summary=2|both=3"),
       num(7, "integration.velocity_change_limit", "velocity change limit", "", R::NonNegative),
       num(8, "integration.extrapolation_change_limit", "extrapolation change limit", "",
           R::NonNegative)}));
  s.push_back(card(
      'S', K::Standard, "", "integration", "",
      "convergence, time epsilon, subdivisions, time limit (S card, report 4.4)",
      {num(1, "velocity_convergence", "velocity convergence parameter", "", R::Positive, 0.005),
       num(2, "time_epsilon", "time epsilon, s", "s", R::NonNegative, 1e-6),
       whole(3, "max_subdivisions", "maximum number of subdivisions of the maximum step", 0,
             kMaxSubdivisions, "", 10),
       num(4, "execution_time_limit", "execution time limit, min", "min", R::NonNegative)}));
  {
    std::vector<FieldSpec> f;
    static const char* keys[] = {"weights[0]", "weights[1]", "weights[2]",  "weights[3]",
                                 "weights[4]", "weights[5]", "weights[6]",  "weights[7]",
                                 "weights[8]", "weights[9]", "weights[10]", "weights[11]"};
    for (int n = 1; n <= 12; ++n)
      f.push_back(num(n, keys[n - 1], "relative weight of a generalized coordinate", "",
                      R::NonNegative, 1.0));
    s.push_back(card('S', K::Weights, "", "integration", "",
                     "relative weights of the twelve generalized coordinates (S weights card)",
                     std::move(f)));
  }
  s.push_back(
      card('T', K::Standard, "", "", "", "run length, gravity and print switches (T card)",
           {num(1, "run.duration", "length of simulation T_max, s", "s", R::Positive),
            [] {
              // A value with its unit, or "standard" (negative on the card: 32.2 ft/s^2).
              FieldSpec g =
                  num(2, "run.gravity", "gravity, ft/s^2 (negative: 32.2)", "ft/s^2", R::Any, -1.0);
              g.choices = "standard=-1";
              return g;
            }(),
            read_by(R::Switch, 3, "output.list_input", "input listing switch (0 listed)",
                    "true=0|false=1"),
            whole(4, "output.summary_inhibition", "summary inhibition level (0-3)", 0, 3, ""),
            read_by(R::Switch, 5, "initial.frame",
                    "initial conditions switch (0 inertial, non-zero relative to the vehicle)",
                    "inertial=0|vehicle=1"),
            read_by(R::Switch, 6, "output.energy", "kinetic energy switch (non-zero printed)",
                    "false=0|true=1")}));
}

// Ellipsoid-contact pairs (W) and the injury input (X, Y).
void injury_cards(std::vector<CardSpec>& s) {
  using K = CardKind;
  s.push_back(
      card('W', K::Standard, "", "contact_pairs[#]", "",
           "an ellipsoid-contact pair whose interaction is inhibited or not printed (W card)",
           {ref(1, "ellipsoid", "ellipsoid number", "ellipsoids", 1),
            ref(2, "contact", "contact number", "contacts", 1),
            read_by(R::Sign, 3, "interaction",
                    "inhibition switch (negative no interaction, 0 remove, positive no printing)",
                    "none=-1|default=0|unprinted=1", -1)}));
  s.push_back(card(
      'X', K::Standard, "0", "injury.tolerances", "",
      "injury tolerances (X card form 0); 0 takes the report's default",
      {id(1, "tolerance specification index (0, 1 or 2)", 0, 2, "the X card has three forms"),
       num(2, "severity_index", "severity index limit", "", R::NonNegative),
       num(3, "pitch_concussion", "pitch concussion limit, rad/s^2", "rad/s^2", R::NonNegative),
       num(4, "head_side_acceleration", "head side acceleration limit, g", "g", R::NonNegative),
       num(5, "chest_force", "chest force limit, lb", "lb", R::NonNegative),
       num(6, "knee_force", "knee force limit, lb", "lb", R::NonNegative),
       num(7, "chest_ap_acceleration", "forward chest acceleration limit, g", "g", R::NonNegative),
       num(8, "chest_si_acceleration", "chest superior-inferior acceleration limit, g", "g",
           R::NonNegative)}));
  {
    // What a zero or blank field of form 0 stands for (Table 7).
    const double defaults[7] = {1000, 2000, 46, 1800, 1500, 45, 25};
    for (FieldSpec& f : s.back().fields)
      if (f.number >= 2) f.zero_takes = defaults[f.number - 2];
  }
  // X forms 1 and 2: the lower and upper joint angle limits, neck then hip, yaw, pitch, roll.
  for (const char* form : {"1", "2"}) {
    const bool lower = form[0] == '1';
    static const char* keys[2][6] = {{"lower.neck[0]", "lower.neck[1]", "lower.neck[2]",
                                      "lower.hip[0]", "lower.hip[1]", "lower.hip[2]"},
                                     {"upper.neck[0]", "upper.neck[1]", "upper.neck[2]",
                                      "upper.hip[0]", "upper.hip[1]", "upper.hip[2]"}};
    static const char* meanings[2][6] = {
        {"neck yaw lower limit, deg", "neck pitch lower limit, deg", "neck roll lower limit, deg",
         "hip yaw lower limit, deg", "hip pitch lower limit, deg", "hip roll lower limit, deg"},
        {"neck yaw upper limit, deg", "neck pitch upper limit, deg", "neck roll upper limit, deg",
         "hip yaw upper limit, deg", "hip pitch upper limit, deg", "hip roll upper limit, deg"}};
    std::vector<FieldSpec> f{
        id(1, "tolerance specification index (0, 1 or 2)", 0, 2, "the X card has three forms")};
    for (int n = 2; n <= 7; ++n)
      f.push_back(num(n, keys[lower ? 0 : 1][n - 2], meanings[lower ? 0 : 1][n - 2], "deg"));
    if (lower)
      f.push_back(read_by(R::Switch, 8, "flexible_torso", "torso switch (0 stiff, 1 flexible)",
                          "false=0|true=1"));
    s.push_back(card('X', K::Standard, form, "injury.joint_limits", "",
                     lower
                         ? "lower joint angle limits (X card form 1); 0 takes the report's default"
                         : "upper joint angle limits (X card form 2); 0 takes the report's default",
                     std::move(f)));
  }
  s.push_back(
      card('Y', K::Standard, "", "injury", "", "probabilities of three events (Y card)",
           {num(1, "events[0].probability", "probability of event one", "", R::Probability),
            num(2, "events[1].probability", "probability of event two", "", R::Probability),
            num(3, "events[2].probability", "probability of event three", "", R::Probability)}));
  s.push_back(card(
      'Y', K::EventNames, "", "injury", "", "names of the three events",
      {text(1, "events[0].name", "name of event 1"), text(2, "events[1].name", "name of event 2"),
       text(3, "events[2].name", "name of event 3")}));
}

}  // namespace

std::vector<CardSpec> make_card_specs() {
  std::vector<CardSpec> s;
  occupant_cards(s);
  contact_and_belt_cards(s);
  table_cards(s);
  control_cards(s);
  injury_cards(s);
  return s;
}

}  // namespace hsri3d::deck_detail
