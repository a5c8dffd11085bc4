#pragma once
// Small helpers shared by the deck compiler's files (compiler*.cpp): numbers in messages, the
// closeness of two times.

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace hsri3d::deck_detail {

inline std::string fmt_number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

inline bool near_equal(double a, double b) {
  return std::fabs(a - b) <= 1e-12 * std::max({1.0, std::fabs(a), std::fabs(b)});
}
}  // namespace hsri3d::deck_detail
