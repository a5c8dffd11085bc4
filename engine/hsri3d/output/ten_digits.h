#pragma once
// A value to 10 significant digits, as the results files hold it: the text printf's "%.10g"
// writes and the double that text reads back as (output/results_csv.h rounds every channel
// value of every print point so). The general-precision formatter and the decimal parser it
// stands in for were a tenth of the instructions of a whole `hsri3d run` (docs/performance.md).
// Here the ten digits come from exact integer arithmetic on the double's significand (rounded
// to nearest, a tie to even, as printf rounds), are laid out as "%.10g" lays them out, and are
// read back by one correctly rounded operation; outside the range where that is exact it
// declines, and the caller formats and parses as before.

#include <cstddef>

namespace hsri3d {

struct TenDigits {
  char text[32];
  std::size_t size = 0;
  double value = 0.0;  // what `text` reads as (correctly rounded)
};

// False where the shortcut does not apply: a value of magnitude below 1e-10 or from 1e10 up
// (zero excepted), or not finite.
bool ten_digits(double v, TenDigits& out);

}  // namespace hsri3d
