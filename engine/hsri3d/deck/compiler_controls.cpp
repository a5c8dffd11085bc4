// The deck compiler's control cards: debug words (P), integration (R, S), run switches (T),
// title (V), injury tolerances (X) and event probabilities (Y), Table 7.

#include <algorithm>
#include <cmath>

#include "hsri3d/deck/body_dimensions.h"
#include "hsri3d/deck/compiler.h"
#include "hsri3d/deck/compiler_util.h"
#include "hsri3d/deck/fields.h"
#include "hsri3d/deck/number.h"

namespace hsri3d {

using namespace deck_detail;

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
      // A negative time ends the sequence (Table 7), so a deck's last card has one; a word
      // after it (a scenario's words[] gives the end itself) has a time out of its range.
      if (&s != &c.special.back()) {
        error(s, 2, range_message(*card_spec(s)->field(2), s.field(2)->trimmed()));
        ok = false;
      }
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
  if (!check_fields(c, 1, 8)) return;
  IntegrationControls& r = state_.controls;
  r.dt_max = value(c, 1);
  r.dt_print = value(c, 2);
  const double ratio = r.dt_print / r.dt_max;
  if (ratio < 1.0 - 1e-9 || std::fabs(ratio - std::round(ratio)) > 1e-6 * ratio)
    error(c, 2,
          "the print time step must be an integral multiple of the maximum time step " +
              fmt_number(r.dt_max) + " s, found " + fmt_number(r.dt_print) + " s");
  r.starter = static_cast<int>(value(c, 3));
  r.predictor_corrector = static_cast<int>(value(c, 4));
  r.accel_min_magnitude = value(c, 5);
  r.recording = static_cast<int>(value(c, 6));
  r.velocity_change_limit = value(c, 7);
  r.extrapolation_change_limit = value(c, 8);
  r_card_ = c;
}

// S card and its weights card (Table 7, 4.4): weights normalized to add to one (Table 8).
void DeckCompiler::card_s(const CardRecord& c) {
  check_numbers(c, 4);
  bool ok = check_fields(c, 1, 4);
  if (c.special.empty()) return;
  const CardRecord& w = c.special[0];
  check_numbers(w, 12);
  ok = check_fields(w, 1, 12) && ok;
  double sum = 0.0;
  for (int f = 1; f <= 12; ++f) sum += value(w, f);
  if (!ok) return;
  if (sum <= 0.0) {
    error(w, 0,
          "the twelve integration weights are all zero (Table 8: an error); give the "
          "relative weights of the generalized coordinates in 6-column fields");
    return;
  }
  IntegrationControls& r = state_.controls;
  r.velocity_convergence = value(c, 1);
  r.time_epsilon = value(c, 2);
  r.max_subdivisions = static_cast<int>(value(c, 3));
  r.execution_time_limit_min = value(c, 4);
  for (int f = 1; f <= 12; ++f) r.weights[f - 1] = value(w, f) / sum;
  s_card_ = true;
}

// T card: run switches (Table 7).
void DeckCompiler::card_t(const CardRecord& c) {
  check_numbers(c, 6);
  if (!check_fields(c, 1, 6)) return;
  RunSwitches& s = state_.switches;
  s.t_max = value(c, 1);
  const double g = value(c, 2);
  s.gravity = (g < 0 ? 32.2 : g) * 12.0;  // ft/s^2 -> in/s^2 (32.2 ft/s^2 = 386.4 in/s^2)
  s.list_input = value(c, 3) == 0.0;
  s.summary_inhibition = static_cast<int>(value(c, 4));
  s.initial_relative = value(c, 5) != 0.0;
  s.energy = value(c, 6) != 0.0;
  t_card_ = c;
}

void DeckCompiler::card_v(const CardRecord& c) {
  if (!c.special.empty()) state_.title = c.special[0].field(1)->trimmed();
}

// X card: injury tolerances (form 0) or joint angle limits (forms 1, 2), Table 7. A zero field
// takes the report's default.
void DeckCompiler::card_x(const CardRecord& c) {
  check_numbers(c, 8);
  const auto form = checked_whole(c, 1);
  if (!form || !check_fields(c, 2, 8)) return;
  if (*form == 0) {
    for (int f = 2; f <= 8; ++f) tolerance_given_[f - 2] = value(c, f);
  } else {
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
  if (!check_fields(c, 1, 3)) return;
  EventProbabilities& e = state_.probabilities;
  e.given = true;
  for (int f = 1; f <= 3; ++f) e.p[f - 1] = value(c, f);
  if (!c.special.empty())
    for (int f = 1; f <= 3; ++f) e.names[f - 1] = c.special[0].field(f)->trimmed();
}

}  // namespace hsri3d
