#pragma once
// Complaints about a deck (report 4.1, Table 19). Every diagnostic names the file, the line, the
// card letter and, where one field is at fault, the field's number, meaning and columns, then
// what was expected. The reader collects all of them (Drake's DiagnosticPolicy) so that one pass
// over a bad deck lists everything wrong with it; a deck with an error never yields a Model.

#include <stdexcept>
#include <string>
#include <vector>

#include "hsri3d/model/model.h"

namespace hsri3d {

struct DeckDiagnostic {
  enum class Severity { Warning, Error };
  Severity severity = Severity::Error;
  SourceLocation where;       // file, line, and the columns of the field at fault (0 when none)
  char card = ' ';            // card letter (column 1), or the letter whose special sequence it is
  std::string card_kind;      // "" for a standard card, else e.g. "name card", "time-point card"
  int field = 0;              // field number as Table 7 counts it, 0 for the card as a whole
  std::string field_meaning;  // e.g. "anchor x, in"
  std::string message;        // what is wrong and what was expected
  std::string key;            // a scenario's key path (belts.left_shoulder.slack), "" for decks

  // A scenario diagnostic: "a045.yaml:47:11: error: belts.left_shoulder.slack (slack at t=0,
  // in): must not be negative, found -1"

  // "a045.deck:47: error: card L field 2 (anchor x, in): expected a number, found "1,4" in
  // columns 11-20"
  std::string text() const;
  bool is_error() const { return severity == Severity::Error; }
};

// Thrown when a deck has errors; what() lists every diagnostic, one a line.
class DeckError : public std::runtime_error {
 public:
  explicit DeckError(std::vector<DeckDiagnostic> diagnostics);
  const std::vector<DeckDiagnostic>& diagnostics() const { return diagnostics_; }
  int error_count() const;

 private:
  std::vector<DeckDiagnostic> diagnostics_;
};

// Collects diagnostics while a file is read and compiled.
class DiagnosticList {
 public:
  void add(DeckDiagnostic d) {
    if (d.is_error()) ++errors_;
    items_.push_back(std::move(d));
  }
  int error_count() const { return errors_; }
  const std::vector<DeckDiagnostic>& items() const { return items_; }
  std::vector<DeckDiagnostic> warnings() const;

 private:
  std::vector<DeckDiagnostic> items_;
  int errors_ = 0;
};

}  // namespace hsri3d
