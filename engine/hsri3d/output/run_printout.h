#pragma once
// The printed output of one deck as `hsri3d run` writes it (report 4.2): the input data pages
// (unless T card field 3 says not), the output data pages, the injury data pages, the run's
// messages and, when it stopped early, where and why. The program and the Python module
// (result.write) both write it with this function, so their pages are the same.

#include <string>

#include "hsri3d/injury/injury.h"
#include "hsri3d/model/model.h"
#include "hsri3d/simulation/time_history.h"

namespace hsri3d {

// The pages of one deck; `date` goes in every page heading.
std::string run_printout(const Model& model, const RunResult& result, const InjuryReport& injury,
                         const std::string& date);

// Today's date as the 1971 program printed it in its page headings ("FEB 23, 1971").
std::string printout_date();

}  // namespace hsri3d
