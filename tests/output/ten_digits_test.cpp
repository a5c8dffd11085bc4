// ten_digits against the general-precision formatter and the decimal parser it stands in for:
// where it answers, the same text as "%.10g" (std::to_chars, general, precision 10) and the same
// double as reading that text back (std::from_chars), bit for bit; and it answers for nearly
// every value a run produces.
#include "hsri3d/output/ten_digits.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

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

}  // namespace
}  // namespace hsri3d
