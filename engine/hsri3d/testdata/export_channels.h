#pragma once
// Our channels as ISO/TS 13499 channels: which of a run's quantities are exported, under which
// channel code (test object, position, main location, fine locations 1-3, physical dimension,
// direction, filter class), in which SI unit and with which channel frequency class. The
// mapping is documented in docs/test-data.md (table "Channel codes").

#include <functional>
#include <string>
#include <vector>

#include "hsri3d/output/results_csv.h"
#include "hsri3d/simulation/time_history.h"
#include "hsri3d/testdata/test_data.h"

namespace hsri3d::testdata {

struct ExportSpec {
  std::string code;     // 16 characters; the position digit and filter class are set on export
  std::string name;     // "Head c.g. acceleration X (head axes)"
  std::string key;      // results column (output/channels.h), or several summed with '+'
  std::string unit;     // SI unit (ISO-MME spelling)
  double factor = 1.0;  // SI value = factor x results-file value
  int cfc = 0;          // the class the channel is filtered with when filtering is asked for
  std::string reference_system = "local";
  // The quantity on the integration steps, already in SI; empty when only the print step has it.
  std::function<double(const StepSample&)> step;
};

// The exported channels, the occupant at seat position `position` ('1' front left ... '9').
std::vector<ExportSpec> export_specs(char position = '1');

struct ExportOptions {
  double rate = 10000.0;  // Hz, uniform sampling of the exported channels
  bool filter = false;    // filter each channel with its CFC (SAE J211 / ISO 6487)
  char position = '1';    // seat position digit of the channel codes
};

// The channels of a run: from its integration steps where the run recorded them (`run` given
// with steps) and from the print-step results table otherwise, resampled by linear interpolation
// onto t0, t0 + 1/rate, ... up to the last time, converted to SI and, when asked, filtered.
// Channels whose results columns the table lacks are left out.
std::vector<TestChannel> export_channels(const ResultsFile& table, const RunResult* run,
                                         const ExportOptions& options);

// The .mme lines of an exported run (data format, test number, title, date, program, source).
std::vector<std::pair<std::string, std::string>> export_mme_lines(const ResultsFile& table,
                                                                  const std::string& date);

}  // namespace hsri3d::testdata
