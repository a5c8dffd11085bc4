#pragma once
// Machine-readable results of a run (docs/results-format.md): the time histories of every
// channel (output/channels.h) at the print step, as one CSV file, in the units of the printed
// pages (inches, degrees, pounds, seconds, g), each column labelled with its unit.
//
//   line 1   # hsri3d-results-csv {"format_version":1,"hsri3d_version":...,"rows":N,...}
//   line 2   time [s],vehicle_x_disp [in],head_x_disp [in],...
//   line 3+  one row per print time, values to 10 significant digits
//
// ResultsFile is what every results file reads back into (this CSV, the JSON summary beside it,
// or the TALK3 summary file of logical unit 2) and what the query program (TALK3) asks.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "hsri3d/output/channels.h"
#include "hsri3d/simulation/time_history.h"

namespace hsri3d {

// The version of the CSV, JSON and summary-file layouts; a reader refuses any other.
inline constexpr int kResultsFormatVersion = 1;

// A results file that cannot be read, with a message that names the file and what is wrong.
class ResultsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ResultsContact {
  int number = 0;
  std::string name;
};
struct ResultsEllipsoid {
  int number = 0;
  std::string name;
  std::string segment;  // TORSO, HEAD, LEGS
};
struct ResultsMessage {
  std::string kind;   // "warning" or "fatal"
  double time = 0.0;  // s
  std::string text;
};

struct ResultsFile {
  int format_version = kResultsFormatVersion;
  std::string hsri3d_version;
  std::string title;
  std::string deck_source;
  int deck_number = 1;
  std::string scenario;  // the scenario of the run's file (JSON summary only), "" when unknown

  std::vector<channels::Channel> channels;  // the columns after time
  std::vector<double> times;                // s
  std::vector<std::vector<double>> rows;    // rows[i][j]: channels[j] at times[i], its unit

  // Known when the JSON summary or the summary file was read (a CSV alone does not say).
  bool model_known = false;
  std::vector<ResultsContact> contacts;      // contact surfaces of the run (Section 4.5.5)
  std::vector<ResultsEllipsoid> ellipsoids;  // ellipsoids of the run
  bool run_known = false;
  bool completed = false;
  double stop_time = 0.0;  // s, last established time
  std::string stop_reason;
  std::vector<ResultsMessage> messages;
  nlohmann::json controls = nlohmann::json::object();
  nlohmann::json injury = nlohmann::json::object();
  // ISO/TS 18571 ratings against a test (hsri3d correlate --summary; docs/test-data.md), written
  // to the JSON summary only when set.
  nlohmann::json correlation;
  nlohmann::json statistics = nlohmann::json::object();  // integration counts (KNTOT, ...)

  std::vector<std::string> sources;  // files read, for messages

  // Column index of a channel number, or -1.
  int column(long number) const;
  const ResultsContact* contact(int number) const;
  const ResultsEllipsoid* ellipsoid(int number) const;
};

// The results of a run in file units, every value rounded to the 10 significant digits the files
// hold (so that a table read back from any of the files equals this one exactly).
ResultsFile tabulate(const RunResult& run);
// The same, and `rows` receives csv_rows() of the table, made from the digits the rounding
// already formatted (each value is formatted once); `fingerprint`, when given (with `rows`),
// receives csv_fingerprint(*rows), hashed piece by piece as the rows are made. The hash is a
// chain of one multiplication a byte, which no processor shortens; beside the formatting of the
// values that follow, it runs in the time they take, where after them it added its own.
ResultsFile tabulate(const RunResult& run, std::string* rows, std::string* fingerprint = nullptr);

// Writes the CSV (atomically: a temporary file beside `path`, then a rename).
void write_results_csv(const std::string& path, const RunResult& run);
void write_results_csv(const std::string& path, const ResultsFile& table);
// The same with the data rows already made (csv_rows) and their fingerprint, so that writing
// the CSV and its JSON summary formats the rows once.
void write_results_csv(const std::string& path, const ResultsFile& table, const std::string& rows,
                       const std::string& fingerprint);
// The header row and the data rows exactly as the CSV holds them.
std::string csv_rows(const ResultsFile& table);

// Reads a CSV written by write_results_csv (the time histories only; see read_results in
// results_json.h for the pair with its JSON summary). Throws ResultsError.
ResultsFile read_results_csv(const std::string& path);

// The fingerprint both files of a pair carry: FNV-1a (64 bits, hex) of the CSV's header and data
// rows as written. A CSV whose rows do not match it was edited or cut short.
std::string results_fingerprint(const ResultsFile& table);
std::string csv_fingerprint(const std::string& rows);  // of csv_rows()

// FNV-1a, 64 bits (the fingerprint's hash, docs/results-format.md), of a text given in pieces:
// the same value as of the pieces joined.
class Fnv1a {
 public:
  static constexpr std::uint64_t kOffsetBasis = 14695981039346656037ull;  // the standard's
  // The basis that results files of earlier builds were written with (the standard's without
  // its last digit, a slip found in December 2026); the readers accept their fingerprints too.
  static constexpr std::uint64_t kEarlierBasis = 1469598103934665603ull;

  explicit Fnv1a(std::uint64_t basis = kOffsetBasis) : h_(basis) {}
  void add(std::string_view piece) {
    for (unsigned char c : piece) {
      h_ ^= c;
      h_ *= 1099511628211ull;
    }
  }
  std::uint64_t value() const { return h_; }
  std::string hex() const;  // the value as a fingerprint is written: 16 hex digits

 private:
  std::uint64_t h_;
};

// Whether `stated` (a results file's fingerprint) is that of the table's rows, hashed from the
// standard's basis or, for files written before it was used, from the earlier one.
bool fingerprint_matches(const std::string& stated, const ResultsFile& table);

// Values as the files write them: 10 significant digits, "nan"/"inf" for non-finite.
std::string format_value(double v);
void append_value(std::string& out, double v);
double round_value(double v);

// The program controls and the integration statistics as the JSON files carry them (keys name
// their units: "dt_max_s", "gravity_in_per_s2", ...).
nlohmann::json results_controls(const Model& model);
nlohmann::json results_statistics(const IntegrationStatistics& statistics);

// A short printable excerpt of a file's text for messages (control bytes shown as '?').
std::string excerpt(const std::string& text, size_t n = 40);

// Writes `text` to `path` through a temporary file in the same folder and a rename, so that a
// failed write never leaves half a file over a good one. Throws ResultsError.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace hsri3d
