#include "hsri3d/deck/fields.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "hsri3d/deck/fields_table.h"

namespace hsri3d {

const FieldSpec* CardSpec::field(int n) const {
  for (const FieldSpec& f : fields)
    if (f.number == n) return &f;
  return nullptr;
}

const std::vector<CardSpec>& card_specs() {
  static const std::vector<CardSpec> specs = deck_detail::make_card_specs();
  return specs;
}

const CardSpec* card_spec(char letter, CardKind kind, const std::string& variant) {
  for (const CardSpec& c : card_specs())
    if (c.letter == letter && c.kind == kind && (variant.empty() || variant == c.variant))
      return &c;
  return nullptr;
}

const CardSpec* card_spec(const CardRecord& c) {
  if (c.kind == CardKind::Illegal) return nullptr;
  return card_spec(c.letter, c.kind, card_variant(c));
}

std::string card_variant(const CardRecord& c) {
  const CardField* f1 = c.field(1);
  const double v = f1 && f1->ok() ? f1->value : 0.0;
  if (c.kind == CardKind::Standard) switch (c.letter) {
      case 'A':
        return v < 0 ? "dimensions" : "inertia";
      case 'K':
        return v == 0.0 ? "forward" : "full";
      case 'N':
        return std::fabs(v) >= 4 ? "angular" : "linear";
      case 'O':
        return v == 7 ? "debug" : "pulse";
      case 'X':
        return v == 1 ? "1" : v == 2 ? "2" : "0";
      default:
        break;
    }
  return "";
}

std::string spec_name(const char* names, int index) {
  std::string all = names;
  int i = 1;
  std::size_t start = 0;
  while (start <= all.size() && !all.empty()) {
    const std::size_t end = all.find('|', start);
    if (i == index) return all.substr(start, end == std::string::npos ? end : end - start);
    if (end == std::string::npos) break;
    start = end + 1;
    ++i;
  }
  return "";
}

std::vector<std::pair<std::string, double>> field_choices(const FieldSpec& f) {
  std::vector<std::pair<std::string, double>> out;
  std::string all = f.choices;
  std::size_t start = 0;
  while (start < all.size()) {
    std::size_t end = all.find('|', start);
    if (end == std::string::npos) end = all.size();
    const std::string item = all.substr(start, end - start);
    const std::size_t eq = item.find('=');
    out.emplace_back(item.substr(0, eq), std::atof(item.c_str() + eq + 1));
    start = end + 1;
  }
  return out;
}

namespace {

using R = FieldRange;

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

std::string with_note(const std::string& text, const FieldSpec& f) {
  return *f.note ? text + " (" + f.note + ")" : text;
}

}  // namespace

bool in_range(const FieldSpec& f, double v) {
  switch (f.range) {
    case R::NonNegative:
      return v >= 0;
    case R::Positive:
      return v > 0;
    case R::Whole:
    case R::Identifier:
      return v == std::floor(v) && v >= f.lo && v <= f.hi;
    case R::Probability:
      return v >= 0 && v <= 1;
    case R::AboveAtMost:
      return v > f.lo && v <= f.hi;
    case R::NonZero:
      return v != 0;
    case R::Pitch:
      return std::fabs(std::cos(v * kDegree)) >= 1e-9;
    default:
      return true;
  }
}

std::string range_expected(const FieldSpec& f) {
  switch (f.range) {
    case R::NonNegative:
      return with_note("must not be negative", f);
    case R::Positive:
      return with_note("must be positive", f);
    case R::Whole:
    case R::Identifier:
      return with_note("expected a whole number " + number_text(f.lo) + "-" + number_text(f.hi), f);
    case R::Probability:
      return with_note("must be in the range 0 to 1", f);
    case R::AboveAtMost:
      return with_note("must be above " + number_text(f.lo) + " and at most " + number_text(f.hi),
                       f);
    case R::NonZero:
      return with_note("expected a negative or a positive number", f);
    case R::Pitch:
      return with_note("must not be 90 degrees in magnitude", f);
    default:
      return "";
  }
}

std::string range_message(const FieldSpec& f, const std::string& found) {
  return range_expected(f) + ", found " + found;
}

std::string range_symbols(const FieldSpec& f) {
  switch (f.range) {
    case R::NonNegative:
      return ">= 0";
    case R::Positive:
      return "> 0";
    case R::Whole:
    case R::Identifier:
      return "whole, " + number_text(f.lo) + " to " + number_text(f.hi);
    case R::Probability:
      return "0 to 1";
    case R::AboveAtMost:
      return "> " + number_text(f.lo) + " and <= " + number_text(f.hi);
    case R::NonZero:
      return "not 0";
    case R::Pitch:
      return "not +-90 deg";
    default:
      return "";
  }
}

}  // namespace hsri3d
