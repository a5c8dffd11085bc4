#include "hsri3d/deck/deck.h"

#include <fstream>
#include <sstream>

#include "hsri3d/deck/compiler.h"

namespace hsri3d {

std::string DeckDiagnostic::text() const {
  std::ostringstream s;
  if (!key.empty()) {
    s << where.file << ':' << where.line;
    if (where.column_begin > 0) s << ':' << where.column_begin;
    s << ": " << (is_error() ? "error" : "warning") << ": " << key;
    if (!field_meaning.empty()) s << " (" << field_meaning << ')';
    s << ": " << message;
    return s.str();
  }
  s << where.file << ':' << where.line << ": " << (is_error() ? "error" : "warning") << ": ";
  if (card != ' ' && card != '\0') {
    s << "card " << card;
    if (!card_kind.empty()) s << ' ' << card_kind;
    if (field > 0) {
      s << " field " << field;
      if (!field_meaning.empty()) s << " (" << field_meaning << ')';
    }
    s << ": ";
  }
  s << message;
  return s.str();
}

namespace {
std::string join(const std::vector<DeckDiagnostic>& list) {
  std::string out;
  for (const auto& d : list) {
    if (!out.empty()) out += '\n';
    out += d.text();
  }
  return out;
}
}  // namespace

DeckError::DeckError(std::vector<DeckDiagnostic> diagnostics)
    : std::runtime_error(join(diagnostics)), diagnostics_(std::move(diagnostics)) {}

int DeckError::error_count() const {
  int n = 0;
  for (const auto& d : diagnostics_) n += d.is_error() ? 1 : 0;
  return n;
}

std::vector<DeckDiagnostic> DiagnosticList::warnings() const {
  std::vector<DeckDiagnostic> w;
  for (const auto& d : items_)
    if (!d.is_error()) w.push_back(d);
  return w;
}

DeckSet compile_card_records(std::vector<CardRecord> cards, const std::string& name,
                             DiagnosticList& diagnostics) {
  DeckSet set;
  set.cards = std::move(cards);
  DeckCompiler compiler(diagnostics);
  for (const CardRecord& card : set.cards) {
    if (card.kind == CardKind::Standard && card.letter == 'Z') {
      if (auto model = compiler.finish(card)) {
        model->source = name;  // the main input, even when the Z card came from a Q unit
        set.decks.push_back(std::move(*model));
      }
    } else {
      compiler.apply(card);
    }
  }
  if (compiler.cards_in_open_deck() > 0) {
    DeckDiagnostic d;
    d.where = compiler.open_deck_start();
    d.message = "the deck that begins here has no Z card; every deck must end with a Z card";
    diagnostics.add(std::move(d));
  } else if (set.decks.empty() && diagnostics.error_count() == 0) {
    DeckDiagnostic d;
    d.where = SourceLocation{name, 0, 0, 0};
    d.message = "the input holds no data deck (no cards ended by a Z card)";
    diagnostics.add(std::move(d));
  }
  return set;
}

std::optional<Model> compile_deck_records(const std::vector<const CardRecord*>& cards,
                                          const std::string& name, DiagnosticList& diagnostics) {
  DeckCompiler compiler(diagnostics);
  for (const CardRecord* card : cards) {
    if (card->kind == CardKind::Standard && card->letter == 'Z') {
      std::optional<Model> model = compiler.finish(*card);
      if (model) model->source = name;
      return model;
    }
    compiler.apply(*card);
  }
  return std::nullopt;
}

DeckSet read_deck_text(const std::string& text, const std::string& name,
                       const std::map<int, std::string>& units) {
  DiagnosticList diagnostics;
  DeckSet set =
      compile_card_records(read_card_records(text, name, units, diagnostics), name, diagnostics);
  if (diagnostics.error_count() > 0) throw DeckError(diagnostics.items());
  set.warnings = diagnostics.warnings();
  return set;
}

DeckSet read_deck_file(const std::string& path, const std::map<int, std::string>& units) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    DeckDiagnostic d;
    d.where = SourceLocation{path, 0, 0, 0};
    d.message = "cannot open the deck file";
    throw DeckError({d});
  }
  std::ostringstream s;
  s << in.rdbuf();
  return read_deck_text(s.str(), path, units);
}

std::string deck_summary(const Model& m) {
  int ellipsoids = 0, contacts = 0, points = 0, belts = 0;
  for (const auto& e : m.ellipsoids) ellipsoids += e.present ? 1 : 0;
  for (const auto& c : m.contacts)
    if (c.present) {
      ++contacts;
      points += static_cast<int>(c.keyframes.size());
    }
  for (const auto& b : m.belts) belts += b.used ? 1 : 0;
  std::ostringstream s;
  s << m.source << " deck " << m.deck_number << ": \"" << m.title << "\", T_max "
    << m.switches.t_max << " s, max step " << m.controls.dt_max << " s, print step "
    << m.controls.dt_print << " s, " << ellipsoids << " ellipsoids, " << contacts << " contacts ("
    << points << " time points), " << belts << " belt segments used, table points";
  for (const auto& t : m.acceleration_tables) s << ' ' << t.points.size();
  double mass = 0;
  for (const auto& seg : m.segments) mass += seg.mass;
  s << ", occupant weight " << mass * kStandardGravity << " lb";
  return s.str();
}

}  // namespace hsri3d
