// The exact decimal digits against the formatters they stand in for: fixed_decimals and
// significant_digits against std::to_chars with a precision (printf's %.*f and %.*e), ties to
// even included; ten_digits against "%.10g" (std::to_chars, general, precision 10) and the
// double that text reads back as (std::from_chars), bit for bit; and each answers for nearly
// every value a run produces.
#include "hsri3d/output/exact_decimal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace hsri3d {
namespace {

struct Reference {
  std::string text;
  double value;
};

Reference reference(double v) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 10);
  Reference ref{std::string(buf, r.ptr), 0.0};
  std::from_chars(buf, r.ptr, ref.value);
  return ref;
}

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// Checks one value; true when ten_digits answered.
bool check(double v) {
  TenDigits d;
  if (!ten_digits(v, d)) return false;
  const Reference ref = reference(v);
  EXPECT_EQ(std::string(d.text, d.size), ref.text) << "v = " << v;
  EXPECT_EQ(bits(d.value), bits(ref.value)) << "v = " << v << ", text " << ref.text;
  return true;
}

TEST(TenDigits, LayoutOfPercentTenG) {
  for (const double v :
       {0.0,           -0.0,         1.0,   -1.0,         0.1,       0.0001, 0.00001,
        1234567890.0,  1234567890.5, 1e9,   -2.5e-7,      536.1,     0.005,  9999999999.6,
        0.99999999996, 386.4,        1e-10, -0.215431487, 6.0221e-3, 2.5e-9, 123456.789})
    EXPECT_TRUE(check(v)) << v;
  // Exact ties at the eleventh digit, broken to even as "%.10g" breaks them.
  for (const double v : {1234567890.5, 1234567891.5, 9999999999.5, 8.5}) EXPECT_TRUE(check(v)) << v;
  TenDigits d;
  ASSERT_TRUE(ten_digits(1234567890.5, d));
  EXPECT_EQ(std::string(d.text, d.size), "1234567890");
  ASSERT_TRUE(ten_digits(1234567891.5, d));
  EXPECT_EQ(std::string(d.text, d.size), "1234567892");
  ASSERT_TRUE(ten_digits(9999999999.6, d));
  EXPECT_EQ(std::string(d.text, d.size), "1e+10");  // rounding carries into an eleventh digit
  ASSERT_TRUE(ten_digits(-0.0, d));
  EXPECT_EQ(std::string(d.text, d.size), "-0");
  EXPECT_TRUE(std::signbit(d.value));
}

TEST(TenDigits, DeclinesWhatItCannotBeSureOf) {
  TenDigits d;
  // Non-finite values, subnormal and extreme magnitudes.
  EXPECT_FALSE(ten_digits(std::numeric_limits<double>::quiet_NaN(), d));
  EXPECT_FALSE(ten_digits(std::numeric_limits<double>::infinity(), d));
  EXPECT_FALSE(ten_digits(std::numeric_limits<double>::denorm_min(), d));
  EXPECT_FALSE(ten_digits(std::numeric_limits<double>::max(), d));
  EXPECT_FALSE(ten_digits(1e100, d));
  EXPECT_FALSE(ten_digits(1e10, d));
  EXPECT_FALSE(ten_digits(9.9e-11, d));
}

TEST(TenDigits, RandomDoublesOfEveryMagnitude) {
  std::mt19937_64 rng(1971);
  std::uniform_int_distribution<int> exponent(-960, 960);
  int answered = 0;
  constexpr int kCount = 400000;
  for (int i = 0; i < kCount; ++i) {
    const double mantissa = static_cast<double>(rng() >> 11) * 0x1p-53;  // [0, 1), 53 bits
    double v = std::ldexp(0.5 + 0.5 * mantissa, exponent(rng));
    if (rng() & 1) v = -v;
    answered += check(v);
  }
  // Those within 1e-10 .. 1e10: 20 of the 578 decades, about 3.5 %.
  EXPECT_GT(answered, kCount / 50);
}

TEST(TenDigits, RandomDoublesOfARunsMagnitudes) {
  // Channel values: 1e-8 .. 1e7 in magnitude, full 53-bit mantissas.
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> decade(-8.0, 7.0);
  int answered = 0;
  constexpr int kCount = 400000;
  for (int i = 0; i < kCount; ++i) {
    double v = std::pow(10.0, decade(rng)) * (1.0 + static_cast<double>(rng() >> 11) * 0x1p-53);
    if (rng() & 1) v = -v;
    answered += check(v);
  }
  EXPECT_EQ(answered, kCount);  // all of them lie within 1e-10 .. 1e10
}

TEST(TenDigits, ShortDecimalsAndNearTies) {
  std::mt19937_64 rng(48389);
  int answered = 0, total = 0;
  for (int i = 0; i < 100000; ++i) {
    // A decimal of 1 to 12 digits at a power of ten: print steps, inputs, rounded results.
    const int digits = 1 + static_cast<int>(rng() % 12);
    const auto m = static_cast<double>(rng() % static_cast<std::uint64_t>(std::pow(10, digits)));
    const int k = static_cast<int>(rng() % 30) - 15;
    const double v = k >= 0 ? m * std::pow(10.0, k) : m / std::pow(10.0, -k);
    ++total;
    answered += check(v);
    // Eleven digits ending in 5, and the doubles around them: the ties and near-ties.
    const double tie = (static_cast<double>(rng() % 9000000000ULL + 1000000000ULL) * 10.0 + 5.0) *
                       std::pow(10.0, static_cast<int>(rng() % 20) - 20);
    double w = tie;
    for (int s = 0; s < 3; ++s, w = std::nextafter(w, 0.0)) {
      check(w);
      check(std::nextafter(tie, 1e300));
    }
  }
  EXPECT_GT(answered, total / 3);  // those within 1e-10 .. 1e10
}

// The digits std::to_chars writes, without sign, point and exponent, and its exponent.
std::string to_chars_digits(double v, std::chars_format format, int precision, int* exponent) {
  char buf[512];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, format, precision);
  std::string digits;
  const char* p = buf;
  for (; p < r.ptr && *p != 'e'; ++p)
    if (*p >= '0' && *p <= '9') digits += *p;
  if (exponent) *exponent = p < r.ptr ? std::atoi(p + 1) : 0;
  return digits;
}

void check_fixed(double a, int decimals, int* answered) {
  std::uint64_t scaled;
  if (!fixed_decimals(a, decimals, scaled)) return;
  ++*answered;
  std::string expected = to_chars_digits(a, std::chars_format::fixed, decimals, nullptr);
  expected.erase(0, std::min(expected.find_first_not_of('0'), expected.size() - 1));
  ASSERT_EQ(std::to_string(scaled), expected) << a << " F." << decimals;
}

void check_significant(double a, int precision, int* answered) {
  std::uint64_t digits;
  int exponent;
  if (!significant_digits(a, precision, digits, exponent)) return;
  ++*answered;
  int expected_exponent;
  const std::string expected =
      to_chars_digits(a, std::chars_format::scientific, precision - 1, &expected_exponent);
  ASSERT_EQ(std::to_string(digits), expected) << a << " E." << precision;
  ASSERT_EQ(exponent, expected_exponent) << a << " E." << precision;
}

TEST(ExactDecimal, FixedAndSignificantDigitsAsToCharsWritesThem) {
  std::mt19937_64 rng(1971);
  std::uniform_real_distribution<double> decade(-12.0, 10.0);
  int fixed = 0, significant = 0, total = 0, below = 0;
  for (int i = 0; i < 200000; ++i) {
    const double a =
        std::pow(10.0, decade(rng)) * (1.0 + static_cast<double>(rng() >> 11) * 0x1p-53);
    for (int d : {0, 1, 2, 3, 4, 6, 9}) check_fixed(a, d, &fixed);
    for (int p : {1, 2, 4, 5, 8, 10}) check_significant(a, p, &significant);
    ++total;
    below += a < 1e10;
  }
  // Fixed: every value below 1e10; significant: those from 1e-10 (a tenth are below).
  EXPECT_EQ(fixed, 7 * below);
  EXPECT_GT(below, total * 9 / 10);
  EXPECT_GT(significant, 6 * total * 8 / 10);
}

TEST(ExactDecimal, ExactTiesGoToEven) {
  int n = 0;
  // Dyadic values whose decimal expansion ends in 5 at the rounded digit: exact ties.
  for (const double a : {0.125, 0.375, 2.5, 3.5, 0.5, 1.5, 1234567890.5, 9999999999.5, 0.0625, 8.5,
                         0.15625, 1e-10 * 0.0 + 7.8125e-3}) {
    for (int d = 0; d <= 9; ++d) check_fixed(a, d, &n);
    for (int p = 1; p <= 10; ++p) check_significant(a, p, &n);
  }
  EXPECT_EQ(n, 12 * 20);
  std::uint64_t q;
  ASSERT_TRUE(fixed_decimals(0.125, 2, q));
  EXPECT_EQ(q, 12u);  // 0.12|5 to even
  ASSERT_TRUE(fixed_decimals(0.375, 2, q));
  EXPECT_EQ(q, 38u);
  int e;
  ASSERT_TRUE(significant_digits(9.5, 1, q, e));
  EXPECT_EQ(q, 1u);  // 9|.5 rounds to even 10: one digit more, 1 x 10^1
  EXPECT_EQ(e, 1);
}

TEST(ExactDecimal, PutDigitsAsToCharsWritesThemWithZerosInFront) {
  // Every number of digits (1 .. 20, the largest 64-bit value included), each width up to 20.
  std::mt19937_64 rng(3);
  std::vector<std::uint64_t> values{
      0, 5, 10, 99, 100, 101, std::numeric_limits<std::uint64_t>::max()};
  for (std::uint64_t p = 10; p != 0 && p <= 1000000000000000000ULL; p *= 10) {
    values.push_back(p - 1);
    values.push_back(p);
    values.push_back(p + rng() % p);
  }
  for (const std::uint64_t n : values)
    for (int width = 0; width <= 20; ++width) {
      char expect[32];
      const auto r = std::to_chars(expect, expect + sizeof expect, n);
      std::string want(expect, r.ptr);
      if (static_cast<int>(want.size()) < width)
        want.insert(0, static_cast<std::size_t>(width) - want.size(), '0');
      char got[32];
      char* end = put_digits(got, n, width);
      EXPECT_EQ(std::string(got, end), want) << n << " width " << width;
    }
}

}  // namespace
}  // namespace hsri3d
