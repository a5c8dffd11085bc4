#include "hsri3d/scenario/deck_format.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace hsri3d::scenario {

namespace {

std::string chars(double v, std::chars_format f) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v, f);
  return std::string(buf, r.ptr);
}

// "0.25" -> ".25", "3" -> "3." (a decimal point makes the field's adjustment free).
std::string card_fixed(std::string s) {
  if (s.find('.') == std::string::npos) s += '.';
  if (s.rfind("0.", 0) == 0 && s.size() > 2) s.erase(0, 1);
  if (s.rfind("-0.", 0) == 0 && s.size() > 3) s.erase(1, 1);
  return s;
}

// "1.5e-07" -> "1.5E-07"; a mantissa without a point gets one ("1.E-07").
std::string card_exponent(std::string s) {
  const auto e = s.find_first_of("eE");
  if (e == std::string::npos) return card_fixed(s);
  std::string mantissa = s.substr(0, e), exponent = s.substr(e + 1);
  if (mantissa.find('.') == std::string::npos) mantissa += '.';
  return mantissa + "E" + exponent;
}

std::string right(const std::string& s, int width) {
  return std::string(static_cast<std::size_t>(width) - s.size(), ' ') + s;
}

}  // namespace

std::string shortest(double v) {
  if (v == 0.0) return "0";
  const std::string g = chars(v, std::chars_format::general);
  return g;
}

std::string format_field(double v, int width) {
  if (v == 0.0) return "0.";
  const std::string fixed = card_fixed(chars(v, std::chars_format::fixed));
  if (static_cast<int>(fixed.size()) <= width) return fixed;
  const std::string sci = card_exponent(chars(v, std::chars_format::scientific));
  if (static_cast<int>(sci.size()) <= width) return right(sci, width);
  // Too long to hold exactly: the most significant digits that fit.
  for (int digits = 16; digits >= 1; --digits) {
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, digits);
    const std::string g(buf, r.ptr);
    const bool exponent = g.find_first_of("eE") != std::string::npos;
    const std::string text = exponent ? card_exponent(g) : card_fixed(g);
    if (static_cast<int>(text.size()) <= width) return exponent ? right(text, width) : text;
  }
  return right(sci.substr(0, static_cast<std::size_t>(width)), width);
}

std::string card_line(CardKind kind, char letter,
                      const std::vector<std::pair<int, std::string>>& fields) {
  std::string line(kCardColumns, ' ');
  if (kind == CardKind::Standard) line[0] = letter;
  for (const FieldLayout& l : card_layout(kind)) {
    for (const auto& [n, text] : fields) {
      if (n != l.number) continue;
      const int width = l.end - l.begin + 1;
      const std::string t = text.substr(0, static_cast<std::size_t>(width));
      line.replace(static_cast<std::size_t>(l.begin - 1), t.size(), t);
    }
  }
  const auto last = line.find_last_not_of(' ');
  return last == std::string::npos ? std::string() : line.substr(0, last + 1);
}

std::string deck_text(const std::vector<CardRecord>& cards) {
  std::string out;
  auto add = [&](const CardRecord& c) {
    std::string t = c.text;
    const auto last = t.find_last_not_of(' ');
    out += (last == std::string::npos ? std::string() : t.substr(0, last + 1)) + "\n";
  };
  for (const CardRecord& c : cards) {
    add(c);
    for (const CardRecord& s : c.special) add(s);
  }
  return out;
}

}  // namespace hsri3d::scenario
