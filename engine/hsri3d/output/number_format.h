#pragma once
// The number formats of the report's printed pages (4.2, Tables 9-15), as the original FORTRAN
// program wrote them on the line printer, and a reader for the printed value strings.
//
//   F fields (Fw.d): "19.40", "-0.00" (a small negative value keeps its sign), "38." (d = 0).
//     An exact zero prints "0.0" whatever d is ("0." when d = 0), as every table of the report
//     shows; a negative zero (the sign of an exact zero, e.g. -rho * 0) prints "-0.0" (Table 9:
//     head Y displacement "-0.0", velocity "-0.").
//   E fields (Ew.4): "-0.2154E 00", "0.1000E-06"; the report's line printer writes a blank for a
//     positive exponent sign ("E 00"); the modern spelling is "E+00". The letter may be D (Table 9
//     prints the program controls as "0.5000D 01"). Exact zero prints "0.0".
//   A value too wide for its field fills it with asterisks, as FORTRAN does; so does a value that
//   is not finite (the pages never carry NAN or INF).

#include <optional>
#include <string>
#include <string_view>

namespace hsri3d {

enum class ExponentSign {
  Report,  // "E 00", "E-03": a blank for a positive sign (the pages use this)
  Modern,  // "E+00", "E-03"
};

// An F field without padding: value rounded to `decimals` decimals.
std::string format_fixed(double value, int decimals);

// An E field without padding: 0.dddd mantissa (`digits` significant digits) and a two-digit
// exponent (three digits when the exponent needs them).
std::string format_exponent(double value, int digits = 4, ExponentSign sign = ExponentSign::Report,
                            char letter = 'E');

// Right-justifies text in a field of `width` characters; asterisks when it does not fit.
std::string right_justify(const std::string& text, int width);
// The same appended to `out` (a printed line built field by field).
void append_right_justified(std::string& out, const std::string& text, int width);
std::string left_justify(const std::string& text, int width);
// Centres text in `width` characters (extra space on the right); truncates when longer.
std::string center(const std::string& text, int width);

// The format of one printed column: F with `digits` decimals, or E with `digits` significant
// digits.
struct NumberFormat {
  enum class Kind { Fixed, Exponent };
  Kind kind = Kind::Fixed;
  int digits = 2;

  static NumberFormat fixed(int decimals) { return {Kind::Fixed, decimals}; }
  static NumberFormat exponent(int digits = 4) { return {Kind::Exponent, digits}; }

  std::string format(double value, ExponentSign sign = ExponentSign::Report) const;
  // The value as printed (rounded to the printed digits).
  double rounded(double value) const;
  // The unit of the last printed digit of `value` in this format (for E fields it depends on
  // the value's magnitude: 0.2154E 00 -> 1e-4, -0.3771E-03 -> 1e-7). Exact zero: the unit the
  // field would have for a value of its digits (F: 10^-d; E: 10^-digits).
  double last_digit_unit(double value) const;
};

// A printed value read back: its value and the unit of its last printed digit.
struct PrintedValue {
  double value = 0.0;
  double last_digit_unit = 1.0;
};

// Reads a printed value string: "19.40", "-0.00", "38.", "-0.", "0.0", "536", "0.2154E+00",
// "-0.3771E-03", "0.01293E+01", "-0.2154E 00", "0.5000D 01", "1.0E-06". The last digit unit is
// 10^-(digits after the point) times the power of ten of the exponent ("0.01293E+01": 1e-4).
// Surrounding blanks are ignored. Returns nothing when the text is not a number.
std::optional<PrintedValue> parse_printed_value(std::string_view text);

}  // namespace hsri3d
