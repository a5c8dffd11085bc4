#pragma once
// Writing card decks: numbers into the columns of a field as Table 4 allows them, and card
// records back into 80-column lines. A number written here reads back as the same double when
// it fits its field (every number a deck gave does); a longer one (an SI value converted to
// inches) is rounded to the most significant digits the field holds.

#include <string>
#include <vector>

#include "hsri3d/deck/card.h"

namespace hsri3d::scenario {

// The text of `v` in a field `width` columns wide: left-adjusted with a decimal point, or
// right-adjusted in E-format when only that fits.
std::string format_field(double v, int width);

// The shortest text that reads back as `v` ("19.4", "1e-07"), for scenarios.
std::string shortest(double v);

// A card line of `kind` with the given field texts (field number -> text), letter in column 1 for
// standard cards.
std::string card_line(CardKind kind, char letter,
                      const std::vector<std::pair<int, std::string>>& fields);

// The deck text of card records (their `text`), one line each.
std::string deck_text(const std::vector<CardRecord>& cards);

}  // namespace hsri3d::scenario
