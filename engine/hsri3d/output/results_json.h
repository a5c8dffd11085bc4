#pragma once
// The JSON summary of a run (docs/results-format.md), written beside its CSV (results_csv.h)
// with the same stem: run title, deck, hsri3d version, format version, program controls, the run's
// end (completed, or where and why it stopped), its messages, the contacts and ellipsoids, every
// channel with its unit and its peaks and their times, and the injury results (a JSON object the
// injury part computes; this file only carries it).
//
// read_results() reads any results file back: the CSV (with the JSON beside it when there is
// one), the JSON (with the CSV it names), or the TALK3 summary file (summary_file.h).

#include <nlohmann/json.hpp>
#include <string>

#include "hsri3d/output/results_csv.h"
#include "hsri3d/simulation/time_history.h"

namespace hsri3d {

// Writes the JSON summary atomically. Its "time_history" names the CSV of the same stem
// (run.json -> run.csv): write both with write_results() or with the same stem.
void write_results_json(const std::string& path, const RunResult& run,
                        const nlohmann::json& injury = nlohmann::json::object());
void write_results_json(const std::string& path, const ResultsFile& table);
// The same with the fingerprint of its CSV's rows already found (csv_fingerprint).
void write_results_json(const std::string& path, const ResultsFile& table,
                        const std::string& fingerprint);

// The text of the JSON summary write_results_json writes: `csv_name` the file name of its CSV
// and `fingerprint` that of the CSV's rows. Numbers the JSON cannot hold (NaN, infinities of a
// run that ran away) are written as null.
std::string results_json_text(const ResultsFile& table, const std::string& csv_name,
                              const std::string& fingerprint);

// Writes <stem>.csv and <stem>.json from one tabulation. `path` may be the stem or either file
// name ("out/run", "out/run.csv", "out/run.json").
void write_results(const std::string& path, const RunResult& run,
                   const nlohmann::json& injury = nlohmann::json::object());

// Peaks of one column: the largest and smallest value and the first time of each, and the one of
// larger magnitude ("peak"). Non-finite values are skipped; found is false when none is left.
struct ChannelPeaks {
  bool found = false;
  double max = 0.0, max_time = 0.0;
  double min = 0.0, min_time = 0.0;
  double peak = 0.0, peak_time = 0.0;
};
ChannelPeaks channel_peaks(const ResultsFile& table, size_t column);

// Reads the JSON summary and the CSV it names (which must carry the same fingerprint).
ResultsFile read_results_json(const std::string& path);

// An integer field of a results or summary file (a deck, contact or ellipsoid number): a JSON
// integer within int's range. nlohmann's get<int>() converts a float such as 1e300 unchecked
// (undefined behaviour); this throws nlohmann's type_error instead, which the readers report as
// a corrupt file.
int json_integer(const nlohmann::json& v);

// Reads any results file: CSV, JSON or summary file, told apart by their contents. A path that
// does not exist is tried with ".json", ".csv" and ".summary" added. Throws ResultsError with a
// message that names the file and what is wrong (missing, empty, foreign, corrupt, wrong format
// version, a pair from different runs).
ResultsFile read_results(const std::string& path);

}  // namespace hsri3d
