#include "hsri3d/output/exact_decimal.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace hsri3d {
namespace {

// 10^k for k = 0 .. 22: every one exact in a double.
constexpr double kExactPowers[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                     1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                     1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

}  // namespace

namespace {

using u128 = unsigned __int128;

// A finite positive double as f 2^-s, f its 53-bit significand; false when subnormal.
bool significand(double a, std::uint64_t& f, int& s, int& binary_exponent) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(a);
  const int biased = static_cast<int>(bits >> 52);
  if (biased == 0) return false;
  f = (bits & ((std::uint64_t{1} << 52) - 1)) | (std::uint64_t{1} << 52);
  s = 1075 - biased;
  binary_exponent = biased - 1023;
  return true;
}

// f 2^-s 10^p as the fraction n / d and its floor q: exact in 128 bits for 0 <= p <= 19 or
// -9 <= p < 0, and 19 <= s <= 117 (f 10^p < 2^117, 10^-p 2^s < 2^128).
struct Scaled {
  u128 n, d;
  std::uint64_t q;
};
Scaled scale(std::uint64_t f, int s, int p) {
  if (p >= 0) {
    const u128 n = static_cast<u128>(f) * kPowersOfTen[p];
    return {n, static_cast<u128>(1) << s, static_cast<std::uint64_t>(n >> s)};
  }
  // floor(floor(f / 2^s) / 10^-p) = floor(f / (2^s 10^-p))
  return {f, (static_cast<u128>(1) << s) * kPowersOfTen[-p], (f >> s) / kPowersOfTen[-p]};
}
// q rounded to nearest by the remainder, a tie to even.
std::uint64_t rounded(const Scaled& x) {
  const u128 remainder = x.n - static_cast<u128>(x.q) * x.d;
  const u128 half = x.d >> 1;  // d is even: s >= 19
  return x.q + (remainder > half || (remainder == half && (x.q & 1) != 0) ? 1 : 0);
}

}  // namespace

bool significant_digits(double a, int precision, std::uint64_t& digits, int& exponent) {
  if (!(a >= 1e-10 && a < 1e10) || precision < 1 || precision > 10) return false;
  std::uint64_t f;
  int s, b;
  if (!significand(a, f, s, b)) return false;
  // The decimal exponent E (10^E <= a < 10^(E+1)) is floor(log10 2^b) or one more, b the binary
  // exponent (78913 / 2^18 ~ log10 2, exact in floor for |b| < 2^10); a >= 1e-10 (the double
  // above it) makes E >= -10. With the right E, floor(a 10^(P-1-E)) has P digits; with E one
  // short, P + 1.
  exponent = std::max((b * 78913) >> 18, -10);
  const std::uint64_t low = kPowersOfTen[precision - 1], high = kPowersOfTen[precision];
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int p = precision - 1 - exponent;
    if (p > 19 || p < -9) return false;
    const Scaled x = scale(f, s, p);  // its floor decides E, before any rounding
    if (x.q >= high) {
      ++exponent;  // P + 1 digits: E was one short
      continue;
    }
    if (x.q < low) return false;
    digits = rounded(x);
    if (digits == high) {  // 9.99|5.. -> 10.0: the rounding carries into one more digit
      digits = low;
      ++exponent;
    }
    return true;
  }
  return false;
}

bool fixed_decimals(double a, int decimals, std::uint64_t& scaled) {
  if (!(a >= 0.0 && a < 1e10) || decimals < 0 || decimals > 9) return false;
  if (a == 0.0) {
    scaled = 0;
    return true;
  }
  std::uint64_t f;
  int s, b;
  // Below 2^-64 (and subnormal) the scaled value is under 0.5: it rounds to zero.
  if (!significand(a, f, s, b) || s > 117) {
    scaled = 0;
    return true;
  }
  scaled = rounded(scale(f, s, decimals));
  return true;
}

char* put_digits(char* o, std::uint64_t n, int width) {
  // Two digits a division: half the divisions of one at a time (the digits were a third of the
  // results file's rounding).
  static constexpr char kPairs[] =
      "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
      "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
      "8081828384858687888990919293949596979899";
  // The digits of n, from its bit width: log10 2 ~ 1233 / 2^12 gives floor(log10 n) or one
  // less, and one comparison settles it (a 64-bit n has at most 20; n = 0 has one).
  const int guess = static_cast<int>((std::bit_width(n | 1) * 1233) >> 12);
  const int digits = std::max(1, guess + (n >= kPowersOfTen[guess] ? 1 : 0));
  const int zeros = width > digits ? width - digits : 0;
  for (int i = 0; i < zeros; ++i) *o++ = '0';
  char* const end = o + digits;
  char* d = end;  // written from the last digit
  for (; n >= 100; n /= 100) {
    const std::uint64_t pair = 2 * (n % 100);
    *--d = kPairs[pair + 1];
    *--d = kPairs[pair];
  }
  if (n >= 10) {
    *--d = kPairs[2 * n + 1];
    *--d = kPairs[2 * n];
  } else {
    *--d = static_cast<char>('0' + n);
  }
  return end;
}

bool ten_digits(double v, TenDigits& out) {
  char* o = out.text;
  if (v == 0.0) {  // "%.10g" of zero: "0", or "-0" with its sign, which reads back as itself
    if (std::signbit(v)) *o++ = '-';
    *o++ = '0';
    out.size = static_cast<std::size_t>(o - out.text);
    out.value = v;
    return true;
  }
  std::uint64_t q;
  int exponent;
  if (!significant_digits(std::abs(v), 10, q, exponent)) return false;
  const bool negative = std::signbit(v);
  std::uint64_t m = q;
  int nd = 10;  // digits of m, trailing zeros dropped as "%g" drops them
  while (nd > 1 && m % 10 == 0) {
    m /= 10;
    --nd;
  }

  // The value of m x 10^k: m < 2^53 and 10^|k| exact, so one operation rounds it correctly.
  const int k = exponent - (nd - 1);
  if (k < -22 || k > 22) return false;
  const double magnitude =
      k >= 0 ? static_cast<double>(m) * kExactPowers[k] : static_cast<double>(m) / kExactPowers[-k];
  out.value = negative ? -magnitude : magnitude;

  // The layout of "%.10g": fixed when -4 <= exponent < 10, else d.ddde[+-]xx. m has nd digits.
  char ds[10] = {};
  put_digits(ds, m, nd);
  if (negative) *o++ = '-';
  if (exponent >= -4 && exponent < 10) {
    if (exponent < 0) {
      *o++ = '0';
      *o++ = '.';
      for (int i = 0; i < -exponent - 1; ++i) *o++ = '0';
      for (int i = 0; i < nd; ++i) *o++ = ds[i];
    } else {
      for (int i = 0; i <= exponent; ++i) *o++ = i < nd ? ds[i] : '0';
      if (nd > exponent + 1) {
        *o++ = '.';
        for (int i = exponent + 1; i < nd; ++i) *o++ = ds[i];
      }
    }
  } else {
    *o++ = ds[0];
    if (nd > 1) {
      *o++ = '.';
      for (int i = 1; i < nd; ++i) *o++ = ds[i];
    }
    *o++ = 'e';
    *o++ = exponent < 0 ? '-' : '+';
    const int e = exponent < 0 ? -exponent : exponent;
    if (e >= 100) *o++ = static_cast<char>('0' + e / 100);
    *o++ = static_cast<char>('0' + e / 10 % 10);
    *o++ = static_cast<char>('0' + e % 10);
  }
  out.size = static_cast<std::size_t>(o - out.text);
  return true;
}

}  // namespace hsri3d
