#include "hsri3d/output/json_writer.h"

#include <charconv>
#include <cmath>

namespace hsri3d {
namespace {

// Appends the quoted, escaped string when every byte is below 0x80 (nlohmann's escapes, with
// ensure_ascii off: the six short forms, \u00xx for the other control characters, DEL as it
// is). False, with nothing appended, for a string with any other byte: nlohmann then checks its
// UTF-8 and escapes it.
bool append_ascii_string(std::string& out, std::string_view s) {
  // One pass for the common case, a string with nothing to escape.
  std::size_t plain = 0;
  while (plain < s.size()) {
    const auto c = static_cast<unsigned char>(s[plain]);
    if (c < 0x20 || c == '"' || c == '\\' || c >= 0x80) break;
    ++plain;
  }
  if (plain == s.size()) {
    out.reserve(out.size() + s.size() + 2);
    out += '"';
    out += s;
    out += '"';
    return true;
  }
  for (std::size_t i = plain; i < s.size(); ++i)
    if (static_cast<unsigned char>(s[i]) >= 0x80) return false;
  out += '"';
  std::size_t run = 0;  // start of the bytes not yet appended
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c != '"' && c != '\\') continue;
    out.append(s.substr(run, i - run));
    run = i + 1;
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default: {
        static constexpr char kHex[] = "0123456789abcdef";
        out += "\\u00";
        out += kHex[c >> 4];
        out += kHex[c & 0xF];
      }
    }
  }
  out.append(s.substr(run));
  out += '"';
  return true;
}

void append_string(std::string& out, std::string_view s) {
  if (!append_ascii_string(out, s)) out += nlohmann::json(std::string(s)).dump();
}

void append_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  // nlohmann's serializer writes a float with its detail::to_chars: the shortest round-trip
  // digits in its own layout ("2.0", "1e-07"); the same call.
  char buf[64];
  out.append(buf, nlohmann::detail::to_chars(buf, buf + sizeof buf, v));
}

template <class I>
void append_integer(std::string& out, I v) {
  char buf[24];
  out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

// A tree in dump's layout, its first line at the current position, nested lines indented from
// `current` spaces.
template <class Json>
void append_tree(std::string& out, const Json& j, int indent, int current) {
  const bool pretty = indent >= 0;
  switch (j.type()) {
    case nlohmann::json::value_t::object:
    case nlohmann::json::value_t::array: {
      const bool object = j.is_object();
      if (j.empty()) {
        out += object ? "{}" : "[]";
        return;
      }
      out += object ? '{' : '[';
      const int inner = current + indent;
      bool first = true;
      for (auto it = j.begin(); it != j.end(); ++it) {
        if (!first) out += ',';
        first = false;
        if (pretty) {
          out += '\n';
          out.append(static_cast<std::size_t>(inner), ' ');
        }
        if (object) {
          append_string(out, it.key());
          out += pretty ? ": " : ":";
        }
        append_tree(out, *it, indent, inner);
      }
      if (pretty) {
        out += '\n';
        out.append(static_cast<std::size_t>(current), ' ');
      }
      out += object ? '}' : ']';
      return;
    }
    case nlohmann::json::value_t::string:
      append_string(out, j.template get_ref<const std::string&>());
      return;
    case nlohmann::json::value_t::number_integer:
      append_integer(out, j.template get<std::int64_t>());
      return;
    case nlohmann::json::value_t::number_unsigned:
      append_integer(out, j.template get<std::uint64_t>());
      return;
    case nlohmann::json::value_t::number_float:
      append_number(out, j.template get<double>());
      return;
    case nlohmann::json::value_t::boolean:
      out += j.template get<bool>() ? "true" : "false";
      return;
    case nlohmann::json::value_t::null:
      out += "null";
      return;
    default:
      out += j.dump();
      return;  // binary, discarded
  }
}

}  // namespace

void JsonWriter::before_value() {
  if (after_key_) {  // the member's name is written already
    after_key_ = false;
    return;
  }
  if (levels_.empty()) return;
  Level& l = levels_.back();
  if (l.count++ > 0) out_ += ',';
  if (indent_ >= 0) {
    out_ += '\n';
    out_.append(static_cast<std::size_t>(indent_) * levels_.size(), ' ');
  }
}

void JsonWriter::open(char bracket) {
  before_value();
  out_ += bracket;
  levels_.push_back({bracket == '{', 0});
}

void JsonWriter::close(char bracket) {
  const Level l = levels_.back();
  levels_.pop_back();
  if (l.count > 0 && indent_ >= 0) {
    out_ += '\n';
    out_.append(static_cast<std::size_t>(indent_) * levels_.size(), ' ');
  }
  out_ += bracket;
}

JsonWriter& JsonWriter::begin_object() {
  open('{');
  return *this;
}
JsonWriter& JsonWriter::end_object() {
  close('}');
  return *this;
}
JsonWriter& JsonWriter::begin_array() {
  open('[');
  return *this;
}
JsonWriter& JsonWriter::end_array() {
  close(']');
  return *this;
}

JsonWriter& JsonWriter::key(std::string_view name) {
  before_value();
  append_string(out_, name);
  out_ += indent_ >= 0 ? ": " : ":";
  after_key_ = true;
  return *this;
}

JsonWriter& JsonWriter::value(std::string_view s) {
  before_value();
  append_string(out_, s);
  return *this;
}
JsonWriter& JsonWriter::value(double v) {
  before_value();
  append_number(out_, v);
  return *this;
}
JsonWriter& JsonWriter::value(std::int64_t v) {
  before_value();
  append_integer(out_, v);
  return *this;
}
JsonWriter& JsonWriter::value(std::uint64_t v) {
  before_value();
  append_integer(out_, v);
  return *this;
}
JsonWriter& JsonWriter::value(bool v) {
  before_value();
  out_ += v ? "true" : "false";
  return *this;
}
JsonWriter& JsonWriter::null() {
  before_value();
  out_ += "null";
  return *this;
}
JsonWriter& JsonWriter::value(const nlohmann::json& j) {
  before_value();
  append_tree(out_, j, indent_, indent_ >= 0 ? indent_ * static_cast<int>(levels_.size()) : 0);
  return *this;
}
JsonWriter& JsonWriter::value(const nlohmann::ordered_json& j) {
  before_value();
  append_tree(out_, j, indent_, indent_ >= 0 ? indent_ * static_cast<int>(levels_.size()) : 0);
  return *this;
}

}  // namespace hsri3d
