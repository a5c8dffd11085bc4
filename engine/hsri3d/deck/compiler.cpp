#include "hsri3d/deck/compiler.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "hsri3d/deck/body_dimensions.h"
#include "hsri3d/deck/number.h"
#include "hsri3d/deck/relative_initial.h"

namespace hsri3d {

namespace {

// Table 7, field by field, with units. Empty: the card has no such field.
const char* standard_meaning(char letter, int f) {
  static const char* const table[26][8] = {
      /*A*/ {"body segment number (1 torso, 2 head, 3 legs; negative: fields 3-5 are body "
             "dimensions)",
             "mass, lb s^2/in", "moment of inertia about i, lb in s^2 (or thickness t, in)",
             "moment of inertia about j, lb in s^2 (or length h, in)",
             "moment of inertia about k, lb in s^2 (or width w, in)",
             "distance from c.g. to lower joint, in", "distance from c.g. to upper joint, in", ""},
      /*B*/
      {"ellipsoid number", "body segment number (0 removes the ellipsoid)",
       "center x in the segment system, in", "center y in the segment system, in",
       "center z in the segment system, in", "semiaxis a along i, in", "semiaxis b along j, in",
       "semiaxis c along k, in"},
      /*C*/
      {"joint index (1 neck, 2 hip)", "yaw elastic constant, in lb/rad",
       "yaw stop elastic constant, in lb/rad", "yaw stop angle, deg",
       "roll elastic constant, in lb/rad", "roll stop elastic constant, in lb/rad",
       "roll stop angle, deg", "yaw damping coefficient, in lb s/rad"},
      /*D*/
      {"joint index (1 neck, 2 hip)", "pitch elastic constant, in lb/rad",
       "upper pitch stop elastic constant, in lb/rad", "upper pitch stop angle, deg",
       "lower pitch stop elastic constant, in lb/rad", "lower pitch stop angle, deg",
       "pitch damping coefficient, in lb s/rad", "roll damping coefficient, in lb s/rad"},
      /*E*/
      {"initial torso x, in", "initial torso x velocity, in/s", "initial torso y, in",
       "initial torso y velocity, in/s", "initial torso z, in", "initial torso z velocity, in/s",
       "initial torso yaw, deg", "initial torso yaw rate, deg/s"},
      /*F*/
      {"initial torso pitch, deg", "initial torso pitch rate, deg/s", "initial torso roll, deg",
       "initial torso roll rate, deg/s", "initial head yaw, deg", "initial head yaw rate, deg/s",
       "initial head pitch, deg", "initial head pitch rate, deg/s"},
      /*G*/
      {"initial head roll, deg", "initial head roll rate, deg/s", "initial legs yaw, deg",
       "initial legs yaw rate, deg/s", "initial legs pitch, deg", "initial legs pitch rate, deg/s",
       "initial legs roll, deg", "initial legs roll rate, deg/s"},
      /*H*/
      {"initial vehicle x, in", "initial vehicle x velocity, in/s", "initial vehicle y, in",
       "initial vehicle y velocity, in/s", "initial vehicle z, in",
       "initial vehicle z velocity, in/s", "", ""},
      /*I*/
      {"initial vehicle yaw, deg", "initial vehicle yaw rate, deg/s", "initial vehicle pitch, deg",
       "initial vehicle pitch rate, deg/s", "initial vehicle roll, deg",
       "initial vehicle roll rate, deg/s", "", ""},
      /*J*/
      {"contact number", "number of time points (0 removes the contact)",
       "side of the origin (negative: behind, positive: in front)",
       "linear elastic coefficient k1, lb/in", "quadratic elastic coefficient k2, lb/in^2",
       "cubic elastic coefficient k3, lb/in^3", "linear damping coefficient, lb s/in",
       "penetration limit, in"},
      /*K*/
      {"seat back contact number", "seat cushion contact number", "chest ellipsoid number",
       "knee ellipsoid number", "forward structure contact number",
       "forward structure contact number", "forward structure contact number",
       "forward structure contact number"},
      /*L*/
      {"belt segment index (1 left shoulder, 2 right shoulder, 3 left lap, 4 right lap)",
       "anchor x in the vehicle, in", "anchor y in the vehicle, in", "anchor z in the vehicle, in",
       "attachment x on the torso, in", "attachment y on the torso, in",
       "attachment z on the torso, in", "saturation switch (non-zero: a saturation card follows)"},
      /*M*/
      {"belt segment index (1-4)", "linear spring coefficient, lb/in",
       "quadratic spring coefficient, lb/in^2", "cubic spring coefficient, lb/in^3",
       "linear damping coefficient, lb s/in", "slack at t=0, in (negative preloads)",
       "unused switch (0 used, non-zero not used)", "injury tolerance, lb"},
      /*N*/
      {"acceleration table number (1-6)", "time, s",
       "acceleration, g (tables 1-3) or deg/s^2 (tables 4-6)", "", "", "", "", ""},
      /*O*/
      {"table number (1-6 acceleration, 7 debug words)", "lowest time to delete, s",
       "highest time to delete, s", "", "", "", "", ""},
      /*P*/ {"", "", "", "", "", "", "", ""},
      /*Q*/
      {"logical unit number", "lines to skip (negative: rewind first)", "", "", "", "", "", ""},
      /*R*/
      {"maximum integration time step, s", "print time step, s",
       "starting method (0 Euler, 1 modified Runge-Kutta, 2 Runge-Kutta)",
       "predictor-corrector (0 Adams-Moulton, 1 Milne-Hamming)", "acceleration minimum magnitude",
       "recording control (0 none, 1 movie, 2 summary, 3 both)", "velocity change limit",
       "extrapolation change limit"},
      /*S*/
      {"velocity convergence parameter", "time epsilon, s",
       "maximum number of subdivisions of the maximum step", "execution time limit, min", "", "",
       "", ""},
      /*T*/
      {"length of simulation T_max, s", "gravity, ft/s^2 (negative: 32.2)",
       "input listing switch (0 listed)", "summary inhibition level (0-3)",
       "initial conditions switch (0 inertial, non-zero relative to the vehicle)",
       "kinetic energy switch (non-zero printed)", "", ""},
      /*U*/
      {"X acceleration table multiplier", "Y acceleration table multiplier",
       "Z acceleration table multiplier", "yaw acceleration table multiplier",
       "pitch acceleration table multiplier", "roll acceleration table multiplier", "", ""},
      /*V*/ {"", "", "", "", "", "", "", ""},
      /*W*/
      {"ellipsoid number", "contact number",
       "inhibition switch (negative no interaction, 0 remove, positive no printing)", "", "", "",
       "", ""},
      /*X*/ {"tolerance specification index (0, 1 or 2)", "", "", "", "", "", "", ""},
      /*Y*/
      {"probability of event one", "probability of event two", "probability of event three", "", "",
       "", "", ""},
      /*Z*/ {"", "", "", "", "", "", "", ""},
  };
  if (letter < 'A' || letter > 'Z' || f < 1 || f > 8) return "";
  return table[letter - 'A'][f - 1];
}

const char* x_meaning(int form, int f) {
  static const char* const tol[] = {"severity index limit",
                                    "pitch concussion limit, rad/s^2",
                                    "head side acceleration limit, g",
                                    "chest force limit, lb",
                                    "knee force limit, lb",
                                    "forward chest acceleration limit, g",
                                    "chest superior-inferior acceleration limit, g"};
  static const char* const lower[] = {
      "neck yaw lower limit, deg",         "neck pitch lower limit, deg",
      "neck roll lower limit, deg",        "hip yaw lower limit, deg",
      "hip pitch lower limit, deg",        "hip roll lower limit, deg",
      "torso switch (0 stiff, 1 flexible)"};
  static const char* const upper[] = {"neck yaw upper limit, deg",
                                      "neck pitch upper limit, deg",
                                      "neck roll upper limit, deg",
                                      "hip yaw upper limit, deg",
                                      "hip pitch upper limit, deg",
                                      "hip roll upper limit, deg",
                                      ""};
  if (f < 2 || f > 8) return "";
  if (form == 0) return tol[f - 2];
  if (form == 1) return lower[f - 2];
  if (form == 2) return upper[f - 2];
  return "";
}

std::string fmt_number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

bool near_equal(double a, double b) {
  return std::fabs(a - b) <= 1e-12 * std::max({1.0, std::fabs(a), std::fabs(b)});
}

// The X card form 0 defaults (Table 7), in the order of fields 2-8.
constexpr double kToleranceDefaults[7] = {1000, 2000, 46, 1800, 1500, 45, 25};

}  // namespace

std::string field_meaning(const CardRecord& c, int f) {
  switch (c.kind) {
    case CardKind::Standard:
      if (c.letter == 'X' && f >= 2) {
        const CardField* f1 = c.field(1);
        const int form = f1 && f1->ok() ? static_cast<int>(f1->value) : -1;
        return x_meaning(form, f);
      }
      if (c.letter == 'K' && f >= 2) {
        const CardField* f1 = c.field(1);
        if (f1 && f1->ok() && f1->value == 0.0) return "forward structure contact number";
      }
      return standard_meaning(c.letter, f);
    case CardKind::Illegal:
      return "";
    case CardKind::EllipsoidName:
      return f == 1 ? "ellipsoid name" : "";
    case CardKind::ContactName: {
      static const char* const m[] = {"contact name", "edge constant lambda",
                                      "maximum force Fmax, lb (0: no saturation)",
                                      "saturation unloading slope D, lb/in"};
      return f >= 1 && f <= 4 ? m[f - 1] : "";
    }
    case CardKind::ContactTimePoint: {
      static const char* const m[] = {"time, s",
                                      "corner 1 (middle) x, in",
                                      "corner 1 (middle) y, in",
                                      "corner 1 (middle) z, in",
                                      "corner 2 x, in",
                                      "corner 2 y, in",
                                      "corner 2 z, in",
                                      "corner 3 x, in",
                                      "corner 3 y, in",
                                      "corner 3 z, in"};
      return f >= 1 && f <= 10 ? m[f - 1] : "";
    }
    case CardKind::BeltSaturation:
      return f == 1 ? "maximum force Fmax, lb" : f == 2 ? "unloading slope D, lb/in" : "";
    case CardKind::DebugWord:
      return f == 2   ? "effective time, s (negative ends the sequence)"
             : f == 3 ? "8-digit hexadecimal debug control word"
                      : "";
    case CardKind::Weights:
      return f >= 1 && f <= 12 ? "relative weight of generalized coordinate " + std::to_string(f)
                               : "";
    case CardKind::Title:
      return "run title";
    case CardKind::EventNames:
      return f >= 1 && f <= 3 ? "name of event " + std::to_string(f) : "";
  }
  return "";
}

void DeckCompiler::report(DeckDiagnostic::Severity s, const CardRecord& c, int field,
                          const std::string& message) {
  DeckDiagnostic d;
  d.severity = s;
  d.where = field > 0 ? c.location(field) : c.where;
  if (field == 0) d.where.column_begin = d.where.column_end = 0;
  d.card = c.letter;
  d.card_kind = card_kind_name(c.kind);
  d.field = field;
  if (field > 0) d.field_meaning = field_meaning(c, field);
  d.message = message;
  diagnostics_.add(std::move(d));
}

// Every numeric field that is not a number is an error (the 1971 program stopped on a FORTRAN
// read error); a number in a field the card does not use is ignored with a warning.
void DeckCompiler::check_numbers(const CardRecord& c, int used_fields) {
  if (c.damaged) return;  // the reader reported the line; its fields would only echo that
  for (const CardField& f : c.fields) {
    if (f.is_text) continue;
    if (!f.ok()) {
      error(c, f.number,
            f.problem + " in columns " + std::to_string(f.column_begin) + "-" +
                std::to_string(f.column_end));
    } else if (!f.blank && f.number > used_fields) {
      warning(c, f.number,
              std::string("card ") + c.letter + " does not use field " + std::to_string(f.number) +
                  "; its value " + f.trimmed() + " is ignored");
    }
  }
}

std::optional<double> DeckCompiler::number(const CardRecord& c, int field) const {
  const CardField* f = c.field(field);
  if (!f || !f->ok() || c.damaged) return std::nullopt;
  return f->value;
}

double DeckCompiler::value(const CardRecord& c, int field) const {
  return number(c, field).value_or(0.0);
}

std::optional<int> DeckCompiler::whole(const CardRecord& c, int field, int lo, int hi,
                                       const std::string& expected) {
  const auto v = number(c, field);
  if (!v) return std::nullopt;
  if (*v != std::floor(*v) || *v < lo || *v > hi) {
    const CardField* f = c.field(field);
    error(c, field, "expected " + expected + ", found " + (f->blank ? "a blank" : f->trimmed()));
    return std::nullopt;
  }
  return static_cast<int>(*v);
}

bool DeckCompiler::non_negative(const CardRecord& c, int field) {
  const auto v = number(c, field);
  if (v && *v < 0) {
    error(c, field, "must not be negative, found " + c.field(field)->trimmed());
    return false;
  }
  return v.has_value();
}

bool DeckCompiler::positive(const CardRecord& c, int field) {
  const auto v = number(c, field);
  if (v && *v <= 0) {
    const CardField* f = c.field(field);
    error(c, field,
          "must be positive, found " + (f->blank ? std::string("a blank") : f->trimmed()));
    return false;
  }
  return v.has_value();
}

void DeckCompiler::apply(const CardRecord& c) {
  if (c.kind != CardKind::Standard || c.letter == 'Q') return;
  if (cards_in_deck_++ == 0) deck_start_ = c.where;
  const int errors_before = diagnostics_.error_count();
  apply_card(c);
  bool special_damaged = false;
  for (const auto& s : c.special) special_damaged = special_damaged || s.damaged;
  if (diagnostics_.error_count() > errors_before || c.damaged || special_damaged) {
    const CardField* f1 = c.field(1);
    const bool whole_number = f1 && f1->ok() && !c.damaged && f1->value == std::floor(f1->value) &&
                              std::fabs(f1->value) < 1000;
    rejected_.insert({c.letter, whole_number ? static_cast<int>(std::fabs(f1->value)) : -1});
  }
}

void DeckCompiler::apply_card(const CardRecord& c) {
  switch (c.letter) {
    case 'A':
      card_a(c);
      break;
    case 'B':
      card_b(c);
      break;
    case 'C':
    case 'D':
      card_cd(c);
      break;
    case 'E':
    case 'F':
    case 'G':
    case 'H':
    case 'I':
      card_efghi(c);
      break;
    case 'J':
      card_j(c);
      break;
    case 'K':
      card_k(c);
      break;
    case 'L':
      card_l(c);
      break;
    case 'M':
      card_m(c);
      break;
    case 'N':
      card_n(c);
      break;
    case 'O':
      card_o(c);
      break;
    case 'P':
      card_p(c);
      break;
    case 'R':
      card_r(c);
      break;
    case 'S':
      card_s(c);
      break;
    case 'T':
      card_t(c);
      break;
    case 'U':
      card_u(c);
      break;
    case 'V':
      card_v(c);
      break;
    case 'W':
      card_w(c);
      break;
    case 'X':
      card_x(c);
      break;
    case 'Y':
      card_y(c);
      break;
    default:
      break;
  }
}

// A card: mass properties and joint distances of a body segment (Table 7, Figure 4).
void DeckCompiler::card_a(const CardRecord& c) {
  check_numbers(c, 7);
  const auto n = number(c, 1);
  if (!n) return;
  if (*n != std::floor(*n) || std::fabs(*n) < 1 || std::fabs(*n) > 3) {
    error(c, 1,
          "expected 1, 2 or 3 (negative when fields 3-5 are body dimensions), found " +
              c.field(1)->trimmed());
    return;
  }
  const int s = static_cast<int>(std::fabs(*n)) - 1;
  const bool dims = *n < 0;
  bool ok = positive(c, 2);
  for (int f = 3; f <= 5; ++f) ok = positive(c, f) && ok;
  ok = non_negative(c, 6) && ok;
  ok = non_negative(c, 7) && ok;
  if (!ok) return;
  SegmentProperties& p = state_.segments[s];
  p.mass = value(c, 2);
  p.inertia_from_dimensions = dims;
  if (dims) {
    p.dimensions = Vec3(value(c, 3), value(c, 4), value(c, 5));
    p.inertia = inertia_from_dimensions(static_cast<Segment>(s), p.mass, p.dimensions[0],
                                        p.dimensions[1], p.dimensions[2]);
  } else {
    p.dimensions = Vec3::Zero();
    p.inertia = Vec3(value(c, 3), value(c, 4), value(c, 5));
  }
  p.lower_joint = value(c, 6);
  p.upper_joint = value(c, 7);
  segment_given_[s] = true;
}

// B card and its name card: a contact ellipsoid (Table 7, Figure 9). Segment number 0 removes
// the ellipsoid; semiaxes all zero restore it as it was (Table 8).
void DeckCompiler::card_b(const CardRecord& c) {
  check_numbers(c, 8);
  for (const auto& s : c.special) check_numbers(s, 1);
  const auto m = whole(c, 1, 1, kMaxEllipsoids, "an ellipsoid number 1-10");
  const auto seg = whole(c, 2, 0, 3, "a body segment number 1-3 (0 removes the ellipsoid)");
  if (!m || !seg) return;
  Ellipsoid& e = state_.ellipsoids[*m - 1];
  if (*seg == 0) {
    if (!e.present)
      warning(c, 2, "ellipsoid " + std::to_string(*m) + " is not defined; nothing to remove");
    e.present = false;
    return;
  }
  const auto a = number(c, 6), b = number(c, 7), cc = number(c, 8);
  if (!a || !b || !cc) return;
  if (*a == 0 && *b == 0 && *cc == 0) {
    if (!ellipsoid_defined_[*m - 1]) {
      error(c, 6,
            "semiaxes all zero restore a removed ellipsoid, but ellipsoid " + std::to_string(*m) +
                " was never defined; give its semiaxes");
      return;
    }
    e.present = true;
    return;
  }
  bool ok = true;
  for (int f = 6; f <= 8; ++f) ok = positive(c, f) && ok;
  if (!ok) return;
  e.present = true;
  e.number = *m;
  e.segment = static_cast<Segment>(*seg - 1);
  e.center_b = Vec3(value(c, 3), value(c, 4), value(c, 5));
  e.semiaxes = Vec3(*a, *b, *cc);
  e.name = c.special.empty() ? "" : c.special[0].field(1)->trimmed();
  e.where = c.where;
  ellipsoid_defined_[*m - 1] = true;
}

// C and D cards: neck and hip joints (Table 7, Figure 13), angles in degrees on the cards.
void DeckCompiler::card_cd(const CardRecord& c) {
  check_numbers(c, 8);
  const auto j = whole(c, 1, 1, 2, "a joint index 1 (neck) or 2 (hip)");
  if (!j) return;
  bool ok = true;
  for (int f = 2; f <= 8; ++f) {
    const bool pitch_angle = c.letter == 'D' && (f == 4 || f == 6);
    if (!pitch_angle) ok = non_negative(c, f) && ok;
  }
  if (!ok) return;
  JointProperties& p = state_.joints[*j - 1];
  if (c.letter == 'C') {
    p.elastic[0] = value(c, 2);
    p.yaw_stop_k = value(c, 3);
    p.yaw_stop_angle = value(c, 4) * kDegree;
    p.elastic[2] = value(c, 5);
    p.roll_stop_k = value(c, 6);
    p.roll_stop_angle = value(c, 7) * kDegree;
    p.damping[0] = value(c, 8);
  } else {
    // The lower stop applies at minus D field 6 (Table 9 prints it as -70 for 70).
    if (value(c, 4) + value(c, 6) < 0) {
      error(c, 6,
            "the lower pitch stop (at minus this angle) lies above the upper stop (D field "
            "4): the stops overlap");
      return;
    }
    p.elastic[1] = value(c, 2);
    p.pitch_upper_stop_k = value(c, 3);
    p.pitch_upper_angle = value(c, 4) * kDegree;
    p.pitch_lower_stop_k = value(c, 5);
    p.pitch_lower_angle = value(c, 6) * kDegree;
    p.damping[1] = value(c, 7);
    p.damping[2] = value(c, 8);
  }
}

// E-I cards: initial conditions (Table 7). Distances in inches, angles in degrees.
void DeckCompiler::card_efghi(const CardRecord& c) {
  const int used = (c.letter == 'H' || c.letter == 'I') ? 6 : 8;
  check_numbers(c, used);
  // Each entry: where field f goes: a pointer into the InitialConditions and a unit factor.
  auto apply_to = [&](InitialConditions& ic) {
    auto set = [&](double& target, int f, double unit) {
      if (auto v = number(c, f)) target = *v * unit;
    };
    switch (c.letter) {
      case 'E':
        for (int k = 0; k < 3; ++k) {
          set(ic.torso_position[k], 1 + 2 * k, 1.0);
          set(ic.torso_velocity[k], 2 + 2 * k, 1.0);
        }
        set(ic.angles[0][0], 7, kDegree);
        set(ic.rates[0][0], 8, kDegree);
        break;
      case 'F':
        set(ic.angles[0][1], 1, kDegree);
        set(ic.rates[0][1], 2, kDegree);
        set(ic.angles[0][2], 3, kDegree);
        set(ic.rates[0][2], 4, kDegree);
        set(ic.angles[1][0], 5, kDegree);
        set(ic.rates[1][0], 6, kDegree);
        set(ic.angles[1][1], 7, kDegree);
        set(ic.rates[1][1], 8, kDegree);
        break;
      case 'G':
        set(ic.angles[1][2], 1, kDegree);
        set(ic.rates[1][2], 2, kDegree);
        set(ic.angles[2][0], 3, kDegree);
        set(ic.rates[2][0], 4, kDegree);
        set(ic.angles[2][1], 5, kDegree);
        set(ic.rates[2][1], 6, kDegree);
        set(ic.angles[2][2], 7, kDegree);
        set(ic.rates[2][2], 8, kDegree);
        break;
      case 'H':
        for (int k = 0; k < 3; ++k) {
          set(ic.vehicle_position[k], 1 + 2 * k, 1.0);
          set(ic.vehicle_velocity[k], 2 + 2 * k, 1.0);
        }
        break;
      case 'I':
        for (int k = 0; k < 3; ++k) {
          set(ic.vehicle_angles[k], 1 + 2 * k, kDegree);
          set(ic.vehicle_rates[k], 2 + 2 * k, kDegree);
        }
        break;
    }
  };
  // Table 7: pitch "may not be exactly ninety degrees in magnitude" (the Euler angle rates of
  // (2.3.5) are singular there).
  const int pitch_field = c.letter == 'F' ? 1 : c.letter == 'I' ? 3 : c.letter == 'G' ? 5 : 0;
  for (int f : {pitch_field, c.letter == 'F' ? 7 : 0}) {
    if (f == 0) continue;
    if (auto v = number(c, f); v && std::fabs(std::cos(*v * kDegree)) < 1e-9)
      error(c, f,
            "a pitch of exactly 90 degrees in magnitude is singular (Table 7); use e.g. "
            "89.99");
  }
  apply_to(given_);
  apply_to(inertial_if_absolute_);
}

// J card, name card and time-point cards: a contact surface (Table 7, Figure 10). Field 2 = 0
// removes the contact; elastic constants (fields 4-6) all zero reinstate it as it was.
void DeckCompiler::card_j(const CardRecord& c) {
  check_numbers(c, 8);
  for (const auto& s : c.special) check_numbers(s, s.kind == CardKind::ContactName ? 4 : 10);
  const auto k = whole(c, 1, 1, kMaxContacts, "a contact number 1-25");
  const auto count = whole(c, 2, 0, kMaxContactTimePoints,
                           "a number of time points 0-300 (0 removes the contact)");
  if (!k || !count) return;
  ContactSurface& s = state_.contacts[*k - 1];
  if (*count == 0) {
    if (!s.present)
      warning(c, 2, "contact " + std::to_string(*k) + " is not defined; nothing to remove");
    s.present = false;
    return;
  }
  const auto k1 = number(c, 4), k2 = number(c, 5), k3 = number(c, 6);
  if (!k1 || !k2 || !k3) return;
  if (*k1 == 0 && *k2 == 0 && *k3 == 0) {
    if (!contact_defined_[*k - 1]) {
      error(c, 4,
            "elastic constants all zero reinstate a removed contact, but contact " +
                std::to_string(*k) + " was never defined; give its elastic constants");
      return;
    }
    s.present = true;  // the special cards that follow are read but not used (docs/deck.md)
    return;
  }
  bool ok = true;
  if (auto side = number(c, 3); side && *side == 0.0) {
    error(c, 3,
          "expected a negative number (origin behind the contact) or a positive one "
          "(origin in front), found " +
              (c.field(3)->blank ? std::string("a blank") : c.field(3)->trimmed()));
    ok = false;
  }
  ok = non_negative(c, 7) && ok;
  ok = non_negative(c, 8) && ok;
  ContactSurface n;
  n.present = true;
  n.number = *k;
  n.origin_in_front = value(c, 3) > 0;
  n.law.k1 = *k1;
  n.law.k2 = *k2;
  n.law.k3 = *k3;
  n.law.damping = value(c, 7);
  n.law.damping_full_on = 1.0;  // damping ramped in over the first inch (2.4)
  n.penetration_limit = value(c, 8);
  n.where = c.where;
  if (c.special.empty()) return;  // the input ended (reported by the reader)
  const CardRecord& name = c.special[0];
  n.name = name.field(1)->trimmed();
  if (auto lambda = number(name, 2)) {
    // (2.5.2): the edge constant must lie in 0 < lambda <= .5.
    if (!(*lambda > 0 && *lambda <= 0.5)) {
      error(name, 2,
            "the edge constant must lie in 0 < lambda <= 0.5 (equation 2.5.2), found " +
                (name.field(2)->blank ? std::string("a blank") : name.field(2)->trimmed()));
      ok = false;
    }
    n.edge_constant = *lambda;
  }
  ok = non_negative(name, 3) && ok;
  ok = non_negative(name, 4) && ok;
  n.law.fmax = value(name, 3);
  n.law.unloading_slope = value(name, 4);
  if (n.law.fmax > 0 && n.law.unloading_slope <= 0) {
    error(name, 4, "a contact that saturates (Fmax > 0) needs a positive unloading slope D");
    ok = false;
  }
  const int given = static_cast<int>(c.special.size()) - 1;
  if (given < *count) ok = false;  // the input ended inside the sequence (reported)
  for (int t = 1; t <= given; ++t) {
    const CardRecord& p = c.special[t];
    CornerKeyframe kf;
    bool card_ok = true;
    for (int f = 1; f <= 10; ++f) card_ok = number(p, f).has_value() && card_ok;
    if (!card_ok) {
      ok = false;
      continue;
    }
    kf.time = value(p, 1);
    for (int corner = 0; corner < 3; ++corner)
      kf.corners_v[corner] =
          Vec3(value(p, 2 + 3 * corner), value(p, 3 + 3 * corner), value(p, 4 + 3 * corner));
    // Table 9 notes: the first time point must be time zero; Table 7: ascending times.
    if (t == 1 && kf.time != 0.0) {
      error(p, 1,
            "the first time point of a contact must be at time 0, found " + p.field(1)->trimmed());
      ok = false;
    } else if (t > 1 && !n.keyframes.empty() && kf.time <= n.keyframes.back().time) {
      error(p, 1,
            "time points must be in ascending order: " + p.field(1)->trimmed() +
                " s does not follow " + fmt_number(n.keyframes.back().time) + " s");
      ok = false;
    }
    const Vec3 x = kf.corners_v[1] - kf.corners_v[0], y = kf.corners_v[2] - kf.corners_v[0];
    if (x.cross(y).norm() <= 1e-9 * std::max(1.0, x.norm() * y.norm())) {
      error(p, 0,
            "the three corners do not span a parallelogram (they coincide or lie on one "
            "line); corner 1 is the middle one of three consecutive corners");
      ok = false;
    }
    n.keyframes.push_back(kf);
  }
  if (!ok) return;
  s = n;
  contact_defined_[*k - 1] = true;
}

// K card: designations (Table 7). Field 1 = 0: fields 2-8 are all forward structure contacts.
void DeckCompiler::card_k(const CardRecord& c) {
  check_numbers(c, 8);
  for (int f = 1; f <= 8; ++f)
    if (!number(c, f)) return;
  Designations d;
  const auto first = whole(c, 1, 0, kMaxContacts, "a seat back contact number 0-25");
  if (!first) return;
  int from = 2;
  if (*first != 0) {
    const auto cushion = whole(c, 2, 0, kMaxContacts, "a seat cushion contact number 0-25");
    const auto chest = whole(c, 3, 0, kMaxEllipsoids, "a chest ellipsoid number 0-10");
    const auto knee = whole(c, 4, 0, kMaxEllipsoids, "a knee ellipsoid number 0-10");
    if (!cushion || !chest || !knee) return;
    d.seat_back = *first;
    d.seat_cushion = *cushion;
    d.chest = *chest;
    d.knee = *knee;
    from = 5;
  }
  for (int f = from; f <= 8; ++f) {
    // "The first zero or blank field encountered from left to right terminates the card."
    if (value(c, f) == 0.0) break;
    const auto n = whole(c, f, 1, kMaxContacts, "a contact number 1-25");
    if (!n) return;
    d.forward_contacts.push_back(*n);
  }
  state_.designations = d;
  k_card_ = c;
}

// L card and its saturation card: a belt segment's geometry (Table 7, Figure 14).
void DeckCompiler::card_l(const CardRecord& c) {
  check_numbers(c, 8);
  for (const auto& s : c.special) check_numbers(s, 2);
  const auto n = whole(c, 1, 1, kBeltSegments, "a belt segment index 1-4");
  if (!n) return;
  for (int f = 2; f <= 8; ++f)
    if (!number(c, f)) return;
  BeltSegment& b = state_.belts[*n - 1];
  b.defined = true;
  b.anchor_v = Vec3(value(c, 2), value(c, 3), value(c, 4));
  b.attachment_b = Vec3(value(c, 5), value(c, 6), value(c, 7));
  b.law.fmax = 0.0;  // L field 8 = 0: no maximum, treated as infinite
  b.law.unloading_slope = 0.0;
  b.law.damping_full_on = 1.0;
  b.where = c.where;
  if (value(c, 8) != 0.0 && !c.special.empty()) {
    const CardRecord& s = c.special[0];
    if (!non_negative(s, 1) || !non_negative(s, 2)) return;
    b.law.fmax = value(s, 1);
    b.law.unloading_slope = value(s, 2);
    if (b.law.fmax > 0 && b.law.unloading_slope <= 0)
      error(s, 2, "a belt that saturates (Fmax > 0) needs a positive unloading slope D");
  }
}

// M card: a belt segment's load-deflection law, slack, use and tolerance (Table 7).
void DeckCompiler::card_m(const CardRecord& c) {
  check_numbers(c, 8);
  const auto n = whole(c, 1, 1, kBeltSegments, "a belt segment index 1-4");
  if (!n) return;
  bool ok = non_negative(c, 5);
  ok = non_negative(c, 8) && ok;
  for (int f = 2; f <= 7; ++f) ok = number(c, f).has_value() && ok;
  if (!ok) return;
  BeltSegment& b = state_.belts[*n - 1];
  b.law.k1 = value(c, 2);
  b.law.k2 = value(c, 3);
  b.law.k3 = value(c, 4);
  b.law.damping = value(c, 5);
  b.slack = value(c, 6);
  belt_unused_[*n - 1] = value(c, 7) != 0.0;
  b.tolerance = value(c, 8);
  belt_m_card_[*n - 1] = true;
}

// N card: one point of a vehicle acceleration table (Table 7; ENTAB of Table 23).
void DeckCompiler::card_n(const CardRecord& c) {
  check_numbers(c, 3);
  if (auto t = number(c, 1); t && *t == 7) {
    error(c, 1, "table 7 is the debug word table: give its words on P cards");
    return;
  }
  const auto n = whole(c, 1, 1, 6, "an acceleration table number 1-6");
  if (!n || !non_negative(c, 2) || !number(c, 3)) return;
  auto& table = tables_[*n - 1];
  const double t = value(c, 2), a = value(c, 3);
  for (TablePoint& p : table) {
    if (near_equal(p.time, t)) {
      if (p.value != a)
        warning(c, 2,
                "table " + std::to_string(*n) + " already has a point at " + fmt_number(t) +
                    " s (line " + std::to_string(p.where.line) + "); its value " +
                    fmt_number(p.value) + " is replaced by " + fmt_number(a));
      p.value = a;
      p.where = c.where;
      return;
    }
  }
  if (static_cast<int>(table.size()) >= kMaxTablePoints) {
    error(c, 2,
          "table " + std::to_string(*n) + " already has " + std::to_string(kMaxTablePoints) +
              " points, the most a table can hold");
    return;
  }
  table.push_back({t, a, c.where});
}

// O card: delete the points of a table in the closed time range [field 2, field 3] (DETAB).
void DeckCompiler::card_o(const CardRecord& c) {
  check_numbers(c, 3);
  const auto n = whole(c, 1, 1, 7, "a table number 1-6 (acceleration) or 7 (debug words)");
  const auto lo = number(c, 2), hi = number(c, 3);
  if (!n || !lo || !hi) return;
  if (*lo > *hi) {
    error(c, 3,
          "the highest time " + fmt_number(*hi) + " s is below the lowest time " + fmt_number(*lo) +
              " s");
    return;
  }
  auto inside = [&](double t) {
    return (t > *lo || near_equal(t, *lo)) && (t < *hi || near_equal(t, *hi));
  };
  std::size_t removed = 0;
  if (*n == 7) {
    const auto before = debug_.size();
    std::erase_if(debug_, [&](const DebugPoint& p) { return inside(p.word.time); });
    removed = before - debug_.size();
  } else {
    auto& table = tables_[*n - 1];
    const auto before = table.size();
    std::erase_if(table, [&](const TablePoint& p) { return inside(p.time); });
    removed = before - table.size();
  }
  if (removed == 0)
    warning(c, 0,
            "table " + std::to_string(*n) + " has no point between " + fmt_number(*lo) + " and " +
                fmt_number(*hi) + " s; nothing deleted");
}

// P card: debug control words versus effective times (Table 7, 4.3), into table 7.
void DeckCompiler::card_p(const CardRecord& c) {
  std::vector<DebugPoint> words;
  bool ok = true;
  bool ended = false;
  for (const CardRecord& s : c.special) {
    check_numbers(s, 2);
    const auto t = number(s, 2);
    if (!t) {
      ok = false;
      continue;
    }
    if (*t < 0) {
      ended = true;
      break;
    }
    const ParsedHexWord w = parse_hex_word(s.field(3)->raw);
    if (!w.ok() || w.blank) {
      error(s, 3,
            w.blank ? "expected an 8-digit hexadecimal debug control word, found a blank"
                    : w.problem);
      ok = false;
      continue;
    }
    if (!words.empty() && *t <= words.back().word.time) {
      error(s, 2,
            "debug word cards must be in ascending order of time: " + s.field(2)->trimmed() +
                " s does not follow " + fmt_number(words.back().word.time) + " s");
      ok = false;
      continue;
    }
    words.push_back({DebugWord{*t, w.value}, s.where});
  }
  if (!ended) ok = false;  // the input ended inside the sequence (reported by the reader)
  if (!ok) return;
  for (const DebugPoint& w : words) {
    auto same = std::find_if(debug_.begin(), debug_.end(), [&](const DebugPoint& p) {
      return near_equal(p.word.time, w.word.time);
    });
    if (same != debug_.end())
      *same = w;
    else
      debug_.push_back(w);
  }
}

// R card: integration controls (Table 7, 4.4).
void DeckCompiler::card_r(const CardRecord& c) {
  check_numbers(c, 8);
  bool ok = positive(c, 1);
  ok = positive(c, 2) && ok;
  const auto starter =
      whole(c, 3, 0, 2, "a starting method 0 (Euler), 1 (modified Runge-Kutta) or 2 (Runge-Kutta)");
  const auto pc = whole(c, 4, 0, 1, "a predictor-corrector 0 (Adams-Moulton) or 1 (Milne-Hamming)");
  ok = non_negative(c, 5) && ok;
  const auto rec = whole(c, 6, 0, 3, "a recording control 0-3");
  ok = non_negative(c, 7) && ok;
  ok = non_negative(c, 8) && ok;
  if (!ok || !starter || !pc || !rec) return;
  IntegrationControls& r = state_.controls;
  r.dt_max = value(c, 1);
  r.dt_print = value(c, 2);
  const double ratio = r.dt_print / r.dt_max;
  if (ratio < 1.0 - 1e-9 || std::fabs(ratio - std::round(ratio)) > 1e-6 * ratio)
    error(c, 2,
          "the print time step must be an integral multiple of the maximum time step " +
              fmt_number(r.dt_max) + " s, found " + fmt_number(r.dt_print) + " s");
  r.starter = *starter;
  r.predictor_corrector = *pc;
  r.accel_min_magnitude = value(c, 5);
  r.recording = *rec;
  r.velocity_change_limit = value(c, 7);
  r.extrapolation_change_limit = value(c, 8);
  r_card_ = c;
}

// S card and its weights card (Table 7, 4.4): weights normalized to add to one (Table 8).
void DeckCompiler::card_s(const CardRecord& c) {
  check_numbers(c, 4);
  bool ok = positive(c, 1);
  ok = non_negative(c, 2) && ok;
  const auto nmax = whole(c, 3, 0, kMaxSubdivisions, "a whole number of subdivisions 0-20");
  ok = non_negative(c, 4) && ok;
  if (c.special.empty()) return;
  const CardRecord& w = c.special[0];
  check_numbers(w, 12);
  double sum = 0.0;
  for (int f = 1; f <= 12; ++f) {
    ok = non_negative(w, f) && ok;
    sum += value(w, f);
  }
  if (!ok || !nmax) return;
  if (sum <= 0.0) {
    error(w, 0,
          "the twelve integration weights are all zero (Table 8: an error); give the "
          "relative weights of the generalized coordinates in 6-column fields");
    return;
  }
  IntegrationControls& r = state_.controls;
  r.velocity_convergence = value(c, 1);
  r.time_epsilon = value(c, 2);
  r.max_subdivisions = *nmax;
  r.execution_time_limit_min = value(c, 4);
  for (int f = 1; f <= 12; ++f) r.weights[f - 1] = value(w, f) / sum;
  s_card_ = true;
}

// T card: run switches (Table 7).
void DeckCompiler::card_t(const CardRecord& c) {
  check_numbers(c, 6);
  bool ok = positive(c, 1);
  const auto level = whole(c, 4, 0, 3, "a summary inhibition level 0-3");
  for (int f : {2, 3, 5, 6}) ok = number(c, f).has_value() && ok;
  if (!ok || !level) return;
  RunSwitches& s = state_.switches;
  s.t_max = value(c, 1);
  const double g = value(c, 2);
  s.gravity = (g < 0 ? 32.2 : g) * 12.0;  // ft/s^2 -> in/s^2 (32.2 ft/s^2 = 386.4 in/s^2)
  s.list_input = value(c, 3) == 0.0;
  s.summary_inhibition = *level;
  s.initial_relative = value(c, 5) != 0.0;
  s.energy = value(c, 6) != 0.0;
  t_card_ = c;
}

// U card: profile modifiers; a present card's blank fields are zero (Table 9 echoes 1,0,0,...).
void DeckCompiler::card_u(const CardRecord& c) {
  check_numbers(c, 6);
  for (int f = 1; f <= 6; ++f)
    if (!number(c, f)) return;
  for (int f = 1; f <= 6; ++f) state_.profile_modifiers[f - 1] = value(c, f);
}

void DeckCompiler::card_v(const CardRecord& c) {
  if (!c.special.empty()) state_.title = c.special[0].field(1)->trimmed();
}

// W card: ellipsoid-contact inhibition (Table 7).
void DeckCompiler::card_w(const CardRecord& c) {
  check_numbers(c, 3);
  const auto m = whole(c, 1, 1, kMaxEllipsoids, "an ellipsoid number 1-10");
  const auto k = whole(c, 2, 1, kMaxContacts, "a contact number 1-25");
  const auto mode = number(c, 3);
  if (!m || !k || !mode) return;
  auto& list = state_.inhibitions;
  std::erase_if(list, [&](const Inhibition& w) { return w.ellipsoid == *m && w.contact == *k; });
  if (*mode != 0.0) list.push_back({*m, *k, *mode < 0 ? -1 : 1});
}

// X card: injury tolerances (form 0) or joint angle limits (forms 1, 2), Table 7. A zero field
// takes the report's default.
void DeckCompiler::card_x(const CardRecord& c) {
  check_numbers(c, 8);
  const auto form = whole(c, 1, 0, 2, "a tolerance specification index 0, 1 or 2");
  if (!form) return;
  if (*form == 0) {
    bool ok = true;
    for (int f = 2; f <= 8; ++f) ok = non_negative(c, f) && ok;
    if (!ok) return;
    for (int f = 2; f <= 8; ++f) tolerance_given_[f - 2] = value(c, f);
  } else {
    for (int f = 2; f <= 8; ++f)
      if (!number(c, f)) return;
    auto& given = *form == 1 ? angle_lower_given_ : angle_upper_given_;
    for (int f = 2; f <= 7; ++f) given[(f - 2) / 3][(f - 2) % 3] = value(c, f);
    if (*form == 1) state_.tolerances.flexible_torso = value(c, 8) != 0.0;
    if (*form == 2 && !c.field(8)->blank)
      warning(c, 8, "X card form 2 does not use field 8; its value is ignored");
    angles_given_ = true;
  }
  x_card_ = c;
}

// Y card and its names card: event probabilities (Table 7).
void DeckCompiler::card_y(const CardRecord& c) {
  check_numbers(c, 3);
  bool ok = true;
  for (int f = 1; f <= 3; ++f) {
    if (auto p = number(c, f); p && (*p < 0 || *p > 1)) {
      error(c, f, "a probability must be in the range 0 to 1, found " + c.field(f)->trimmed());
      ok = false;
    } else if (!p) {
      ok = false;
    }
  }
  if (!ok) return;
  EventProbabilities& e = state_.probabilities;
  e.given = true;
  for (int f = 1; f <= 3; ++f) e.p[f - 1] = value(c, f);
  if (!c.special.empty())
    for (int f = 1; f <= 3; ++f) e.names[f - 1] = c.special[0].field(f)->trimmed();
}

void DeckCompiler::check_designations(const Model& m, const CardRecord& z) {
  if (!k_card_) return;
  const CardRecord& k = *k_card_;
  const Designations& d = m.designations;
  const std::string in_deck = " in deck " + std::to_string(deck_number_);
  auto contact = [&](int number, int field) {
    if (number != 0 && !m.contact(number) && !rejected('J', number))
      error(k, field,
            "names contact " + std::to_string(number) + ", which is not defined" + in_deck);
  };
  auto ellipsoid = [&](int number, int field) {
    if (number != 0 && !m.ellipsoid(number) && !rejected('B', number))
      error(k, field,
            "names ellipsoid " + std::to_string(number) + ", which is not defined" + in_deck);
  };
  const bool full = d.seat_back != 0 || d.seat_cushion != 0 || d.chest != 0 || d.knee != 0;
  contact(d.seat_back, 1);
  contact(d.seat_cushion, 2);
  ellipsoid(d.chest, 3);
  ellipsoid(d.knee, 4);
  int field = full ? 5 : 2;
  for (int n : d.forward_contacts) contact(n, field++);
  (void)z;
}

// Acceleration tables at Z (INTAB of Table 23): sorted; each non-empty table starts at t=0,
// has at least two points, and a table that ends before T_max has its last time changed to
// T_max with the report's warning.
void DeckCompiler::build_tables(Model& m, const CardRecord& z) {
  for (int n = 0; n < 6; ++n) {
    auto points = tables_[n];
    std::sort(points.begin(), points.end(),
              [](const TablePoint& a, const TablePoint& b) { return a.time < b.time; });
    AccelerationTable& table = m.acceleration_tables[n];
    table.points.clear();
    if (points.empty()) continue;
    const std::string name = "acceleration table " + std::to_string(n + 1);
    if (points.front().time != 0.0) {
      DeckDiagnostic d;
      d.where = points.front().where;
      d.card = 'N';
      d.field = 2;
      d.field_meaning = "time, s";
      d.message = name + " starts at " + fmt_number(points.front().time) +
                  " s; its first point must be at time 0";
      diagnostics_.add(std::move(d));
      continue;
    }
    if (points.size() < 2) {
      DeckDiagnostic d;
      d.where = points.front().where;
      d.card = 'N';
      d.message = name +
                  " has a single point; a table is piecewise linear in time and needs "
                  "at least two points";
      diagnostics_.add(std::move(d));
      continue;
    }
    for (const auto& p : points) table.points.emplace_back(p.time, p.value);
    if (m.switches.t_max > 0 && table.points.back().first < m.switches.t_max) {
      DeckDiagnostic d;
      d.severity = DeckDiagnostic::Severity::Warning;
      d.where = points.back().where;
      d.card = 'N';
      d.message = "TABLE NO. " + std::to_string(n + 1) +
                  " LAST TIME SEGMENT EXTENDED TO TMAX. (last time " +
                  fmt_number(table.points.back().first) + " s changed to T_max " +
                  fmt_number(m.switches.t_max) + " s)";
      diagnostics_.add(std::move(d));
      table.points.back().first = m.switches.t_max;
    }
  }
  (void)z;
}

void DeckCompiler::resolve_tolerances(Model& m, const CardRecord& z) {
  InjuryTolerances& t = m.tolerances;
  double* values[7] = {&t.severity_index, &t.pitch_concussion, &t.head_side_accel, &t.chest_force,
                       &t.knee_force,     &t.chest_ap_accel,   &t.chest_si_accel};
  for (int i = 0; i < 7; ++i)
    *values[i] = tolerance_given_[i] != 0.0 ? tolerance_given_[i] : kToleranceDefaults[i];
  const bool flex = t.flexible_torso;
  t.angles_given = angles_given_;
  for (int j = 0; j < 2; ++j)
    for (int a = 0; a < 3; ++a) {
      // The stiff and flexible torso defaults of Table 7 (model/model.h).
      const double lo_default = flex ? kFlexibleTorsoAngleLower[j][a] : kStiffTorsoAngleLower[j][a];
      const double hi_default = flex ? kFlexibleTorsoAngleUpper[j][a] : kStiffTorsoAngleUpper[j][a];
      t.angle_lower[j][a] = angle_lower_given_[j][a] != 0.0 ? angle_lower_given_[j][a] : lo_default;
      t.angle_upper[j][a] = angle_upper_given_[j][a] != 0.0 ? angle_upper_given_[j][a] : hi_default;
      if (t.angle_lower[j][a] > t.angle_upper[j][a]) {
        static const char* names[2][3] = {{"neck yaw", "neck pitch", "neck roll"},
                                          {"hip yaw", "hip pitch", "hip roll"}};
        const CardRecord& where = x_card_ ? *x_card_ : z;
        error(where, x_card_ ? 2 + 3 * j + a : 0,
              std::string("the ") + names[j][a] + " lower limit " +
                  fmt_number(t.angle_lower[j][a]) + " deg is above its upper limit " +
                  fmt_number(t.angle_upper[j][a]) + " deg");
      }
    }
}

std::optional<Model> DeckCompiler::finish(const CardRecord& z) {
  Model m = state_;
  m.source = z.where.file;
  m.deck_number = deck_number_;

  // Body segments: every deck needs the A cards of all three (the first deck gives them).
  for (int s = 0; s < kSegments; ++s)
    if (!segment_given_[s] && !rejected('A', s + 1))
      error(z, 0,
            std::string("no A card for segment ") + std::to_string(s + 1) + " (" +
                segment_name(static_cast<Segment>(s)) +
                "): its mass and moments of inertia are needed");

  // Run length.
  if (!t_card_ && !rejected_any('T'))
    error(z, 0, "no T card: the length of simulation T_max (T field 1, s) is needed");

  // Print step against the maximum step when no R card changed the defaults is fine by
  // construction; an R card was checked when read.

  // Contacts: 300 time points at most over all the contacts in use.
  int total = 0;
  for (const ContactSurface& c : m.contacts) {
    if (!c.present) continue;
    total += static_cast<int>(c.keyframes.size());
    if (total > kMaxContactTimePoints) {
      DeckDiagnostic d;
      d.where = c.where;
      d.card = 'J';
      d.field = 2;
      d.field_meaning = standard_meaning('J', 2);
      d.message = "the contacts in use have more than " + std::to_string(kMaxContactTimePoints) +
                  " time points in total (Table 7) with contact " + std::to_string(c.number);
      diagnostics_.add(std::move(d));
      break;
    }
  }

  // Belts.
  for (int b = 0; b < kBeltSegments; ++b) {
    BeltSegment& belt = m.belts[b];
    belt.used = belt.defined && !belt_unused_[b];
    if (belt.defined && !belt_m_card_[b] && belt.used) {
      DeckDiagnostic d;
      d.severity = DeckDiagnostic::Severity::Warning;
      d.where = belt.where;
      d.card = 'L';
      d.message = std::string("belt segment ") + std::to_string(b + 1) + " (" + belt_name(b) +
                  ") has an L card but no M card: its spring constants are zero";
      diagnostics_.add(std::move(d));
    }
    if (!belt.defined && belt_m_card_[b]) {
      DeckDiagnostic d;
      d.severity = DeckDiagnostic::Severity::Warning;
      d.where = z.where;
      d.card = 'M';
      d.message = std::string("belt segment ") + std::to_string(b + 1) + " (" + belt_name(b) +
                  ") has an M card but no L card: it is not used";
      diagnostics_.add(std::move(d));
    }
  }

  check_designations(m, z);

  // W inhibitions naming what is not there are harmless (a later deck may have removed it).
  for (const Inhibition& w : m.inhibitions)
    if (!m.ellipsoid(w.ellipsoid) || !m.contact(w.contact)) {
      DeckDiagnostic d;
      d.severity = DeckDiagnostic::Severity::Warning;
      d.where = z.where;
      d.card = 'W';
      d.message = "the inhibition of ellipsoid " + std::to_string(w.ellipsoid) + " on contact " +
                  std::to_string(w.contact) + " names " +
                  (!m.ellipsoid(w.ellipsoid) ? "an ellipsoid" : "a contact") +
                  " that is not defined in deck " + std::to_string(deck_number_);
      diagnostics_.add(std::move(d));
    }

  build_tables(m, z);

  // Debug words (table 7), ascending in time.
  std::sort(debug_.begin(), debug_.end(),
            [](const DebugPoint& a, const DebugPoint& b) { return a.word.time < b.word.time; });
  m.debug_words.clear();
  for (const DebugPoint& p : debug_) m.debug_words.push_back(p.word);

  // Integration weights: without an S card all twelve coordinates weigh the same.
  if (!s_card_) m.controls.weights.fill(1.0 / 12.0);

  resolve_tolerances(m, z);

  // Initial conditions (T field 5, RELCLC): converted from the card values whenever this
  // deck's T field 5 is non-zero; otherwise the established values persist, overlaid by this
  // deck's E-I cards.
  m.initial_given = given_;
  if (m.switches.initial_relative) {
    const ConversionResult r = vehicle_relative_to_inertial(given_);
    m.initial = r.inertial;
    if (!r.problem.empty()) {
      if (t_card_)
        error(*t_card_, 5, r.problem);
      else
        error(z, 0, r.problem);
    }
  } else {
    m.initial = inertial_if_absolute_;
  }

  // The next deck starts from this one.
  ++deck_number_;
  cards_in_deck_ = 0;
  inertial_if_absolute_ = m.initial;
  rejected_.clear();
  const bool bad = diagnostics_.error_count() > errors_at_deck_start_;
  errors_at_deck_start_ = diagnostics_.error_count();
  if (bad) return std::nullopt;
  return m;
}

}  // namespace hsri3d
