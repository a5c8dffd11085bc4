#include "hsri3d/deck/card.h"

#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>

#include "hsri3d/deck/number.h"

namespace hsri3d {

const char* card_kind_name(CardKind kind) {
  switch (kind) {
    case CardKind::Standard:
      return "";
    case CardKind::Illegal:
      return "illegal card";
    case CardKind::EllipsoidName:
      return "name card";
    case CardKind::ContactName:
      return "name card";
    case CardKind::ContactTimePoint:
      return "time-point card";
    case CardKind::BeltSaturation:
      return "saturation card";
    case CardKind::DebugWord:
      return "debug word card";
    case CardKind::Weights:
      return "weights card";
    case CardKind::Title:
      return "title card";
    case CardKind::EventNames:
      return "event names card";
  }
  return "";
}

std::string CardField::trimmed() const {
  const auto b = raw.find_first_not_of(' ');
  if (b == std::string::npos) return "";
  const auto e = raw.find_last_not_of(' ');
  return raw.substr(b, e - b + 1);
}

const CardField* CardRecord::field(int n) const {
  for (const auto& f : fields)
    if (f.number == n) return &f;
  return nullptr;
}

SourceLocation CardRecord::location(int n) const {
  SourceLocation w = where;
  if (const CardField* f = field(n)) {
    if (f->at.line > 0) return f->at;
    if (!key.empty()) return w;  // made from a scenario: the object's place, not card columns
    w.column_begin = f->column_begin;
    w.column_end = f->column_end;
  }
  return w;
}

std::vector<FieldLayout> card_layout(CardKind kind) {
  std::vector<FieldLayout> l;
  switch (kind) {
    case CardKind::Standard:
      l.push_back({1, 2, 10, false});
      for (int k = 2; k <= 8; ++k) l.push_back({k, 10 * (k - 1) + 1, 10 * k, false});
      break;
    case CardKind::Illegal:
      break;
    case CardKind::EllipsoidName:
      l.push_back({1, 1, 16, true});
      break;
    case CardKind::ContactName:
      l = {{1, 1, 16, true}, {2, 21, 30, false}, {3, 31, 40, false}, {4, 41, 50, false}};
      break;
    case CardKind::ContactTimePoint:
      for (int k = 1; k <= 10; ++k) l.push_back({k, 8 * (k - 1) + 1, 8 * k, false});
      break;
    case CardKind::BeltSaturation:
      l = {{1, 1, 10, false}, {2, 11, 20, false}};
      break;
    case CardKind::DebugWord:
      l = {{2, 11, 20, false}, {3, 21, 30, true}};
      break;
    case CardKind::Weights:
      for (int k = 1; k <= 12; ++k) l.push_back({k, 6 * (k - 1) + 1, 6 * k, false});
      break;
    case CardKind::Title:
      l.push_back({1, 1, 80, true});
      break;
    case CardKind::EventNames:
      l = {{1, 1, 24, true}, {2, 25, 48, true}, {3, 49, 72, true}};
      break;
  }
  return l;
}

CardRecord make_card_record(CardKind kind, char letter, const std::string& line,
                            const SourceLocation& where) {
  CardRecord r;
  r.kind = kind;
  r.letter = letter;
  r.text = line.substr(0, std::min<std::size_t>(line.size(), kCardColumns));
  r.text.resize(kCardColumns, ' ');
  r.where = where;
  r.where.column_begin = 1;
  r.where.column_end = kCardColumns;
  for (const FieldLayout& l : card_layout(kind)) {
    CardField f;
    f.number = l.number;
    f.column_begin = l.begin;
    f.column_end = l.end;
    f.is_text = l.text;
    f.raw = r.text.substr(l.begin - 1, l.end - l.begin + 1);
    f.blank = f.raw.find_first_not_of(' ') == std::string::npos;
    if (!l.text) {
      const ParsedNumber n = parse_card_number(f.raw);
      f.value = n.value;
      f.problem = n.problem;
    }
    r.fields.push_back(std::move(f));
  }
  return r;
}

namespace {

// One input: the main input (SCARDS) or a logical unit 0-9 (report Q card).
struct InputUnit {
  std::string name;
  std::vector<std::string> lines;
  std::size_t next = 0;  // index of the next line to read
};

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

class CardReader {
 public:
  CardReader(const std::string& text, const std::string& name,
             const std::map<int, std::string>& units, DiagnosticList& diagnostics)
      : unit_files_(units), diagnostics_(diagnostics) {
    main_.name = name;
    main_.lines = split_lines(text);
    current_ = &main_;
  }

  std::vector<CardRecord> read_all() {
    std::vector<CardRecord> cards;
    int jumps_without_card = 0;
    std::string line;
    SourceLocation where;
    while (next_line(line, where)) {
      if (line.find_first_not_of(' ') == std::string::npos) continue;  // blank line
      const char letter = line[0];
      if (letter < 'A' || letter > 'Z') {
        // Table 19: a mispunched card is skipped and execution goes on.
        CardRecord r = record(CardKind::Illegal, letter, line, where);
        std::string shown = r.text.substr(0, r.text.find_last_not_of(' ') + 1);
        warn(where, ' ', "", 0, "", "ILLEGAL CARD SKIPPED " + shown);
        cards.push_back(std::move(r));
        continue;
      }
      CardRecord r = record(CardKind::Standard, letter, line, where);
      if (letter == 'Q') {
        cards.push_back(r);
        if (++jumps_without_card > 1000) {
          error(where, 'Q', "", 0, "",
                "Q cards keep jumping between units without reading a card; reading stopped");
          break;
        }
        obey_q(r);
        continue;
      }
      jumps_without_card = 0;
      read_special_sequence(r);
      cards.push_back(std::move(r));
    }
    return cards;
  }

 private:
  void add(DeckDiagnostic::Severity s, const SourceLocation& where, char card,
           const std::string& kind, int field, const std::string& meaning,
           const std::string& message) {
    DeckDiagnostic d;
    d.severity = s;
    d.where = where;
    d.card = card;
    d.card_kind = kind;
    d.field = field;
    d.field_meaning = meaning;
    d.message = message;
    diagnostics_.add(std::move(d));
  }
  void warn(const SourceLocation& w, char c, const std::string& k, int f, const std::string& m,
            const std::string& msg) {
    add(DeckDiagnostic::Severity::Warning, w, c, k, f, m, msg);
  }
  void error(const SourceLocation& w, char c, const std::string& k, int f, const std::string& m,
             const std::string& msg) {
    add(DeckDiagnostic::Severity::Error, w, c, k, f, m, msg);
  }

  // The next line of the current unit, checked and trimmed to 80 columns. At the end of a
  // logical unit reading returns to the main input where it left off.
  bool next_line(std::string& line, SourceLocation& where) {
    damaged_ = false;
    while (current_->next >= current_->lines.size()) {
      if (current_ == &main_) return false;
      current_ = &main_;
    }
    line = current_->lines[current_->next++];
    where = SourceLocation{current_->name, static_cast<int>(current_->next), 1, kCardColumns};
    if (!line.empty() && line.back() == '\r') line.pop_back();
    for (std::size_t i = 0; i < line.size(); ++i) {
      const unsigned char c = static_cast<unsigned char>(line[i]);
      if (c < 0x20 || c > 0x7e) {
        SourceLocation w = where;
        w.column_begin = w.column_end = static_cast<int>(i + 1);
        const std::string what =
            c == '\t' ? std::string("a tab character") : "the character code " + std::to_string(c);
        error(w, line[0] >= 'A' && line[0] <= 'Z' ? line[0] : ' ', "", 0, "",
              what + " in column " + std::to_string(i + 1) +
                  "; cards are 80 fixed columns of printable ASCII (replace it by blanks)");
        line[i] = ' ';
        damaged_ = true;
      }
    }
    const auto last = line.find_last_not_of(' ');
    if (last != std::string::npos && last >= static_cast<std::size_t>(kCardColumns)) {
      SourceLocation w = where;
      w.column_begin = kCardColumns + 1;
      w.column_end = static_cast<int>(last + 1);
      error(w, line[0] >= 'A' && line[0] <= 'Z' ? line[0] : ' ', "", 0, "",
            "the card has text in columns 81-" + std::to_string(last + 1) +
                "; cards have 80 columns");
    }
    if (line.size() > static_cast<std::size_t>(kCardColumns)) line.resize(kCardColumns);
    return true;
  }

  CardRecord record(CardKind kind, char letter, const std::string& line,
                    const SourceLocation& where) const {
    CardRecord r = make_card_record(kind, letter, line, where);
    r.damaged = damaged_;
    return r;
  }

  // Reads one special card after `trigger`; false (with an error) at the end of the input.
  bool read_special(CardRecord& trigger, CardKind kind, const std::string& expected) {
    std::string line;
    SourceLocation where;
    if (!next_line(line, where)) {
      SourceLocation w = trigger.where;
      error(w, trigger.letter, "", 0, "",
            "the input ends inside this card's special reading sequence: expected " + expected);
      return false;
    }
    trigger.special.push_back(record(kind, trigger.letter, line, where));
    return true;
  }

  // Table 5: the special reading sequences.
  void read_special_sequence(CardRecord& r) {
    switch (r.letter) {
      case 'B':
        read_special(r, CardKind::EllipsoidName, "the ellipsoid's name card");
        break;
      case 'J': {
        if (!read_special(r, CardKind::ContactName, "the contact's name card")) return;
        // Table 5: J field 2 time-point cards follow. When field 2 is not a whole number in
        // range the compiler reports it; no time-point cards are read then.
        const CardField* f = r.field(2);
        const double n = f->value;
        if (!f->ok() || n != std::floor(n) || n < 0 || n > kMaxContactTimePoints) return;
        for (int k = 0; k < static_cast<int>(n); ++k)
          if (!read_special(
                  r, CardKind::ContactTimePoint,
                  std::to_string(static_cast<int>(n) - k) + " more time-point card(s) (J field 2)"))
            return;
        break;
      }
      case 'L': {
        const CardField* f = r.field(8);
        if (f->ok() && f->value != 0.0)
          read_special(r, CardKind::BeltSaturation, "the belt's saturation card (L field 8 != 0)");
        break;
      }
      case 'P':
        // Debug word cards up to the first negative effective time (Table 7). A card whose time
        // is not a number also ends the sequence, so that a missing terminator does not swallow
        // the rest of the deck; the compiler reports the field.
        while (read_special(r, CardKind::DebugWord,
                            "more debug word cards, ended by one with a negative time "
                            "(columns 11-20)")) {
          const CardField* t = r.special.back().field(2);
          if (!t->ok() || t->value < 0.0) break;
        }
        break;
      case 'S':
        read_special(r, CardKind::Weights, "the integration weights card");
        break;
      case 'V':
        read_special(r, CardKind::Title, "the title card");
        break;
      case 'Y':
        read_special(r, CardKind::EventNames, "the event names card");
        break;
      default:
        break;
    }
  }

  InputUnit* unit(int n, const SourceLocation& where) {
    auto it = units_.find(n);
    if (it != units_.end()) return it->second.get();
    auto file = unit_files_.find(n);
    if (file == unit_files_.end()) {
      error(where, 'Q', "", 1, "logical unit number",
            "unit " + std::to_string(n) + " is not mapped to a file (map it, e.g. --unit " +
                std::to_string(n) + "=FILE)");
      return nullptr;
    }
    std::ifstream in(file->second, std::ios::binary);
    if (!in) {
      error(where, 'Q', "", 1, "logical unit number",
            "unit " + std::to_string(n) + " is mapped to \"" + file->second +
                "\", which cannot be opened");
      return nullptr;
    }
    std::ostringstream s;
    s << in.rdbuf();
    auto u = std::make_unique<InputUnit>();
    u->name = file->second;
    u->lines = split_lines(s.str());
    return (units_[n] = std::move(u)).get();
  }

  // Q card (Table 7): read the next records from logical unit field 1 (0-9; any other value is
  // the main input, SCARDS), first skipping |field 2| lines, rewinding a unit 0-9 first when
  // field 2 is negative.
  void obey_q(const CardRecord& q) {
    const CardField* f1 = q.field(1);
    const CardField* f2 = q.field(2);
    bool bad = false;
    if (!f1->ok()) {
      error(q.location(1), 'Q', "", 1, "logical unit number", f1->problem);
      bad = true;
    } else if (f1->value != std::floor(f1->value)) {
      error(q.location(1), 'Q', "", 1, "logical unit number",
            "expected a whole unit number (0-9, or any other for the main input), found " +
                f1->trimmed());
      bad = true;
    }
    if (!f2->ok()) {
      error(q.location(2), 'Q', "", 2, "lines to skip", f2->problem);
      bad = true;
    } else if (f2->value != std::floor(f2->value) || std::fabs(f2->value) > 1e7) {
      error(q.location(2), 'Q', "", 2, "lines to skip",
            "expected a whole number of lines (negative: rewind first), found " + f2->trimmed());
      bad = true;
    }
    if (bad) return;
    const double n = f1->value;
    InputUnit* target = &main_;
    if (n >= 0 && n <= 9) {
      target = unit(static_cast<int>(n), q.location(1));
      if (!target) return;
      if (f2->value < 0 || std::signbit(f2->value)) target->next = 0;  // rewind
    }
    const auto skip = static_cast<std::size_t>(std::fabs(f2->value));
    const std::size_t left = target->lines.size() - target->next;
    if (skip > left) {
      warn(q.location(2), 'Q', "", 2, "lines to skip",
           "asked to skip " + std::to_string(skip) + " lines but \"" + target->name + "\" has " +
               std::to_string(left) + " left; skipped to its end");
    }
    target->next += std::min(skip, left);
    current_ = target;
  }

  InputUnit main_;
  InputUnit* current_ = nullptr;
  bool damaged_ = false;  // the last line read had characters replaced by blanks
  std::map<int, std::unique_ptr<InputUnit>> units_;
  const std::map<int, std::string>& unit_files_;
  DiagnosticList& diagnostics_;
};

}  // namespace

std::vector<CardRecord> read_card_records(const std::string& text, const std::string& name,
                                          const std::map<int, std::string>& units,
                                          DiagnosticList& diagnostics) {
  CardReader reader(text, name, units, diagnostics);
  return reader.read_all();
}

}  // namespace hsri3d
