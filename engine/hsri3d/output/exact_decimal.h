#pragma once
// Decimal digits of a double by exact integer arithmetic on its significand, for the numbers
// the results files and the printed pages write by the thousand: rounded to nearest, a tie to
// even, as printf rounds the exact value. The general-precision formatters (std::to_chars with
// a precision, printf) and the decimal parser they stand in for were a sixth of the
// instructions of a whole `hsri3d run` (docs/performance.md). Each function declines (returns
// false) outside the range where its arithmetic is exact, and the caller then formats as
// before; the tests compare every answer with std::to_chars.

#include <cstddef>
#include <cstdint>

namespace hsri3d {

// 10^k as an integer, k = 0 .. 19.
inline constexpr std::uint64_t kPowersOfTen[20] = {1ULL,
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

// a (finite, 1e-10 <= a < 1e10) rounded to `precision` significant digits (1 .. 10): `digits`
// holds exactly `precision` digits and a ~ digits x 10^(exponent - precision + 1), that is,
// d.ddd x 10^exponent.
bool significant_digits(double a, int precision, std::uint64_t& digits, int& exponent);

// a (finite, 0 <= a < 1e10) times 10^decimals (0 .. 9) rounded to an integer.
bool fixed_decimals(double a, int decimals, std::uint64_t& scaled);

// Writes the decimal digits of n at o, at least `width` of them (zeros in front; width <= 20),
// two at a time from a table of the hundred pairs, and returns the end (the digits of
// ten_digits and of the printed pages' F and E fields).
char* put_digits(char* o, std::uint64_t n, int width);

// A value to 10 significant digits, as the results files hold it (output/results_csv.h rounds
// every channel value of every print point so): the text printf's "%.10g" writes and the double
// that text reads back as, by one correctly rounded operation on the digits.
struct TenDigits {
  char text[32];
  std::size_t size = 0;
  double value = 0.0;  // what `text` reads as (correctly rounded)
};
// False for a value of magnitude below 1e-10 or from 1e10 up (zero excepted), or not finite.
bool ten_digits(double v, TenDigits& out);

}  // namespace hsri3d
