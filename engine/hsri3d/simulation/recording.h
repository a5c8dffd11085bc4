#pragma once
// Recording (the report's STASH): what an established evaluation of the three-segment occupant
// gives the outputs. Every established point gives a StepSample (the injury channels); those on
// a print time give a PrintPoint (the printed pages, Tables 10-15). New negative-permanent-set
// warnings become messages in the report's words, once per interaction and belt segment.

#include <optional>
#include <vector>

#include "hsri3d/mechanics/occupant.h"
#include "hsri3d/simulation/state.h"
#include "hsri3d/simulation/time_history.h"

namespace hsri3d {

// The print time of an established time t (STASH): within the time epsilon of a multiple k of
// the print step, and not beyond the final time, it is printed as k times the print step.
// Nothing for any other time.
std::optional<double> print_time(const Model& m, double t);

PrintPoint print_point(const ThreeSegmentOccupant& occupant, const Evaluation& ev);
StepSample step_sample(const ThreeSegmentOccupant& occupant, const Evaluation& ev);

// Appends to `messages` the warnings of `ev` not given before, and notes them in `state`.
void take_new_warnings(const Evaluation& ev, OccupantState& state,
                       std::vector<RunMessage>& messages);

}  // namespace hsri3d
