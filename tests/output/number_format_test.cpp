#include "hsri3d/output/number_format.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>

namespace hsri3d {
namespace {

TEST(FormatFixed, RoundsToTheDecimalsOfTheField) {
  EXPECT_EQ(format_fixed(19.4, 2), "19.40");
  EXPECT_EQ(format_fixed(536.1, 2), "536.10");
  EXPECT_EQ(format_fixed(-50.2649, 2), "-50.26");
  EXPECT_EQ(format_fixed(1307.54, 1), "1307.5");
  EXPECT_EQ(format_fixed(0.0050, 4), "0.0050");
}

TEST(FormatFixed, SmallNegativeKeepsItsSignAsTheReportPrints) {
  EXPECT_EQ(format_fixed(-0.001, 2), "-0.00");  // Table 11 torso y at 0.005 s
  EXPECT_EQ(format_fixed(0.001, 2), "0.00");    // torso yaw rate 0.00
  EXPECT_EQ(format_fixed(-0.02, 1), "-0.0");    // Table 13 moments
  EXPECT_EQ(format_fixed(-0.3, 0), "-0.");      // Table 14 rate
}

TEST(FormatFixed, ExactZeroPrintsOneDecimal) {
  EXPECT_EQ(format_fixed(0.0, 2), "0.0");
  EXPECT_EQ(format_fixed(0.0, 4), "0.0");  // the time column's first row
  EXPECT_EQ(format_fixed(0.0, 1), "0.0");
  EXPECT_EQ(format_fixed(-0.0, 2), "-0.0");  // Table 9 head Y "-0.0"
}

TEST(FormatFixed, NoDecimalsWritesThePoint) {
  EXPECT_EQ(format_fixed(38.4, 0), "38.");
  EXPECT_EQ(format_fixed(146.6, 0), "147.");
  EXPECT_EQ(format_fixed(0.24, 0), "0.");  // forces under half a pound print as zero
  EXPECT_EQ(format_fixed(0.0, 0), "0.");
  EXPECT_EQ(format_fixed(-0.0, 0), "-0.");
  EXPECT_EQ(format_fixed(536.1, 0), "536.");
}

TEST(FormatExponent, ReportSpellingHasABlankForAPositiveExponent) {
  EXPECT_EQ(format_exponent(-0.21543), "-0.2154E 00");
  EXPECT_EQ(format_exponent(0.50634), "0.5063E 00");
  EXPECT_EQ(format_exponent(-10.0), "-0.1000E 02");
  EXPECT_EQ(format_exponent(-45880.0), "-0.4588E 05");
  EXPECT_EQ(format_exponent(-0.3771e-3), "-0.3771E-03");
  EXPECT_EQ(format_exponent(-2.589e-14), "-0.2589E-13");
}

TEST(FormatExponent, ModernSpellingAndLetterD) {
  EXPECT_EQ(format_exponent(-0.21543, 4, ExponentSign::Modern), "-0.2154E+00");
  EXPECT_EQ(format_exponent(0.3771e-3, 4, ExponentSign::Modern), "0.3771E-03");
  EXPECT_EQ(format_exponent(5.0, 4, ExponentSign::Report, 'D'), "0.5000D 01");
  EXPECT_EQ(format_exponent(0.0005 / 10240.0, 4, ExponentSign::Report, 'D'), "0.4883D-07");
}

TEST(FormatExponent, RoundingCarriesIntoTheExponent) {
  EXPECT_EQ(format_exponent(9.99996), "0.1000E 02");
  EXPECT_EQ(format_exponent(-0.099999), "-0.1000E 00");
  EXPECT_EQ(format_exponent(1.5e120), "0.1500E 121");
}

TEST(FormatExponent, ExactZeroPrintsAsTheReportDoes) {
  EXPECT_EQ(format_exponent(0.0), "0.0");  // Table 10 accelerations after 0.1 s
  EXPECT_EQ(format_exponent(-0.0), "-0.0");
}

TEST(Justify, RightLeftCenterAndOverflow) {
  EXPECT_EQ(right_justify("19.40", 8), "   19.40");
  EXPECT_EQ(right_justify("123456789", 8), "********");  // FORTRAN field overflow
  EXPECT_EQ(left_justify("HEAD", 6), "HEAD  ");
  EXPECT_EQ(center("YAW", 9), "   YAW   ");
  EXPECT_EQ(center("ROLL", 9), "  ROLL   ");
}

TEST(Justify, AValueThatIsNotFinitePrintsAsAFullFieldOfAsterisks) {
  // The pages never carry NAN or INF (docs/reliability.md): as a value too wide for its field.
  const double values[] = {std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()};
  for (double v : values) {
    EXPECT_EQ(right_justify(format_fixed(v, 2), 10), "**********");
    EXPECT_EQ(right_justify(format_exponent(v, 4), 12), "************");
    EXPECT_EQ(right_justify(NumberFormat::fixed(3).format(v), 21), std::string(21, '*'));
  }
  EXPECT_EQ(right_justify(format_fixed(1.5, 2), 10), "      1.50");  // finite values unchanged
}

TEST(NumberFormat, LastDigitUnit) {
  EXPECT_DOUBLE_EQ(NumberFormat::fixed(2).last_digit_unit(19.4), 0.01);
  EXPECT_DOUBLE_EQ(NumberFormat::fixed(0).last_digit_unit(38.0), 1.0);
  EXPECT_DOUBLE_EQ(NumberFormat::fixed(2).last_digit_unit(0.0), 0.01);
  EXPECT_NEAR(NumberFormat::exponent().last_digit_unit(-0.2154), 1e-4, 1e-18);
  EXPECT_NEAR(NumberFormat::exponent().last_digit_unit(-0.3771e-3), 1e-7, 1e-21);
  EXPECT_NEAR(NumberFormat::exponent().last_digit_unit(-45880.0), 10.0, 1e-12);
}

TEST(NumberFormat, Rounded) {
  EXPECT_DOUBLE_EQ(NumberFormat::fixed(0).rounded(146.6), 147.0);
  EXPECT_DOUBLE_EQ(NumberFormat::fixed(2).rounded(17.0234), 17.02);
  EXPECT_DOUBLE_EQ(NumberFormat::exponent().rounded(-0.215437), -0.2154);
}

TEST(ParsePrintedValue, FormsOfTheReferenceCsvs) {
  struct Case {
    const char* text;
    double value;
    double unit;
  } cases[] = {
      {"0.2154E+00", 0.2154, 1e-4},
      {"-0.3771E-03", -0.3771e-3, 1e-7},
      {"0.01293E+01", 0.1293, 1e-4},
      {"38.", 38.0, 1.0},
      {"-0.", 0.0, 1.0},
      {"0.0", 0.0, 0.1},
      {"-0.00", 0.0, 0.01},
      {"536.10", 536.1, 0.01},
      {"0.0050", 0.005, 1e-4},
      {"-0.2154E 00", -0.2154, 1e-4},
      {"0.5000D 01", 5.0, 1e-3},
      {"0.4883D-07", 0.4883e-7, 1e-11},
      {" 12251.1 ", 12251.1, 0.1},
      {"1.0E-06", 1e-6, 1e-7},
      {"536", 536.0, 1.0},
      {"-0.4588E+05", -45880.0, 10.0},
  };
  for (const auto& c : cases) {
    const auto p = parse_printed_value(c.text);
    ASSERT_TRUE(p.has_value()) << c.text;
    EXPECT_NEAR(p->value, c.value, std::abs(c.value) * 1e-14) << c.text;
    EXPECT_NEAR(p->last_digit_unit, c.unit, c.unit * 1e-12) << c.text;
  }
  EXPECT_TRUE(std::signbit(parse_printed_value("-0.")->value));
}

TEST(ParsePrintedValue, RejectsWhatIsNotANumber) {
  for (const char* bad : {"", "  ", "abc", "1.2.3", "E+01", "0.1E", "0.1E+", "12x", "-", "."})
    EXPECT_FALSE(parse_printed_value(bad).has_value()) << bad;
}

TEST(ParsePrintedValue, PrintThenParseRoundTrips) {
  for (double v : {-0.21543, 12345.678, 0.000123456, -98765.4321})
    for (int d = 0; d <= 4; ++d) {
      const auto p = parse_printed_value(format_fixed(v, d));
      ASSERT_TRUE(p);
      EXPECT_NEAR(p->value, v, 0.5 * std::pow(10.0, -d) + 1e-9);
      EXPECT_DOUBLE_EQ(p->last_digit_unit, std::pow(10.0, -d));
      const auto e = parse_printed_value(format_exponent(v, 4, ExponentSign::Report));
      ASSERT_TRUE(e);
      EXPECT_NEAR(e->value, v, 0.5 * e->last_digit_unit * (1 + 1e-9));
    }
}

// Every value of the report's printed tables as the reference CSVs give them reads back.
TEST(ParsePrintedValue, EveryValueOfTheReferenceCsvs) {
  int values = 0;
  for (const char* name :
       {"vehicle_linear", "vehicle_angular", "torso_linear", "torso_angular", "belt_loads",
        "belt_angles", "joint_torques", "relative_angles", "contacts", "kinetic_energy"}) {
    std::ifstream in(std::string(HSRI3D_REFERENCE_DIR) + "/" + name + ".csv");
    ASSERT_TRUE(in) << name;
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::stringstream row(line);
      std::string cell;
      while (std::getline(row, cell, ',')) {
        EXPECT_TRUE(parse_printed_value(cell).has_value()) << name << ": " << cell;
        ++values;
      }
    }
  }
  EXPECT_EQ(values, 41 * (10 + 10 + 10 + 10 + 7 + 13 + 13 + 10 + 18 + 13));
}

// format_fixed and format_exponent write their digits with std::to_chars: the same text as the
// C library's %.*f and %.*e for values of every magnitude and sign, at every precision the
// pages use (ties included: the decimal expansion of a double is exact in both).
TEST(NumberFormat, ToCharsWritesWhatPrintfWrites) {
  std::mt19937_64 rng(1971);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-12, 12);
  int checked = 0;
  for (int i = 0; i < 100000; ++i) {
    double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    if (i % 10 == 0) v = std::round(v * 1000.0) / 1000.0 + 0.0005;  // near a tie of 3 decimals
    for (int d : {0, 1, 2, 3, 4, 6}) {
      char buf[512];
      std::snprintf(buf, sizeof buf, "%.*f", d, v);
      std::string expected = buf;
      if (d == 0) expected += '.';
      ASSERT_EQ(format_fixed(v, d), expected) << v << " F." << d;
      ++checked;
    }
    for (int d : {1, 4, 5, 8}) {
      // the FORTRAN 0.dddd mantissa rebuilt from the C library's d.ddd
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.*e", d - 1, v);
      const std::string c = buf;
      const std::string f = format_exponent(v, d, ExponentSign::Modern, 'E');
      // the same digits and an exponent one higher
      std::string digits;
      for (char ch : c.substr(0, c.find('e')))
        if (std::isdigit(static_cast<unsigned char>(ch))) digits += ch;
      ASSERT_EQ(f.substr(f.find('.') + 1, digits.size()), digits) << v << " E." << d << " " << c;
      ASSERT_EQ(std::atoi(f.c_str() + f.find('E') + 1), std::atoi(c.c_str() + c.find('e') + 1) + 1)
          << v;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 1000000);
}

}  // namespace
}  // namespace hsri3d
