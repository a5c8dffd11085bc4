#pragma once
// Agreement of a run with the report's printed tables (data/reference/a045/*.csv): for every
// printed value (the scan slips listed in slips.csv excluded), the difference between the value
// the run prints and the value the report prints, in units of the report's last printed digit.

#include <string>
#include <vector>

#include "hsri3d/simulation/time_history.h"

namespace hsri3d {

struct ColumnAgreement {
  std::string table;  // CSV file without .csv
  std::string column;
  int values = 0;      // compared values (slips excluded)
  int slips = 0;       // values excluded as scan slips
  int within_one = 0;  // |difference| <= 1 unit of the last printed digit
  int within_five = 0;
  // largest |difference| in the column's printed units in 0-0.06, 0.06-0.12, 0.12-0.2 s
  double max_error[3] = {0, 0, 0};
  // largest |difference| in units of the last printed digit, and where
  double worst_units = 0.0;
  double worst_time = 0.0;
};

struct Agreement {
  std::vector<ColumnAgreement> columns;
  int values = 0, within_one = 0, within_five = 0, slips = 0;
  double share_within_one() const { return values ? double(within_one) / values : 0.0; }
  double share_within_five() const { return values ? double(within_five) / values : 0.0; }
};

// Compares every CSV of `reference_dir` that the output knows (output/reference_tables.h).
// Throws std::runtime_error naming the file and line on a malformed reference file.
Agreement compare_with_reference(const RunResult& run, const std::string& reference_dir);

// The agreement as a Markdown table (one row per column, then the totals).
std::string agreement_markdown(const Agreement& a);

}  // namespace hsri3d
