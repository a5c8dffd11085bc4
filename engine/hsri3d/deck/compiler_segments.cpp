// The deck compiler's cards of the occupant: body segments (A), contact ellipsoids (B), neck
// and hip joints (C, D) and initial conditions (E-I), Table 7.

#include <algorithm>
#include <cmath>

#include "hsri3d/deck/body_dimensions.h"
#include "hsri3d/deck/compiler.h"
#include "hsri3d/deck/compiler_util.h"
#include "hsri3d/deck/fields.h"
#include "hsri3d/deck/number.h"

namespace hsri3d {

using namespace deck_detail;

// A card: mass properties and joint distances of a body segment (Table 7, Figure 4).
void DeckCompiler::card_a(const CardRecord& c) {
  check_numbers(c, 7);
  const auto n = number(c, 1);
  if (!n) return;
  // The segment number's sign chooses the card's form; its magnitude is checked.
  const FieldSpec& f1 = *card_spec(c)->field(1);
  if (!in_range(f1, std::fabs(*n))) {
    error(c, 1, range_message(f1, c.field(1)->trimmed()));
    return;
  }
  const int s = static_cast<int>(std::fabs(*n)) - 1;
  const bool dims = *n < 0;
  if (!check_fields(c, 2, 7)) return;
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
  const auto m = checked_whole(c, 1);
  const auto seg = checked_whole(c, 2);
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
  if (!check_fields(c, 6, 8)) return;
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
  const auto j = checked_whole(c, 1);
  if (!j || !check_fields(c, 2, 8)) return;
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
  // The pitch fields' range (not 90 degrees in magnitude) is the table's; a value outside is
  // reported and the card is still applied, as every other field of it is sound.
  check_fields(c, 1, used);
  apply_to(given_);
  apply_to(inertial_if_absolute_);
}

}  // namespace hsri3d
