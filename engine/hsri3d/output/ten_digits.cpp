#include "hsri3d/output/ten_digits.h"

#include <bit>
#include <cmath>
#include <cstdint>

namespace hsri3d {
namespace {

// 10^k for k = 0 .. 22: every one exact in a double; and as integers to 10^19.
constexpr double kExactPowers[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                     1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                     1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr std::uint64_t kTenPowers[20] = {1ULL,
                                          10ULL,
                                          100ULL,
                                          1000ULL,
                                          10000ULL,
                                          100000ULL,
                                          1000000ULL,
                                          10000000ULL,
                                          100000000ULL,
                                          1000000000ULL,
                                          10000000000ULL,
                                          100000000000ULL,
                                          1000000000000ULL,
                                          10000000000000ULL,
                                          100000000000000ULL,
                                          1000000000000000ULL,
                                          10000000000000000ULL,
                                          100000000000000000ULL,
                                          1000000000000000000ULL,
                                          10000000000000000000ULL};

}  // namespace

bool ten_digits(double v, TenDigits& out) {
  char* o = out.text;
  if (v == 0.0) {  // "%.10g" of zero: "0", or "-0" with its sign, which reads back as itself
    if (std::signbit(v)) *o++ = '-';
    *o++ = '0';
    out.size = static_cast<std::size_t>(o - out.text);
    out.value = v;
    return true;
  }
  // v = f 2^-s exactly, f the 53-bit significand of a normal double.
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(v) & ~(std::uint64_t{1} << 63);
  const double a = std::bit_cast<double>(bits);
  if (!(a >= 1e-10 && a < 1e10)) return false;  // beyond: 10^p or the shifts below overflow
  const int biased = static_cast<int>(bits >> 52);
  const std::uint64_t f = (bits & ((std::uint64_t{1} << 52) - 1)) | (std::uint64_t{1} << 52);
  const int s = 1075 - biased;  // 19 .. 86 over the range above
  // The decimal exponent E (10^E <= a < 10^(E+1)) is floor(log10 2^b) or one more, b the binary
  // exponent; q = floor(a 10^(9-E)) has ten digits with the right E, eleven with E one short.
  const int b = biased - 1023;
  int exponent = (b * 78913) >> 18;  // floor(b log10 2) for |b| < 2^10 (78913 / 2^18 ~ log10 2)
  exponent = exponent < -10 ? -10 : exponent;  // a >= 1e-10 (the double above it): E >= -10
  using u128 = unsigned __int128;
  u128 scaled = 0;
  std::uint64_t q = 0;
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int p = 9 - exponent;
    if (p < 0 || p > 19) return false;
    scaled = static_cast<u128>(f) * kTenPowers[p];  // exact: under 2^117
    q = static_cast<std::uint64_t>(scaled >> s);
    if (q < kTenPowers[10]) break;
    ++exponent;  // eleven digits: E was one short
  }
  if (q >= kTenPowers[10] || q < kTenPowers[9]) return false;
  // Rounded to nearest, a tie to even, as "%.10g" rounds the exact value: the remainder below
  // the tenth digit against half of it, in exact integers.
  const u128 remainder = scaled - (static_cast<u128>(q) << s);
  const u128 half = static_cast<u128>(1) << (s - 1);
  if (remainder > half || (remainder == half && (q & 1) != 0)) ++q;
  if (q == kTenPowers[10]) {  // 9.999999999|5.. -> 10.00000000: one digit more
    q = kTenPowers[9];
    ++exponent;
  }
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

  // The layout of "%.10g": fixed when -4 <= exponent < 10, else d.ddde[+-]xx.
  char ds[10] = {};
  for (int i = nd - 1; i >= 0; --i, m /= 10) ds[i] = static_cast<char>('0' + m % 10);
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
