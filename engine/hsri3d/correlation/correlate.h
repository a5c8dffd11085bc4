#pragma once
// A run held against a test: which of our channels compares with which test channel (a mapping
// file, or by ISO channel code when both sides carry one), each pair rated by ISO/TS 18571, and
// the ratings as JSON for the summary and the HTML report. docs/test-data.md.

#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hsri3d/correlation/iso18571.h"
#include "hsri3d/testdata/test_data.h"

namespace hsri3d::correlation {

struct ChannelPair {
  std::string ours;  // our channel: its ISO code (export_channels) or its name
  std::string test;  // the test channel: its ISO code or its name
  int line = 0;      // of the mapping file, 0 for the default mapping
};

// A mapping file: one pair a line, "OURS = TEST" (each an ISO code or a channel name), '#'
// starts a comment. Throws testdata::TestDataError naming file and line.
std::vector<ChannelPair> read_mapping(const std::string& path);

// The default mapping: every test channel with an ISO code whose code equals one of ours in the
// first 15 characters (all but the filter class).
std::vector<ChannelPair> default_mapping(const std::vector<testdata::TestChannel>& ours,
                                         const testdata::TestData& test);

struct CorrelationOptions {
  double t_start = std::numeric_limits<double>::quiet_NaN();  // s; NaN: the common start
  double t_end = std::numeric_limits<double>::quiet_NaN();    // s; NaN: the common end
  // Filter our channel with the test channel's class (its header's CFC, else its code's filter
  // class letter) before rating, so that both curves are filtered alike.
  bool match_filter = true;
  // Pairs that cannot be rated (a reference zero over the interval, an interval not covered):
  // skipped with their reason (true; used for the default mapping, where a quiet channel such as
  // a lateral acceleration of a frontal test is normal) or an error (false; a mapping file's
  // pairs were asked for by name).
  bool skip_unratable = false;
  Iso18571Parameters parameters;
};

struct ChannelRating {
  ChannelPair pair;
  std::string ours_code, ours_name, test_code, test_name, unit;
  int cfc = 0;  // class our channel was filtered with to match the test (0: none)
  Iso18571Rating rating;
  injury::Series ours, test;  // the two curves as rated (SI), for overlays
};

struct SkippedPair {
  ChannelPair pair;
  std::string reason;
};

struct Correlation {
  std::string test_source;
  std::vector<ChannelRating> channels;
  std::vector<SkippedPair> skipped;
  double mean_rating = 0.0;  // mean of the channels' overall ratings
  double min_rating = 0.0;
};

// Rates every pair; throws testdata::TestDataError for a pair whose channel is not found or whose
// units differ, and RatingError (with the pair named) when a rating cannot be made.
Correlation correlate(const std::vector<testdata::TestChannel>& ours,
                      const testdata::TestData& test, const std::vector<ChannelPair>& pairs,
                      const CorrelationOptions& options = {});

// {"standard": "ISO/TS 18571", "parameters": {...}, "channels": [...], "mean_rating": ...}
// `curves`: also each pair's two curves (time in s, values in the unit), for the report.
nlohmann::json correlation_to_json(const Correlation& c, const CorrelationOptions& options,
                                   bool curves = false);

}  // namespace hsri3d::correlation
