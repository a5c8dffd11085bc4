#include "hsri3d/output/number_format.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "hsri3d/output/exact_decimal.h"

namespace hsri3d {

namespace {

constexpr int kNoDigitsWidth = 24;

// A value that has no digits prints as a value too wide for its field: asterisks, as FORTRAN
// does (docs/reliability.md). A run stops before its state is not finite
// (simulation/finite_check.h), so only a quantity derived after the run could get here; the
// pages never carry "NAN" or "INF". The text is wider than every printed field, so that
// right_justify() fills the field with asterisks.
std::optional<std::string> non_finite(double value) {
  if (std::isfinite(value)) return std::nullopt;
  return std::string(kNoDigitsWidth, '*');
}

// The report prints an exact zero as "0.0" (or "0." in an F field without decimals) in every
// F and E field; the sign of a negative zero is kept.
std::string exact_zero(double value, bool with_decimal) {
  std::string s = std::signbit(value) ? "-0." : "0.";
  if (with_decimal) s += '0';
  return s;
}

// printf's %.*f (fixed) or %.*e (scientific) of a finite value, by std::to_chars: the same text
// (correctly rounded), without the locale and format parsing (tests/output/number_format_test.cpp
// compares the two); printf itself where the digits would not fit the buffer.
std::string printed_digits(double value, std::chars_format format, int precision) {
  char buf[512];
  const auto r = std::to_chars(buf, buf + sizeof buf, value, format, precision);
  if (r.ec == std::errc{}) return std::string(buf, r.ptr);
  std::snprintf(buf, sizeof buf, format == std::chars_format::fixed ? "%.*f" : "%.*e", precision,
                value);
  return buf;
}

}  // namespace

std::string format_fixed(double value, int decimals) {
  if (auto s = non_finite(value)) return *s;
  if (decimals < 0) decimals = 0;
  if (value == 0.0) return exact_zero(value, decimals > 0);
  std::uint64_t scaled;
  if (fixed_decimals(std::abs(value), decimals, scaled)) {
    // printf's %.*f from the rounded integer: the sign even when the digits are all zero
    // ("-0.00"), the integer part, the point and exactly `decimals` decimals.
    // Built in a buffer and made a string once: a character appended to a string at a time cost
    // a third of the printed pages.
    char buf[32];  // sign, up to 10 integer digits, the point, up to 9 decimals
    char* o = buf;
    if (std::signbit(value)) *o++ = '-';
    const std::uint64_t unit = kPowersOfTen[decimals];
    o = put_digits(o, scaled / unit, 1);
    *o++ = '.';
    if (decimals > 0) o = put_digits(o, scaled % unit, decimals);
    return std::string(buf, o);
  }
  std::string s = printed_digits(value, std::chars_format::fixed, decimals);
  if (decimals == 0) s += '.';  // FORTRAN F10.0 writes the point: "38."
  return s;
}

std::string format_exponent(double value, int digits, ExponentSign sign, char letter) {
  if (auto s = non_finite(value)) return *s;
  if (digits < 1) digits = 1;
  if (value == 0.0) return exact_zero(value, true);
  std::uint64_t mantissa_digits;
  int e10;
  if (significant_digits(std::abs(value), digits, mantissa_digits, e10)) {
    // The FORTRAN 0.dddd mantissa: the digits d.ddd x 10^e10 with the exponent one higher.
    char buf[32];  // "-0.", up to 10 digits, the letter, the sign, up to 3 exponent digits
    char* o = buf;
    if (std::signbit(value)) *o++ = '-';
    *o++ = '0';
    *o++ = '.';
    o = put_digits(o, mantissa_digits, digits);
    *o++ = letter;
    const int exponent = e10 + 1;
    *o++ = exponent < 0 ? '-' : (sign == ExponentSign::Report ? ' ' : '+');
    o = put_digits(o, static_cast<std::uint64_t>(std::abs(exponent)), 2);
    return std::string(buf, o);
  }
  // d.ddde+XX from the C library (which carries the rounding into the exponent), rewritten as
  // the FORTRAN 0.dddd mantissa with the exponent one higher.
  const std::string s = printed_digits(value, std::chars_format::scientific, digits - 1);
  const std::size_t e = s.find('e');
  const bool negative = s[0] == '-';
  std::string mantissa;
  for (std::size_t i = negative ? 1 : 0; i < e; ++i)
    if (std::isdigit(static_cast<unsigned char>(s[i]))) mantissa += s[i];
  const int exponent = std::atoi(s.c_str() + e + 1) + 1;
  std::string out = negative ? "-0." : "0.";
  out += mantissa;
  out += letter;
  out += exponent < 0 ? '-' : (sign == ExponentSign::Report ? ' ' : '+');
  char ebuf[16];
  std::snprintf(ebuf, sizeof ebuf, "%02d", std::abs(exponent));
  out += ebuf;
  return out;
}

std::string right_justify(const std::string& text, int width) {
  std::string out;
  append_right_justified(out, text, width);
  return out;
}

void append_right_justified(std::string& out, const std::string& text, int width) {
  const int n = static_cast<int>(text.size());
  if (n > width) {
    out.append(static_cast<std::size_t>(width > 0 ? width : 0), '*');
    return;
  }
  out.append(static_cast<std::size_t>(width - n), ' ');
  out += text;
}

std::string left_justify(const std::string& text, int width) {
  const int n = static_cast<int>(text.size());
  if (n >= width) return text.substr(0, width > 0 ? width : 0);
  return text + std::string(width - n, ' ');
}

std::string center(const std::string& text, int width) {
  const int n = static_cast<int>(text.size());
  if (n >= width) return text.substr(0, width > 0 ? width : 0);
  const int left = (width - n) / 2;
  return std::string(left, ' ') + text + std::string(width - n - left, ' ');
}

std::string NumberFormat::format(double value, ExponentSign sign) const {
  return kind == Kind::Fixed ? format_fixed(value, digits) : format_exponent(value, digits, sign);
}

double NumberFormat::rounded(double value) const {
  if (!std::isfinite(value)) return value;
  const auto p = parse_printed_value(format(value));
  return p ? p->value : value;
}

double NumberFormat::last_digit_unit(double value) const {
  if (value == 0.0 || !std::isfinite(value)) return std::pow(10.0, -(digits > 0 ? digits : 0));
  const auto p = parse_printed_value(format(value));
  return p ? p->last_digit_unit : std::pow(10.0, -digits);
}

std::optional<PrintedValue> parse_printed_value(std::string_view text) {
  std::size_t i = 0, n = text.size();
  while (i < n && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  while (n > i && std::isspace(static_cast<unsigned char>(text[n - 1]))) --n;
  if (i == n) return std::nullopt;

  bool negative = false;
  if (text[i] == '+' || text[i] == '-') negative = text[i++] == '-';

  // Mantissa digits, the point and the digits after it.
  double mantissa = 0.0;
  int digits = 0, decimals = 0;
  bool point = false;
  for (; i < n; ++i) {
    const char c = text[i];
    if (std::isdigit(static_cast<unsigned char>(c))) {
      mantissa = mantissa * 10.0 + (c - '0');
      ++digits;
      if (point) ++decimals;
    } else if (c == '.' && !point) {
      point = true;
    } else {
      break;
    }
  }
  if (digits == 0) return std::nullopt;

  // Exponent: E or D, then a sign, a blank (the report's positive sign) or nothing.
  int exponent = 0;
  if (i < n) {
    const char letter = static_cast<char>(std::toupper(static_cast<unsigned char>(text[i])));
    if (letter != 'E' && letter != 'D') return std::nullopt;
    ++i;
    bool exp_negative = false;
    if (i < n && (text[i] == '+' || text[i] == '-' || text[i] == ' '))
      exp_negative = text[i++] == '-';
    while (i < n && text[i] == ' ') ++i;  // "E  5": blanks read as leading zeros
    int exp_digits = 0;
    for (; i < n && std::isdigit(static_cast<unsigned char>(text[i])); ++i, ++exp_digits)
      exponent = exponent * 10 + (text[i] - '0');
    if (exp_digits == 0 || i != n) return std::nullopt;
    if (exp_negative) exponent = -exponent;
  }

  // Scale through the decimal exponent once so that "0.2154E+00" reads as 0.2154 exactly as
  // strtod would.
  const int scale = exponent - decimals;
  double value = scale >= 0 ? mantissa * std::pow(10.0, scale) : mantissa / std::pow(10.0, -scale);
  if (negative) value = -value;
  return PrintedValue{value, std::pow(10.0, scale)};
}

}  // namespace hsri3d
