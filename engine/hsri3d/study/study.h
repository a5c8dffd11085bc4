#pragma once
// Studies (docs/studies.md): a base scenario or deck, parameters named by the scenario's key
// paths, a design of experiments that gives every run its parameter values, and the responses
// recorded of each run. This header is the study definition: what the study file
// (study_file.cpp) says, independent of the command line, so that other front ends (the Python
// module) build one and hand it to the runner (runner.h).

#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace hsri3d::study {

// Where a study file says something: for messages "study.yaml:12:5: parameters.k.path: ...".
struct StudyPlace {
  std::string file;
  int line = 0;              // 1-based; 0 when unknown
  int column = 0;            // 1-based
  std::string key;           // key path in the study file ("parameters.cushion_k1.path")
  std::string text() const;  // "file:line:column: key"
};

// Bad input in a study (its file, its base, a value outside a field's range, a database of
// another study): every message names the study file's line and key.
class StudyError : public std::runtime_error {
 public:
  StudyError(const StudyPlace& where, const std::string& message);
  explicit StudyError(const std::string& message)
      : std::runtime_error(message), message_(message) {}
  // The place and the message apart (the Python module's hsri3d.Error attributes).
  const StudyPlace& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  StudyPlace where_;
  std::string message_;
};

// The least and the greatest probability a design draws (design.h): Random::uniform's range,
// inside which the Sobol points and the Latin hypercube's strata are kept. A distribution is read
// only when its values at both are finite, so that every value a design plans is.
inline constexpr double kLeastDraw = 0x1.0p-54;
inline constexpr double kGreatestDraw = 1.0 - 0x1.0p-53;  // the greatest double below 1

// A probability distribution of a parameter (Monte Carlo, Latin hypercube, Sobol, Saltelli):
// values are drawn through its inverse cumulative distribution from a uniform u in
// [kLeastDraw, kGreatestDraw].
struct Distribution {
  enum class Kind { Uniform, Normal, Lognormal, TruncatedNormal };
  Kind kind = Kind::Uniform;
  double a = 0.0;  // uniform: min; normal and truncated: mean; lognormal: mu of ln x
  double b = 0.0;  // uniform: max; normal and truncated: standard deviation; lognormal: sigma
  double min = 0.0, max = 0.0;  // truncated normal: the bounds
  double quantile(double u) const;
};

struct Parameter {
  enum class Kind {
    Path,            // one scenario key path or several moved together (`paths`)
    PulseAmplitude,  // every vehicle pulse's values multiplied by the value (N cards)
    PulseTime        // every vehicle pulse's times multiplied by the value (N cards)
  };
  std::string name;
  Kind kind = Kind::Path;
  std::vector<std::string> paths;  // scenario key paths ("contacts.seat_cushion.k1")
  std::string unit;                // unit of the design's values ("" for none)
  std::optional<Distribution> distribution;
  std::vector<double> levels;  // full grid: the values of this parameter
  StudyPlace where;
};

struct Design {
  enum class Kind { Grid, Cases, MonteCarlo, LatinHypercube, Sobol, Saltelli };
  Kind kind = Kind::Grid;
  // Monte Carlo, Latin hypercube and Sobol: the number of runs; Saltelli: the number of base
  // points N (the study has N * (k + 2) runs for k parameters).
  std::int64_t runs = 0;
  std::uint64_t seed = 0;
  std::vector<std::vector<double>> cases;  // explicit cases: one value per parameter
  StudyPlace where;
};

// The designs' names in the study file (design.type) and in the database (study.design).
inline constexpr std::array<std::pair<const char*, Design::Kind>, 6> kDesignNames = {{
    {"grid", Design::Kind::Grid},
    {"cases", Design::Kind::Cases},
    {"monte_carlo", Design::Kind::MonteCarlo},
    {"latin_hypercube", Design::Kind::LatinHypercube},
    {"sobol", Design::Kind::Sobol},
    {"saltelli", Design::Kind::Saltelli},
}};
inline const char* design_name(Design::Kind kind) {
  for (const auto& [name, k] : kDesignNames)
    if (k == kind) return name;
  return "";
}

struct Response {
  enum class Kind {
    ChannelMax,       // the largest value of a channel at the print points
    ChannelMin,       // the smallest
    ChannelAt,        // its value at a time (linear between print points)
    ChannelPeakTime,  // the time of its largest magnitude
    Criterion,        // a modern criterion (HIC15, 3 ms clips, belt peaks) or page 4's peak
    SeverityIndex,    // Gadd severity index of the whole run (page 4)
    ExceedCount,      // number of excursions past an X/M card tolerance (page 4)
    ExceedDuration,   // total time past that tolerance
  };
  std::string name;
  Kind kind = Kind::ChannelMax;
  long channel = 0;    // channel number (output/channels.h)
  double time = 0.0;   // ChannelAt, s
  std::string target;  // Criterion / Exceed*: the criterion's or page 4 quantity's name
  std::string unit;    // filled when the study is read
  std::string definition;
  StudyPlace where;
};

struct Study {
  std::string file;       // the study file's path ("" when built in code)
  std::string file_text;  // its text (kept in the database)
  std::string name;       // the study's name (the file's stem by default)
  std::string base_path;  // the base scenario or deck, resolved against the study file
  std::string base_text;  // the base's text as read
  std::vector<Parameter> parameters;
  Design design;
  std::vector<Response> responses;
  std::vector<long> time_history_channels;  // channels kept at every print point, on request
  StudyPlace base_where;
};

// One run of a study: its number (1-based), its parameter values in the parameters' units,
// and for a Saltelli design its place in the sample (base point, matrix).
struct PlannedRun {
  std::int64_t number = 0;
  std::vector<double> values;
  std::int64_t design_row = 0;  // Saltelli: base point j (1-based); else the run's number
  std::string design_role;      // Saltelli: "A", "B", "AB1".."ABk"; else ""
};

// A 64-bit FNV-1a hash of the study file and the base: a database belongs to one study.
std::string study_fingerprint(const Study& study);

}  // namespace hsri3d::study
