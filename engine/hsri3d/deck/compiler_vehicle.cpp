// The deck compiler's cards of the vehicle: contact surfaces (J), designations (K), acceleration
// tables (N, O, U) and ellipsoid-contact inhibitions (W), Table 7.

#include <algorithm>
#include <cmath>

#include "hsri3d/deck/body_dimensions.h"
#include "hsri3d/deck/compiler.h"
#include "hsri3d/deck/compiler_util.h"
#include "hsri3d/deck/number.h"

namespace hsri3d {

using namespace deck_detail;

// J card, name card and time-point cards: a contact surface (Table 7, Figure 10). Field 2 = 0
// removes the contact; elastic constants (fields 4-6) all zero reinstate it as it was.
void DeckCompiler::card_j(const CardRecord& c) {
  check_numbers(c, 8);
  for (const auto& s : c.special) check_numbers(s, s.kind == CardKind::ContactName ? 4 : 10);
  const auto k = checked_whole(c, 1);
  const auto count = checked_whole(c, 2);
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
  bool ok = check_fields(c, 3, 8);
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
  // (2.5.2): the edge constant lies in 0 < lambda <= .5 (its range in the table).
  if (auto lambda = checked(name, 2))
    n.edge_constant = *lambda;
  else
    ok = false;
  ok = check_fields(name, 3, 4) && ok;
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
    if (!check_fields(p, 1, 10)) {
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
  const auto first = checked_whole(c, 1);
  if (!first) return;
  int from = 2;
  if (*first != 0) {
    const auto cushion = checked_whole(c, 2);
    const auto chest = checked_whole(c, 3);
    const auto knee = checked_whole(c, 4);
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
    const auto n = checked_whole(c, f);
    if (!n) return;
    d.forward_contacts.push_back(*n);
  }
  state_.designations = d;
  k_card_ = c;
}

// N card: one point of a vehicle acceleration table (Table 7; ENTAB of Table 23).
void DeckCompiler::card_n(const CardRecord& c) {
  check_numbers(c, 3);
  if (auto t = number(c, 1); t && *t == 7) {
    error(c, 1, "table 7 is the debug word table: give its words on P cards");
    return;
  }
  const auto n = checked_whole(c, 1);
  if (!n || !check_fields(c, 2, 3)) return;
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
  const auto n = checked_whole(c, 1);
  const auto lo = checked(c, 2), hi = checked(c, 3);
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

// U card: profile modifiers; a present card's blank fields are zero (Table 9 echoes 1,0,0,...).
void DeckCompiler::card_u(const CardRecord& c) {
  check_numbers(c, 6);
  if (!check_fields(c, 1, 6)) return;
  for (int f = 1; f <= 6; ++f) state_.profile_modifiers[f - 1] = value(c, f);
}

// W card: ellipsoid-contact inhibition (Table 7).
void DeckCompiler::card_w(const CardRecord& c) {
  check_numbers(c, 3);
  const auto m = checked_whole(c, 1);
  const auto k = checked_whole(c, 2);
  const auto mode = checked(c, 3);
  if (!m || !k || !mode) return;
  auto& list = state_.inhibitions;
  std::erase_if(list, [&](const Inhibition& w) { return w.ellipsoid == *m && w.contact == *k; });
  if (*mode != 0.0) list.push_back({*m, *k, *mode < 0 ? -1 : 1});
}

}  // namespace hsri3d
