#pragma once
// Step 1 of reading a deck (like MuJoCo's XML reader: text -> records -> model): 80-column text
// lines -> card records that keep the file, line and columns of every field, so that the
// compiler (compiler.h) and every later complaint can name them.
//
// A standard card (Table 4): the identifying letter in column 1, field 1 in columns 2-10,
// fields 2-8 in columns 11-20, ..., 71-80. Seven letters trigger special reading sequences
// (Table 5, Table 7): the special cards are read straight after their trigger, whatever their
// column 1 holds, and are kept as the trigger's `special` records:
//   B  one name card: ellipsoid name, columns 1-16
//   J  one name card (name 1-16, edge constant 21-30, Fmax 31-40, unloading slope 41-50), then
//      one time-point card per J field 2 (ten 8-column fields: time, then corner 1 x,y,z,
//      corner 2 x,y,z, corner 3 x,y,z; corner 1 is the middle of the three consecutive corners)
//   L  only when L field 8 is non-zero: Fmax columns 1-10, unloading slope 11-20
//   P  debug word cards (effective time 11-20, 8-digit hexadecimal word 21-30) up to and
//      including the first card with a negative time
//   S  one weights card: twelve 6-column fields
//   V  one title card, columns 1-80
//   Y  one card of three event names, columns 1-24, 25-48, 49-72
// Q cards (read jump) are obeyed here: reading goes on from another logical unit.

#include <map>
#include <string>
#include <vector>

#include "hsri3d/deck/diagnostic.h"
#include "hsri3d/model/model.h"

namespace hsri3d {

inline constexpr int kCardColumns = 80;

enum class CardKind {
  Standard,          // Table 4 layout, letter A-Z in column 1
  Illegal,           // column 1 not a card letter: "ILLEGAL CARD SKIPPED" (Table 19)
  EllipsoidName,     // after B
  ContactName,       // after J
  ContactTimePoint,  // after J, one per time point
  BeltSaturation,    // after L when L field 8 != 0
  DebugWord,         // after P
  Weights,           // after S
  Title,             // after V
  EventNames,        // after Y
};
const char* card_kind_name(CardKind kind);  // "name card", "time-point card", ...

struct CardField {
  int number = 0;                        // as Table 7 numbers the fields of this kind of card
  int column_begin = 0, column_end = 0;  // 1-based, inclusive
  bool is_text = false;                  // an alphanumeric field (names, title)
  std::string raw;                       // exactly its columns, blank-padded
  bool blank = true;
  double value = 0.0;   // numeric fields: the value (0 when blank)
  std::string problem;  // numeric fields: why it is not a number ("" when it is)
  bool ok() const { return problem.empty(); }
  std::string trimmed() const;  // raw without leading and trailing blanks
  // A card made from a scenario (scenario/): the key path and the place of the value there.
  std::string key;
  SourceLocation at;
};

struct CardRecord {
  CardKind kind = CardKind::Standard;
  char letter = ' ';     // column 1 for standard cards; the trigger's letter for special cards
  std::string text;      // the 80 columns, blank-padded (what an input echo prints)
  SourceLocation where;  // file, line; columns 1-80
  std::vector<CardField> fields;
  std::vector<CardRecord> special;  // the special reading sequence this card triggered
  bool damaged = false;  // the line had characters that are not card text (reported already)
  std::string key;       // made from a scenario: the key path of the object it describes

  // Field n (1-based, as Table 7 numbers it); nullptr when the card has no such field.
  const CardField* field(int n) const;
  // The location of field n (the card's location with that field's columns).
  SourceLocation location(int n) const;
};

// The columns of the fields of each kind of card (Table 4, Table 7).
struct FieldLayout {
  int number, begin, end;  // field number, 1-based inclusive columns
  bool text;               // an alphanumeric field
};
std::vector<FieldLayout> card_layout(CardKind kind);

// Splits one line into a record of the given kind. `line` must already be checked (printable
// ASCII, at most 80 non-blank columns); it is blank-padded to 80 columns.
CardRecord make_card_record(CardKind kind, char letter, const std::string& line,
                            const SourceLocation& where);

// Reads every card of `text` (named `name` in diagnostics) in reading order, following Q cards
// into the files that `units` maps logical unit numbers 0-9 to. Problems of reading (malformed
// lines, special sequences cut short, bad Q cards, ILLEGAL CARD SKIPPED) go to `diagnostics`;
// number problems stay in the fields for the compiler, which knows what each field means.
// Q cards themselves are kept in the list (an echo shows them); blank lines are skipped.
std::vector<CardRecord> read_card_records(const std::string& text, const std::string& name,
                                          const std::map<int, std::string>& units,
                                          DiagnosticList& diagnostics);

}  // namespace hsri3d
