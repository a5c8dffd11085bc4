#include "hsri3d/output/run_printout.h"

#include <ctime>
#include <sstream>

#include "hsri3d/output/injury_pages.h"
#include "hsri3d/output/page.h"
#include "hsri3d/output/printed_input.h"
#include "hsri3d/output/printed_output.h"

namespace hsri3d {

std::string run_printout(const Model& model, const RunResult& result, const InjuryReport& injury,
                         const std::string& date) {
  std::ostringstream out;
  PageWriter pages(out, model.title, date);
  if (model.switches.list_input) write_input_pages(pages, model);
  write_output_pages(pages, result);
  write_injury_pages(pages, result, injury);
  for (const auto& m : result.messages) out << ' ' << m.text << '\n';
  if (!result.completed)
    out << " RUN STOPPED AT TIME = " << result.stop_time << ": " << result.stop_reason << '\n';
  return out.str();
}

std::string printout_date() {
  static const char* months[] = {"JAN", "FEB", "MAR", "APR", "MAY", "JUN",
                                 "JUL", "AUG", "SEP", "OCT", "NOV", "DEC"};
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  return std::string(months[tm.tm_mon]) + " " + std::to_string(tm.tm_mday) + ", " +
         std::to_string(1900 + tm.tm_year);
}

}  // namespace hsri3d
