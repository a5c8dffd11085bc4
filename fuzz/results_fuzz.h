#pragma once
// The results readers (output/results_csv.h, results_json.h, summary_file.h), entered as the
// query program enters them: read_results() on a file, which tells CSV, JSON and summary file
// apart by their contents. Each target writes its input to a file of its own kind; the JSON
// target's input also carries the CSV the JSON names (after kCsvSeparator), so that both halves
// of a pair are fuzzed.

#include <cmath>
#include <string>

#include "fuzz_common.h"
#include "hsri3d/output/results_json.h"

namespace hsri3d::fuzz {

inline constexpr std::string_view kCsvSeparator = "\n#hsri3d-fuzz: the CSV beside it\n";

// What a reader that succeeded must have given: one row of the declared width per time.
inline void check_results(const ResultsFile& r) {
  if (r.rows.size() != r.times.size()) finding("results: rows and times differ in number");
  for (const auto& row : r.rows)
    if (row.size() != r.channels.size()) finding("results: a row of the wrong width");
}

inline void read_results_from(const std::string& path) {
  try {
    check_results(read_results(path));
  } catch (const ResultsError& e) {
    if (std::string(e.what()).empty()) finding("results: an error without a message");
  } catch (...) {
    unexpected_exception();
  }
}

}  // namespace hsri3d::fuzz
