#pragma once
// Step 2 of reading a deck: card records (card.h) -> hsri3d::Model (model/model.h), report 4.1
// and READAT of Table 23: each card converts units (degrees -> radians, ft/s^2 -> in/s^2) and
// stores its quantities; a Z card checks the whole, makes the final conversions (initial
// conditions relative to the vehicle, moments of inertia from body dimensions, sorted
// acceleration tables extended to T_max, normalized weights) and yields one Model.
//
// Several decks follow each other in one input, each ended by a Z card: the compiler keeps the
// accumulated state, so a later deck changes only what its cards name (report 4.1).

#include <array>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "hsri3d/deck/card.h"
#include "hsri3d/deck/diagnostic.h"
#include "hsri3d/model/model.h"

namespace hsri3d {

// What field `field` of a card of this kind means, with its units ("anchor x, in").
std::string field_meaning(const CardRecord& card, int field);

class DeckCompiler {
 public:
  explicit DeckCompiler(DiagnosticList& diagnostics) : diagnostics_(diagnostics) {}

  // A standard card other than Z, with its special cards. Q and illegal cards are the reader's
  // business and are ignored here.
  void apply(const CardRecord& card);

  // A Z card: the Model of the deck ended here, or nothing when this deck had errors (they are
  // in the diagnostic list).
  std::optional<Model> finish(const CardRecord& z);

  // Cards applied since the last Z card (a deck left open at the end of the input is an error).
  int cards_in_open_deck() const { return cards_in_deck_; }
  const SourceLocation& open_deck_start() const { return deck_start_; }

 private:
  struct TablePoint {
    double time = 0.0, value = 0.0;
    SourceLocation where;
  };
  struct DebugPoint {
    DebugWord word;
    SourceLocation where;
  };

  // diagnostics
  void report(DeckDiagnostic::Severity s, const CardRecord& card, int field,
              const std::string& message);
  void error(const CardRecord& card, int field, const std::string& message) {
    report(DeckDiagnostic::Severity::Error, card, field, message);
  }
  void warning(const CardRecord& card, int field, const std::string& message) {
    report(DeckDiagnostic::Severity::Warning, card, field, message);
  }
  void check_numbers(const CardRecord& card, int used_fields);

  // field access: nullopt when the field is not a number (already reported)
  std::optional<double> number(const CardRecord& card, int field) const;
  double value(const CardRecord& card, int field) const;  // 0 when not a number
  // The field checked against its range in the table of card fields (deck/fields.h): nullopt
  // when it is not a number or lies outside the range (reported with the table's message).
  std::optional<double> checked(const CardRecord& card, int field);
  std::optional<int> checked_whole(const CardRecord& card, int field);
  // Fields from..to of the card checked so (every one, so that each problem is reported);
  // false when any is not a number or out of its range.
  bool check_fields(const CardRecord& card, int from, int to);

  void apply_card(const CardRecord& c);
  void card_a(const CardRecord& c);
  void card_b(const CardRecord& c);
  void card_cd(const CardRecord& c);
  void card_efghi(const CardRecord& c);
  void card_j(const CardRecord& c);
  void card_k(const CardRecord& c);
  void card_l(const CardRecord& c);
  void card_m(const CardRecord& c);
  void card_n(const CardRecord& c);
  void card_o(const CardRecord& c);
  void card_p(const CardRecord& c);
  void card_r(const CardRecord& c);
  void card_s(const CardRecord& c);
  void card_t(const CardRecord& c);
  void card_u(const CardRecord& c);
  void card_v(const CardRecord& c);
  void card_w(const CardRecord& c);
  void card_x(const CardRecord& c);
  void card_y(const CardRecord& c);

  void check_designations(const Model& m, const CardRecord& z);
  void build_tables(Model& m, const CardRecord& z);
  void resolve_tolerances(Model& m, const CardRecord& z);

  DiagnosticList& diagnostics_;
  Model state_;  // accumulated card values (acceleration tables and debug words apart)
  int deck_number_ = 1;
  int cards_in_deck_ = 0;
  int errors_at_deck_start_ = 0;
  SourceLocation deck_start_;

  std::array<bool, kSegments> segment_given_{};
  std::array<bool, kMaxEllipsoids> ellipsoid_defined_{};
  std::array<bool, kMaxContacts> contact_defined_{};
  std::array<bool, kBeltSegments> belt_m_card_{};
  std::array<bool, kBeltSegments> belt_unused_{};
  std::array<std::vector<TablePoint>, 6> tables_;
  std::vector<DebugPoint> debug_;

  // Initial conditions: the card values as given, and the values that hold when the deck's
  // T field 5 is zero (the previous deck's inertial values overlaid by this deck's cards).
  InitialConditions given_;
  InitialConditions inertial_if_absolute_;

  // X cards: 0 = not given (the report's default applies).
  std::array<double, 7> tolerance_given_{};
  std::array<std::array<double, 3>, 2> angle_lower_given_{};
  std::array<std::array<double, 3>, 2> angle_upper_given_{};
  bool angles_given_ = false;

  // Cards of this deck that were rejected, as (letter, |field 1|) (-1 when field 1 is not a
  // whole number): what they would have defined is not complained about again at the Z card.
  std::set<std::pair<char, int>> rejected_;
  bool rejected(char letter, int n) const {
    return rejected_.count({letter, n}) > 0 || rejected_.count({letter, -1}) > 0;
  }
  bool rejected_any(char letter) const {
    auto it = rejected_.lower_bound({letter, -1});
    return it != rejected_.end() && it->first == letter;
  }

  std::optional<CardRecord> k_card_, r_card_, t_card_, x_card_;
  bool s_card_ = false;
};

}  // namespace hsri3d
