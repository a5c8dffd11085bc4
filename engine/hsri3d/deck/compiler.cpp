#include "hsri3d/deck/compiler.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "hsri3d/deck/compiler_util.h"
#include "hsri3d/deck/fields.h"
#include "hsri3d/deck/number.h"
#include "hsri3d/deck/relative_initial.h"

namespace hsri3d {

using namespace deck_detail;

std::string field_meaning(const CardRecord& c, int f) {
  if (c.kind == CardKind::Illegal) return "";
  const CardSpec* spec = card_spec(c.letter, c.kind, card_variant(c));
  const FieldSpec* field = spec ? spec->field(f) : nullptr;
  return field ? field->meaning : "";
}

void DeckCompiler::report(DeckDiagnostic::Severity s, const CardRecord& c, int field,
                          const std::string& message) {
  DeckDiagnostic d;
  d.severity = s;
  d.where = field > 0 ? c.location(field) : c.where;
  if (field == 0 && c.key.empty()) d.where.column_begin = d.where.column_end = 0;
  d.card = c.letter;
  d.card_kind = card_kind_name(c.kind);
  d.field = field;
  if (field > 0) d.field_meaning = field_meaning(c, field);
  d.message = message;
  const CardField* f = field > 0 ? c.field(field) : nullptr;
  d.key = f && !f->key.empty() ? f->key : c.key;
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

std::optional<double> DeckCompiler::checked(const CardRecord& c, int field) {
  const auto v = number(c, field);
  if (!v) return std::nullopt;
  const CardSpec* spec = card_spec(c);
  const FieldSpec* f = spec ? spec->field(field) : nullptr;
  if (f && !in_range(*f, *v)) {
    const CardField* cf = c.field(field);
    error(c, field, range_message(*f, cf->blank ? "a blank" : cf->trimmed()));
    return std::nullopt;
  }
  return v;
}

std::optional<int> DeckCompiler::checked_whole(const CardRecord& c, int field) {
  const auto v = checked(c, field);
  if (!v) return std::nullopt;
  return static_cast<int>(*v);
}

bool DeckCompiler::check_fields(const CardRecord& c, int from, int to) {
  bool ok = true;
  for (int f = from; f <= to; ++f) ok = checked(c, f).has_value() && ok;
  return ok;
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
  const CardSpec& form0 = *card_spec('X', CardKind::Standard, "0");
  for (int i = 0; i < 7; ++i)
    *values[i] = tolerance_given_[i] != 0.0 ? tolerance_given_[i] : form0.field(i + 2)->zero_takes;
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
      d.field_meaning = card_spec('J', CardKind::Standard)->field(2)->meaning;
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
