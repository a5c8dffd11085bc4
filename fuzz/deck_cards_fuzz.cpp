// The card layer of the deck reader (deck/card.h): any bytes -> card records and diagnostics.
// Q cards name logical units; none is mapped here, so a Q card is an error, never a file read.
#include "fuzz_common.h"
#include "hsri3d/deck/card.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  hsri3d::DiagnosticList diagnostics;
  try {
    const auto cards =
        hsri3d::read_card_records(hsri3d::fuzz::as_text(data, size), "fuzz.deck", {}, diagnostics);
    for (const auto& c : cards)
      if (c.text.size() != 80) hsri3d::fuzz::finding("a card record is not 80 columns");
  } catch (...) {
    // The card layer reports through the diagnostic list and never throws.
    hsri3d::fuzz::unexpected_exception();
  }
  for (const auto& d : diagnostics.items())
    if (d.where.file != "fuzz.deck" || d.where.line < 0 || d.message.empty())
      hsri3d::fuzz::finding("a diagnostic that does not name the file: " + d.text());
  return 0;
}
