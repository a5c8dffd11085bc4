#pragma once
// The printed injury pages: Table 15 pages 2-5 and a page of modern criteria, part "INJURY DATA"
// (subroutines DESCPT and PAGE4 of Table 23). The quantities come from injury/injury.h.

#include "hsri3d/injury/injury.h"
#include "hsri3d/output/page.h"

namespace hsri3d {

void write_injury_pages(PageWriter& pages, const RunResult& run, const InjuryReport& report);

}  // namespace hsri3d
