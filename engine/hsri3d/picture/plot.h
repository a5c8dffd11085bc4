#pragma once
// Time-history plots like the report's Figures 20-39: one chart per channel group and unit
// (vehicle, each segment, belts, joints, contacts, energy, injury channels), drawn with cairo as
// SVG or PNG with axes, units and the run title; a reference curve (e.g. the report's printed
// values, data/reference/a045/*.csv) can be overlaid.

#include <string>
#include <vector>

#include "hsri3d/simulation/time_history.h"

namespace hsri3d::picture {

struct Series {
  std::string name;
  std::vector<double> t;   // s
  std::vector<double> v;   // in the chart's unit
  bool reference = false;  // drawn dashed, as points of the printed report
};

struct Chart {
  std::string id;         // file stem: lower case, digits, '-'
  std::string group;      // "Torso", "Belt Load", "Contact", ...
  std::string title;      // "TORSO DISPLACEMENT", ...
  std::string unit;       // "in", "g", "deg", ...
  std::string run_title;  // V card
  std::vector<Series> series;
};

class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Every channel of the run (output/channels.h) at the print step, one chart per group and unit
// (contact channels: per quantity).
std::vector<Chart> run_charts(const RunResult& run);

// A CSV of printed values: a header row naming the columns, then rows of Fortran-printed numbers
// (0.2154E+00, 38., -0.). Throws PlotError naming line and column on a malformed cell.
struct CsvTable {
  std::string name;
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const;  // -1 when absent
};
CsvTable read_reference_csv(const std::string& path);

// Comparison charts: for each reference table of output/reference_tables.h found in `dir`, one
// chart per column with the run's values and the CSV's values (reference, dashed).
std::vector<Chart> reference_charts(const RunResult& run, const std::string& dir);

// Writes a chart (width x height pixels / points). Throws PlotError on a write failure.
void write_chart_svg(const std::string& path, const Chart& chart, int width = 800,
                     int height = 450);
void write_chart_png(const std::string& path, const Chart& chart, int width = 800,
                     int height = 450);

// Round "nice" tick values covering [lo, hi] (about `count` of them).
std::vector<double> nice_ticks(double lo, double hi, int count = 6);

}  // namespace hsri3d::picture
