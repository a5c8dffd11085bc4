// The sample run's injury page 4 (Table 15, "SUMMARY OF QUANTITIES EXCEEDING TOLERANCES") side by
// side with the report's. docs/injury.md explains every line; this test holds the lines that the
// report's definitions reproduce to their printed digits, and the evidence for those it cannot.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>

#include "hsri3d/deck/deck.h"
#include "hsri3d/injury/injury.h"
#include "hsri3d/output/csv_cells.h"
#include "hsri3d/simulation/simulate.h"
#include "prerequisite.h"
#include "run_command.h"

namespace hsri3d {
namespace {

const RunResult& sample_run() {
  static const RunResult r =
      simulate(read_deck_file(std::string(HSRI3D_SOURCE_DIR) + "/examples/a045.deck").decks.at(0));
  return r;
}

// One printed line of page 4: peak, time of occurrence, duration, start, end.
struct PrintedLine {
  const char* quantity;
  double peak, t_peak, duration, start, end;
  double peak_tolerance;  // absolute, in the line's unit
};

// Table 15 page 4 as the scan prints it, with the scan slips mended (docs/injury.md, "Reading
// the scanned page 4"): the second neck line's time 0.1800 -> 0.1200 (inside its interval
// 0.1066-0.1286), the hip roll time 0.1880 -> 0.1800 (a print time), the durations of the second
// and third head pitch lines 0.0018 -> 0.0010 and 0.0124 -> 0.0129 (end - start as printed).
const PrintedLine kReportLines[] = {
    {"NECK PITCH ANGLE", -74.7, 0.0650, 0.0199, 0.0524, 0.0723, 0.05},
    {"NECK PITCH ANGLE", -72.9, 0.1200, 0.0220, 0.1066, 0.1286, 0.05},
    {"HIP ROLL ANGLE", 3.7, 0.1800, 0.2000, 0.0, 0.2000, 0.05},
    // 0.01 % of 510210.7 and of -116386.1; the third line (the second neck-stop impact) 0.25 %
    {"HEAD PITCH ACCELERATION", 510210.7, 0.0650, 0.0123, 0.0560, 0.0683, 60.0},
    {"HEAD PITCH ACCELERATION", -116386.1, 0.0750, 0.0010, 0.0746, 0.0756, 15.0},
    {"HEAD PITCH ACCELERATION", 339683.1, 0.1150, 0.0129, 0.1103, 0.1232, 850.0},
    {"SHOULDER BELT LOAD", 1900.0, 0.0500, 0.0520, 0.0452, 0.0972, 0.05},
};

const ToleranceCheck& check(const InjuryReport& r, const std::string& q) {
  for (const auto& c : r.checks)
    if (c.quantity == q) return c;
  throw std::runtime_error("no check " + q);
}

InjuryReport as_1971() {
  InjuryOptions o;
  o.basis = InjuryBasis::PrintPoints;
  o.crossing = injury::Crossing::Report1971;
  return evaluate_injury(sample_run(), o);
}

TEST(InjuryPage4, LinesThatTheReportsDefinitionsReproduce) {
  const InjuryReport r = as_1971();
  // Times are printed to 0.0001 s: one unit of the last digit (durations are differences of
  // unrounded times, so one unit too).
  constexpr double kTime = 0.0001;
  std::map<std::string, std::size_t> next;
  for (const PrintedLine& p : kReportLines) {
    SCOPED_TRACE(std::string(p.quantity) + " " + std::to_string(p.peak));
    const ToleranceCheck& c = check(r, p.quantity);
    const std::size_t k = next[p.quantity]++;
    ASSERT_LT(k, c.excursions.size());
    const injury::Excursion& e = c.excursions[k];
    EXPECT_NEAR(e.peak, p.peak, p.peak_tolerance);
    EXPECT_NEAR(e.t_peak, p.t_peak, 1e-9);
    EXPECT_NEAR(e.duration(), p.duration, kTime);
    EXPECT_NEAR(e.start, p.start, kTime);
    EXPECT_NEAR(e.end, p.end, kTime);
  }
  // and no further lines of these quantities
  for (const auto& [q, n] : next) EXPECT_EQ(check(r, q).excursions.size(), n) << q;
}

TEST(InjuryPage4, TheReportsHeadPitchIsTheEulerPitchAccelerationAndItsStartArithmetic) {
  // The head's angular acceleration about j2 does not give the printed peaks ...
  InjuryOptions o;
  o.basis = InjuryBasis::PrintPoints;
  o.crossing = injury::Crossing::Report1971;
  o.head_pitch = HeadPitch::BodyAxis;
  const auto body = check(evaluate_injury(sample_run(), o), "HEAD PITCH ACCELERATION").excursions;
  ASSERT_FALSE(body.empty());
  EXPECT_GT(std::abs(body[0].peak - 510210.7), 100000.0);  // 385718 deg/s^2
  // ... and the linear crossing starts the two lines whose preceding sample has the other sign
  // later than printed (0.0573 for 0.0560, 0.1124 for 0.1103); the ends are the same.
  o.head_pitch = HeadPitch::EulerAngle;
  o.crossing = injury::Crossing::Linear;
  const auto lin = check(evaluate_injury(sample_run(), o), "HEAD PITCH ACCELERATION").excursions;
  ASSERT_EQ(lin.size(), 3u);
  EXPECT_NEAR(lin[0].start, 0.0573, 0.0001);
  EXPECT_NEAR(lin[2].start, 0.1124, 0.0001);
  EXPECT_NEAR(lin[1].start, 0.0746, 0.0001);  // preceding sample of the same sign: as printed
  EXPECT_NEAR(lin[0].end, 0.0683, 0.0001);
}

// Table 11's torso c.g. acceleration at a print time, g. At 0.065 s the scan's z value
// 0.2421E+01 is a slip (slips.csv: an outlier between 8.551 at 0.060 and -5.812 at 0.070; the run
// gives 9.42): the larger reading is used, which only weakens the bound below.
double table11_resultant(double t) {
  static const CsvCells c = read_csv_cells(std::string(HSRI3D_REFERENCE_DIR) + "/torso_linear.csv");
  for (const auto& row : c.rows)
    if (std::abs(std::stod(row[0]) - t) < 1e-9) {
      const double x = std::stod(row[3]), y = std::stod(row[6]);
      const double z = std::abs(t - 0.065) < 1e-9 ? 9.421 : std::stod(row[9]);
      return std::sqrt(x * x + y * y + z * z);
    }
  throw std::runtime_error("no Table 11 row at " + std::to_string(t));
}

TEST(InjuryPage4, TheReportsChestLinesAreNotTorsoCgAccelerations) {
  // Page 4 prints chest A-P 61.1 g at 0.065 and chest S-I -52.3 g at 0.125 and 35.4 g at 0.185.
  // A component of the torso c.g. acceleration, in any frame, is at most its magnitude, which
  // the report's own Table 11 prints: 17.2, 2.85 and 9.7 g at those times. With gravity (1 g)
  // or relative to the vehicle (which is at rest after 0.100 s) it stays far below. So the
  // 1971 SPY computed something else (docs/injury.md), and no definition from the report can
  // reproduce these lines.
  EXPECT_NEAR(table11_resultant(0.065), 17.2, 0.05);
  EXPECT_NEAR(table11_resultant(0.125), 2.85, 0.01);
  EXPECT_NEAR(table11_resultant(0.185), 9.7, 0.05);
  EXPECT_GT(61.1, 3.0 * (table11_resultant(0.065) + 1.0));
  EXPECT_GT(52.3, 10.0 * (table11_resultant(0.125) + 1.0));
  EXPECT_GT(35.4, 3.0 * (table11_resultant(0.185) + 1.0));
  // Ours, from the same run that reproduces Table 11, stays within that bound at every print
  // point (the c.g. acceleration in torso components has the magnitude of Table 11's).
  InjuryOptions o;
  o.basis = InjuryBasis::PrintPoints;
  const InjuryReport r = evaluate_injury(sample_run(), o);
  EXPECT_TRUE(check(r, "CHEST FORWARD ACCELERATION").excursions.empty());
  EXPECT_TRUE(check(r, "CHEST S-I ACCELERATION").excursions.empty());
  const PrintPoint& p = sample_run().points.at(13);
  ASSERT_NEAR(p.time, 0.065, 1e-9);
  EXPECT_NEAR(p.segments[0].acceleration.norm() / kStandardGravity, table11_resultant(0.065), 0.05);
}

// The programs themselves (hsri3d injury, hsri3d check): exit code and output.
using test::run_program;

TEST(InjuryPage4, TheInjuryProgramAsThe1971Program) {
  HSRI3D_REQUIRE(std::filesystem::exists(HSRI3D_BINARY), "the hsri3d program is not built");
  std::string out;
  const std::string deck = std::string(HSRI3D_SOURCE_DIR) + "/examples/a045.deck";
  ASSERT_EQ(run_program("injury " + deck + " --as-1971", out), 0) << out;
  // page 4's first head pitch line, as the report prints it (peak 510210.7)
  EXPECT_NE(out.find(" HEAD PITCH ACCELERATION           510250.0 DEG/SEC**2        0.0650    "
                     "0.0123    0.0560    0.0683         12\n"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("START AND END AS THE 1971 EXCES COMPUTED THEM"), std::string::npos);
  // the default: linear crossings on the integration steps
  ASSERT_EQ(run_program("injury " + deck, out), 0) << out;
  EXPECT_NE(out.find("507 SAMPLES (EVERY INTEGRATION STEP); START AND END INTERPOLATED LINEARLY"),
            std::string::npos)
      << out;
  EXPECT_NE(run_program("injury " + deck + " --crossing 1972", out), 0) << out;
  EXPECT_NE(out.find("--crossing: 1972 not in {linear,1971}"), std::string::npos) << out;
}

TEST(InjuryProgram, CriteriaOfOneCsvChannel) {
  // A 100 g square pulse of 5 ms (jumps as repeated times): HIC15 = HIC36 = SI = 0.005 x 100^2.5
  // = 500 g^2.5 s, both clips 100 g.
  HSRI3D_REQUIRE(std::filesystem::exists(HSRI3D_BINARY), "the hsri3d program is not built");
  const std::filesystem::path dir = std::filesystem::path(HSRI3D_BINARY_DIR) / "injury_program";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "square.csv") << "t,a\n0,0\n0.005,0\n0.005,100\n0.010,100\n0.010,0\n0.02,0\n";
  std::string out;
  const std::string csv = (dir / "square.csv").string();
  const std::string filtered = (dir / "square_cfc0.csv").string();
  ASSERT_EQ(run_program("injury --csv " + csv + " --column a --filtered " + filtered, out), 0)
      << out;
  EXPECT_NE(out.find("HIC15 = 500.00 g^2.5 s, window 0.00500 to 0.01000 s"), std::string::npos)
      << out;
  EXPECT_NE(out.find("severity index = 500.00 g^2.5 s"), std::string::npos) << out;
  EXPECT_NE(out.find("3 ms clip = 100.000 g"), std::string::npos) << out;
  std::ifstream f(filtered);
  std::string header;
  std::getline(f, header);
  EXPECT_EQ(header, "t,a_cfc0");
  // a column that is not there, and an output that cannot be written: a message, no file
  EXPECT_EQ(run_program("injury --csv " + csv + " --column b", out), 2) << out;
  EXPECT_NE(out.find("no column \"b\""), std::string::npos) << out;
  const std::string nowhere = (dir / "missing-folder" / "x.csv").string();
  EXPECT_NE(run_program("injury --csv " + csv + " --column a --filtered " + nowhere, out), 0);
  EXPECT_NE(out.find("cannot write"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(nowhere));
}

TEST(InjuryPage4, CheckNamesTheLineCardAndFieldOfABadProbability) {
  HSRI3D_REQUIRE(std::filesystem::exists(HSRI3D_BINARY), "the hsri3d program is not built");
  const std::filesystem::path dir = std::filesystem::path(HSRI3D_BINARY_DIR) / "injury_page4_check";
  std::filesystem::create_directories(dir);
  std::ifstream in(std::string(HSRI3D_SOURCE_DIR) + "/examples/a045.deck");
  std::ofstream bad(dir / "bad.deck");
  for (std::string line; std::getline(in, line);)
    bad << (line.rfind("Y.39", 0) == 0 ? "Y.39      1.2       .046" : line) << '\n';
  bad.close();
  std::string out;
  EXPECT_EQ(run_program("check " + (dir / "bad.deck").string(), out), 2) << out;
  EXPECT_NE(out.find("bad.deck:87: error: card Y field 2 (probability of event two): must be "
                     "in the range 0 to 1, found 1.2"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("no deck of"), std::string::npos) << out;
}

}  // namespace
}  // namespace hsri3d
