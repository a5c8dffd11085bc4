// The results files' numbers (output/results_csv.h): written by std::to_chars for speed, they
// must be exactly what printf's %.10g (fmt's {:.10g}) writes, and round_value must equal reading
// that text back, for values of every magnitude and sign.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

#include "hsri3d/output/results_csv.h"

namespace hsri3d {
namespace {

TEST(ResultsNumbers, TheSameTextAsPercentTenG) {
  std::mt19937_64 rng(20261216);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-320, 300);
  int checked = 0;
  auto check = [&](double v) {
    const std::string expected = fmt::format("{:.10g}", v);
    ASSERT_EQ(format_value(v), expected) << "value " << fmt::format("{:.17g}", v);
    EXPECT_EQ(round_value(v), std::strtod(expected.c_str(), nullptr)) << expected;
    ++checked;
  };
  for (double v : {0.0, -0.0, 1.0, -1.0, 0.1, 1e-5, 1e-4, 123456789.0, 1234567890.0, 12345678901.0,
                   9999999999.5, 0.99999999995, 386.4, 1e300, 5e-324,
                   std::numeric_limits<double>::max(), std::numeric_limits<double>::min()})
    check(v);
  for (int i = 0; i < 200000; ++i) check(mantissa(rng) * std::pow(10.0, exponent(rng)));
  // values at the rounding boundary of the tenth digit
  for (int i = 0; i < 20000; ++i) check(std::floor(mantissa(rng) * 1e9) / 1e9 + 5e-10);
  EXPECT_EQ(checked, 220017);
}

TEST(ResultsNumbers, NonFiniteValuesAsPercentG) {
  EXPECT_EQ(format_value(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(format_value(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(format_value(std::numeric_limits<double>::quiet_NaN()), "nan");
}

}  // namespace
}  // namespace hsri3d
