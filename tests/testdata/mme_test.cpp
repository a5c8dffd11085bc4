// ISO-MME data sets and CSV test files (testdata/test_data.h): the writer and reader round trip
// (also through a zip), the export's sampling and units, and bad data sets.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hsri3d/optional/zip_library.h"
#include "hsri3d/testdata/export_channels.h"
#include "hsri3d/testdata/test_data.h"
#include "hsri3d/testdata/units.h"

using namespace hsri3d;
using namespace hsri3d::testdata;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("hsri3d_testdata_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// A run with irregular integration steps (0.37 ms apart, then 0.53 ms) whose head acceleration
// is linear in time, so the 10 kHz resampling is exact: head x = 1000 t in/s^2 ... .
RunResult step_run() {
  RunResult r;
  double t = 0.0;
  for (int k = 0; t <= 0.0201; ++k) {
    StepSample s;
    s.time = t;
    s.head_acceleration_b = Vec3(1000.0 * t, -2.0, 3.0e4 * t);
    s.chest_acceleration_b = Vec3(-500.0 * t, 0.0, 0.0);
    s.belt_force = {100.0 * t, 0.0, 50.0, 0.0};
    s.relative_angles = {Vec3(0.0, -0.6 + t, 0.0), Vec3(0.0, -1.5, 0.0)};
    r.steps.push_back(s);
    t += k % 2 ? 0.00053 : 0.00037;
  }
  return r;
}

TestData exported() {
  const RunResult run = step_run();
  ResultsFile table;
  table.title = "ROUND TRIP";
  TestData d;
  d.mme_lines = export_mme_lines(table, "2026-01-01");
  d.channels = export_channels(table, &run, {});
  return d;
}

}  // namespace

TEST(Export, ChannelsFromTheStepsAreUniformSIAndCoded) {
  const TestData d = exported();
  ASSERT_FALSE(d.channels.empty());
  const TestChannel* hx = d.find_code("11HEAD000000ACX0");
  ASSERT_NE(hx, nullptr);
  EXPECT_EQ(hx->unit, "m/(s*s)");
  ASSERT_EQ(hx->series.size(), 199u);  // the last step is at 19.83 ms
  EXPECT_NEAR(hx->series.t[1] - hx->series.t[0], 1e-4, 1e-15);
  // 1000 t in/s^2 at t = 12.3 ms = 12.3 in/s^2 = 0.31242 m/s^2 (exact: linear in t).
  EXPECT_NEAR(hx->series.x[123], 12.3 * 0.0254, 1e-12);
  const TestChannel* belt = d.find_code("11SEBELE00B3FO00");
  ASSERT_NE(belt, nullptr);
  EXPECT_EQ(belt->unit, "N");
  EXPECT_NEAR(belt->series.x[100], 100.0 * 0.01 * kPoundForce, 1e-9);
  const TestChannel* pitch = d.find_code("11NECK000000ANY0");
  ASSERT_NE(pitch, nullptr);
  EXPECT_NEAR(pitch->series.x[50], -0.6 + 0.005, 1e-12);
  // Channels only the print-step table has are left out when the table lacks them.
  EXPECT_EQ(d.find_code("10VEHC000000ACX0"), nullptr);
}

TEST(Export, FilterSetsTheClassLetterAndSmooths) {
  const RunResult run = step_run();
  ExportOptions o;
  o.filter = true;
  const auto ch = export_channels(ResultsFile{}, &run, o);
  bool head = false;
  for (const auto& c : ch)
    if (c.code == "11HEAD000000ACXA") {
      head = true;
      EXPECT_EQ(c.cfc, 1000);
    }
  EXPECT_TRUE(head);
  EXPECT_EQ(filter_class_letter(180), 'C');
  EXPECT_EQ(cfc_of_filter_class('D'), 60);
  EXPECT_EQ(cfc_of_filter_class('0'), 0);
}

TEST(Mme, RoundTripEveryChannelToThePrecisionWritten) {
  const fs::path dir = scratch("roundtrip") / "set";
  const TestData d = exported();
  write_mme(dir.string(), "rt", d, 9);
  EXPECT_TRUE(fs::exists(dir / "rt.mme"));
  EXPECT_TRUE(fs::exists(dir / "Channel" / "rt.chn"));
  EXPECT_TRUE(fs::exists(dir / "Channel" / "rt.001"));
  for (const std::string& path : {dir.string(), (dir / "rt.mme").string()}) {
    const TestData back = read_mme(path);
    ASSERT_EQ(back.channels.size(), d.channels.size());
    for (std::size_t i = 0; i < d.channels.size(); ++i) {
      const auto& a = d.channels[i];
      const auto& b = back.channels[i];
      EXPECT_EQ(b.code, a.code);
      EXPECT_EQ(b.name, a.name);
      EXPECT_EQ(b.unit, a.unit);
      ASSERT_EQ(b.series.size(), a.series.size());
      for (std::size_t k = 0; k < a.series.size(); ++k) {
        // 9 significant digits: within half a unit of the 9th digit.
        EXPECT_NEAR(b.series.x[k], a.series.x[k], 5e-9 * std::abs(a.series.x[k]) + 1e-300);
        EXPECT_NEAR(b.series.t[k], a.series.t[k], 1e-12);
      }
    }
  }
  // Written again over itself: replaced whole.
  write_mme(dir.string(), "rt", d, 6);
  EXPECT_EQ(read_mme(dir.string()).channels.size(), d.channels.size());
  // Not over a folder that is not a data set.
  const fs::path other = scratch("notaset");
  spit(other / "keep.txt", "mine");
  EXPECT_THROW(write_mme(other.string(), "x", d), TestDataError);
  EXPECT_TRUE(fs::exists(other / "keep.txt"));
}

TEST(Mme, ReadsAZipOfTheDataSet) {
  const fs::path base = scratch("zip");
  const TestData d = exported();
  write_mme((base / "set").string(), "z", d);
  const std::string zpath = (base / "set.zip").string();
  int err = 0;
  zip_t* z = zip_open(zpath.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  ASSERT_NE(z, nullptr);
  for (const auto& e : fs::recursive_directory_iterator(base / "set"))
    if (e.is_regular_file()) {
      const std::string inside = "set/" + fs::relative(e.path(), base / "set").generic_string();
      zip_source_t* src = zip_source_file(z, e.path().c_str(), 0, -1);
      ASSERT_NE(src, nullptr);
      ASSERT_GE(zip_file_add(z, inside.c_str(), src, ZIP_FL_OVERWRITE), 0);
    }
  ASSERT_EQ(zip_close(z), 0);
  const TestData back = read_mme(zpath);
  ASSERT_EQ(back.channels.size(), d.channels.size());
  EXPECT_EQ(back.channels[3].code, d.channels[3].code);
  EXPECT_NEAR(back.channels[0].series.x[77], d.channels[0].series.x[77],
              5e-9 * std::abs(d.channels[0].series.x[77]));
  EXPECT_THROW(read_mme((base / "set" / "Channel" / "z.chn").string()), TestDataError);
}

TEST(Mme, BadDataSetsNameFileAndLine) {
  const fs::path dir = scratch("bad") / "set";
  write_mme(dir.string(), "b", exported());
  auto message = [&] {
    try {
      read_mme(dir.string());
    } catch (const TestDataError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const fs::path ch2 = dir / "Channel" / "b.002";
  const std::string good2 = slurp(ch2);
  // Missing channel file: the .chn line that lists it.
  fs::remove(ch2);
  std::string m = message();
  EXPECT_NE(m.find("b.chn:4:"), std::string::npos) << m;
  EXPECT_NE(m.find("missing channel file"), std::string::npos) << m;
  // Wrong number of samples: one value line fewer.
  spit(ch2, good2.substr(0, good2.rfind('\n', good2.size() - 2) + 1));
  m = message();
  EXPECT_NE(m.find("b.002:14:"), std::string::npos) << m;
  EXPECT_NE(m.find("wrong number of samples"), std::string::npos) << m;
  // Unknown unit.
  std::string bad = good2;
  bad.replace(bad.find(":m/(s*s)"), 8, ":furlong");
  spit(ch2, bad);
  m = message();
  EXPECT_NE(m.find("b.002:10:"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown unit \"furlong\""), std::string::npos) << m;
  // A value that is not a number.
  bad = good2;
  bad.replace(bad.find("\n", bad.find("Data status")) + 1, 1, "x");
  spit(ch2, bad);
  m = message();
  EXPECT_NE(m.find("b.002:20: expected a value"), std::string::npos) << m;
  // Explicit (non-uniform) time.
  bad = good2;
  bad.insert(0, "Reference channel           :explicit\n");
  spit(ch2, bad);
  m = message();
  EXPECT_NE(m.find("b.002:1: Reference channel"), std::string::npos) << m;
  spit(ch2, good2);
  EXPECT_EQ(message(), "no error");
  EXPECT_THROW(read_mme((dir / "nothing").string()), TestDataError);
}

TEST(TestCsv, UnitsConvertAndTimeMustBeUniform) {
  const fs::path dir = scratch("csv");
  spit(dir / "ok.csv",
       "# sled test 12\ntime [ms],11HEAD000000ACXA [g],belt [lb]\n0,1,10\n1,2,20\n2,4,30\n");
  const TestData d = read_test_data((dir / "ok.csv").string());
  ASSERT_EQ(d.channels.size(), 2u);
  EXPECT_EQ(d.channels[0].code, "11HEAD000000ACXA");
  EXPECT_EQ(d.channels[0].unit, "m/(s*s)");
  EXPECT_DOUBLE_EQ(d.channels[0].series.x[2], 4.0 * 9.80665);
  EXPECT_DOUBLE_EQ(d.channels[0].series.t[2], 0.002);
  EXPECT_EQ(d.channels[1].code, "");
  EXPECT_DOUBLE_EQ(d.channels[1].series.x[1], 20.0 * kPoundForce);
  auto message = [&](const std::string& text) {
    spit(dir / "bad.csv", text);
    try {
      read_test_data((dir / "bad.csv").string());
    } catch (const TestDataError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string m = message("time [s],a [N]\n0,1\n0.001,2\n0.0025,3\n");
  EXPECT_NE(m.find("bad.csv:4:"), std::string::npos) << m;
  EXPECT_NE(m.find("non-uniform time"), std::string::npos) << m;
  m = message("time [s],a [parsec]\n0,1\n");
  EXPECT_NE(m.find("bad.csv:1: column 2"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown unit \"parsec\""), std::string::npos) << m;
  m = message("time [s],a\n0,1\n");
  EXPECT_NE(m.find("no unit in brackets"), std::string::npos) << m;
  m = message("time [s],a [N]\n0,1\n0.001,abc\n");
  EXPECT_NE(m.find("bad.csv:3: column 2"), std::string::npos) << m;
}

TEST(Units, ConversionsToSI) {
  EXPECT_DOUBLE_EQ(unit_to_si("m/(s*s)")->factor, 1.0);
  EXPECT_DOUBLE_EQ(unit_to_si("g")->factor, 9.80665);
  EXPECT_EQ(unit_to_si("in-lb")->si, "Nm");
  EXPECT_NEAR(unit_to_si("in-lb")->factor, 0.112984829, 1e-9);
  EXPECT_NEAR(unit_to_si("deg")->factor, 0.017453292519943295, 1e-18);
  EXPECT_EQ(unit_to_si(" N ")->si, "N");
  EXPECT_FALSE(unit_to_si("n").has_value());
}
