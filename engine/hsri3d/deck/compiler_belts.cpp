// The deck compiler's belt cards: a belt segment's geometry and saturation (L) and its
// load-deflection law, slack, use and tolerance (M), Table 7.

#include <algorithm>
#include <cmath>

#include "hsri3d/deck/body_dimensions.h"
#include "hsri3d/deck/compiler.h"
#include "hsri3d/deck/compiler_util.h"
#include "hsri3d/deck/number.h"

namespace hsri3d {

using namespace deck_detail;

// L card and its saturation card: a belt segment's geometry (Table 7, Figure 14).
void DeckCompiler::card_l(const CardRecord& c) {
  check_numbers(c, 8);
  for (const auto& s : c.special) check_numbers(s, 2);
  const auto n = checked_whole(c, 1);
  if (!n || !check_fields(c, 2, 8)) return;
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
    if (!check_fields(s, 1, 2)) return;
    b.law.fmax = value(s, 1);
    b.law.unloading_slope = value(s, 2);
    if (b.law.fmax > 0 && b.law.unloading_slope <= 0)
      error(s, 2, "a belt that saturates (Fmax > 0) needs a positive unloading slope D");
  }
}

// M card: a belt segment's load-deflection law, slack, use and tolerance (Table 7).
void DeckCompiler::card_m(const CardRecord& c) {
  check_numbers(c, 8);
  const auto n = checked_whole(c, 1);
  if (!n || !check_fields(c, 2, 8)) return;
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

}  // namespace hsri3d
