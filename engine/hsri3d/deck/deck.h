#pragma once
// Reading a data deck (report 4.1): text -> card records (card.h) -> one hsri3d::Model per
// deck (compiler.h). Several decks may follow each other in one input, each ended by a Z card;
// a later deck changes only what its cards name.
//
// Errors are collected over the whole input and thrown together as one DeckError: a bad deck
// never yields a Model. Warnings ("ILLEGAL CARD SKIPPED", "TABLE NO. n LAST TIME SEGMENT
// EXTENDED TO TMAX.", ...) come back with the decks.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hsri3d/deck/card.h"
#include "hsri3d/deck/diagnostic.h"
#include "hsri3d/model/model.h"

namespace hsri3d {

struct DeckSet {
  std::vector<Model> decks;              // one per Z card, in order
  std::vector<DeckDiagnostic> warnings;  // in reading order
  std::vector<CardRecord> cards;         // every card read, in reading order (input echo)
};

// `units` maps the logical unit numbers 0-9 of Q cards to files.
DeckSet read_deck_file(const std::string& path, const std::map<int, std::string>& units = {});
DeckSet read_deck_text(const std::string& text, const std::string& name,
                       const std::map<int, std::string>& units = {});

// Compiles card records (from a deck or a scenario) into their decks; problems go to
// `diagnostics` (the caller throws).
DeckSet compile_card_records(std::vector<CardRecord> cards, const std::string& name,
                             DiagnosticList& diagnostics);

// The deck of `cards` (records of one deck, ended by its Z card; the ones after it are not read)
// compiled as compile_card_records compiles it, without copying the records: a study's run is
// its base's records with a few of them rewritten (study/variant.h). nullopt when the deck has
// errors (they are in `diagnostics`) or no Z card.
std::optional<Model> compile_deck_records(const std::vector<const CardRecord*>& cards,
                                          const std::string& name, DiagnosticList& diagnostics);

// One line describing a compiled deck (hsri3d check), units labelled.
std::string deck_summary(const Model& model);

}  // namespace hsri3d
