// Pairs and their ratings (correlation/correlate.h): the default mapping by ISO code, mapping
// files, filter matching, unit checks and the JSON the summary and the report read.
#include "hsri3d/correlation/correlate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace hsri3d;
using namespace hsri3d::correlation;
using testdata::TestChannel;
using testdata::TestData;
using testdata::TestDataError;

namespace {

TestChannel channel(const std::string& code, const std::string& name, const std::string& unit,
                    double scale, double dt = 1e-4) {
  TestChannel c;
  c.code = code;
  c.name = name;
  c.unit = unit;
  for (int k = 0; k * dt <= 0.1 + 1e-12; ++k) {
    const double t = k * dt;
    c.series.t.push_back(t);
    c.series.x.push_back(scale * std::sin(3.14159265358979 * t / 0.1));
  }
  return c;
}

}  // namespace

TEST(Correlate, DefaultMappingByCodeIgnoresTheFilterClass) {
  const std::vector<TestChannel> ours = {channel("11HEAD000000ACX0", "head x", "m/(s*s)", 100),
                                         channel("11CHST000000ACX0", "chest x", "m/(s*s)", 50)};
  TestData test;
  test.source = "sled";
  test.channels = {channel("11HEAD000000ACXA", "Head X", "m/(s*s)", 100, 5e-4),
                   channel("", "no code", "N", 1),
                   channel("11PELV000000ACX0", "pelvis", "m/(s*s)", 1)};
  const auto pairs = default_mapping(ours, test);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].ours, "11HEAD000000ACX0");
  EXPECT_EQ(pairs[0].test, "11HEAD000000ACXA");
  const Correlation c = correlate(ours, test, pairs);
  ASSERT_EQ(c.channels.size(), 1u);
  // The test is CFC 1000 (code letter A): ours was filtered alike; a smooth 5 Hz half sine is
  // unchanged by it, so the pair still rates (nearly) 1.
  EXPECT_EQ(c.channels[0].cfc, 1000);
  EXPECT_GT(c.channels[0].rating.rating, 0.99);
  EXPECT_DOUBLE_EQ(c.mean_rating, c.channels[0].rating.rating);
  const auto j = correlation_to_json(c, {}, true);
  EXPECT_EQ(j["standard"], "ISO/TS 18571");
  EXPECT_EQ(j["test"], "sled");
  const auto& ch = j["channels"][0];
  for (const char* key : {"corridor", "phase", "magnitude", "slope", "rating", "time_shift_s"})
    EXPECT_TRUE(ch[key].is_number()) << key;
  EXPECT_EQ(ch["grade"], "excellent");
  EXPECT_EQ(ch["ours"]["code"], "11HEAD000000ACX0");
  EXPECT_EQ(ch["curves"]["ours"]["t"].size(), ch["curves"]["ours"]["x"].size());
  EXPECT_EQ(ch["curves"]["test"]["x"].size(), 201u);
  EXPECT_EQ(j["parameters"]["weights"]["corridor"], 0.4);
  EXPECT_FALSE(correlation_to_json(c, {})["channels"][0].contains("curves"));
}

TEST(Correlate, MappingFileByNameAndItsErrors) {
  const auto dir = std::filesystem::temp_directory_path() / "hsri3d_mapping";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "ok.map") << "# pairs\nchest x = Belt B  # by names\n\n";
  const auto pairs = read_mapping((dir / "ok.map").string());
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].ours, "chest x");
  EXPECT_EQ(pairs[0].test, "Belt B");
  EXPECT_EQ(pairs[0].line, 2);
  std::ofstream(dir / "bad.map") << "a = b\n = b\n";
  try {
    read_mapping((dir / "bad.map").string());
    ADD_FAILURE() << "no error";
  } catch (const TestDataError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.map:2:"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "empty.map") << "# nothing\n";
  EXPECT_THROW(read_mapping((dir / "empty.map").string()), TestDataError);
  // Units must agree.
  const std::vector<TestChannel> ours = {channel("", "chest x", "m/(s*s)", 50)};
  TestData test;
  test.channels = {channel("", "Belt B", "N", 50)};
  try {
    correlate(ours, test, pairs);
    ADD_FAILURE() << "no error";
  } catch (const TestDataError& e) {
    EXPECT_NE(std::string(e.what()).find("mapping line 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("in N"), std::string::npos) << e.what();
  }
  EXPECT_THROW(correlate(ours, test, {{"nobody", "Belt B", 3}}), TestDataError);
  // A reference zero throughout cannot be rated: an error, or skipped with its reason.
  TestData quiet;
  quiet.channels = {channel("", "zero", "m/(s*s)", 0.0)};
  const std::vector<ChannelPair> zero_pair = {{"chest x", "zero", 0}};
  EXPECT_THROW(correlate(ours, quiet, zero_pair), RatingError);
  CorrelationOptions skip;
  skip.skip_unratable = true;
  const Correlation c = correlate(ours, quiet, zero_pair, skip);
  EXPECT_TRUE(c.channels.empty());
  ASSERT_EQ(c.skipped.size(), 1u);
  EXPECT_NE(c.skipped[0].reason.find("zero over the interval"), std::string::npos);
  EXPECT_EQ(correlation_to_json(c, skip)["skipped"].size(), 1u);
}
