#pragma once
// A run rated against a test (docs/test-data.md), shared by `hsri3d correlate` and
// `hsri3d report --test`: the test read, the pairs (a mapping file, else by ISO code), our
// channels exported at 10 kHz, every pair rated. Bad input ends the program with exit code 2.

#include <fmt/format.h>

#include <iostream>
#include <string>

#include "command.h"
#include "hsri3d/correlation/correlate.h"
#include "hsri3d/testdata/export_channels.h"

namespace hsri3d::cli {

struct TestComparison {
  std::string test;  // ISO-MME data set or CSV file
  std::string map;   // mapping file, or "" for the default mapping by ISO code
  char position = '1';
  correlation::CorrelationOptions options;
};

// The test data, read before a deck is run (so that a bad data set fails fast).
inline testdata::TestData read_test_or_fail(const std::string& path) {
  try {
    return testdata::read_test_data(path);
  } catch (const testdata::TestDataError& e) {
    fail(e.what(), kExitBadInput);
  }
}

inline correlation::Correlation rate_against_test(const ResultsFile& table, const RunResult* run,
                                                  const testdata::TestData& test,
                                                  TestComparison& c) {
  try {
    std::vector<correlation::ChannelPair> pairs;
    if (!c.map.empty()) pairs = correlation::read_mapping(c.map);
    testdata::ExportOptions eo;
    eo.position = c.position;
    const auto ours = testdata::export_channels(table, run, eo);
    if (pairs.empty()) {
      pairs = correlation::default_mapping(ours, test);
      c.options.skip_unratable = true;
    }
    if (pairs.empty())
      fail(fmt::format("{}: no test channel's ISO code matches one of ours; give --map FILE "
                       "(docs/test-data.md lists our codes)",
                       c.test),
           kExitBadInput);
    correlation::Correlation result = correlation::correlate(ours, test, pairs, c.options);
    for (const auto& s : result.skipped) std::cerr << "hsri3d: not rated: " << s.reason << '\n';
    if (result.channels.empty()) fail(c.test + ": no pair could be rated", kExitBadInput);
    return result;
  } catch (const testdata::TestDataError& e) {
    fail(e.what(), kExitBadInput);
  } catch (const correlation::RatingError& e) {
    fail(e.what(), kExitBadInput);
  }
}

}  // namespace hsri3d::cli
