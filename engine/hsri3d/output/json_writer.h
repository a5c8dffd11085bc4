#pragma once
// A JSON text written as it goes, in the layout of nlohmann's dump(indent) byte for byte
// (indent < 0: compact), for the results files written once a deck. Building the JSON summary
// as a tree of nlohmann values first (one allocation per key and value, 294 channels of 11
// each) and then dumping it was a tenth of the instructions of a whole `hsri3d run`
// (docs/performance.md); the summary is now written straight from the results, and only the
// parts that are trees already (controls, statistics, injury data, ratings) are walked.
//
// Strings of ASCII are escaped here as nlohmann escapes them; a string with bytes above 0x7F
// is left to nlohmann (which checks its UTF-8 and throws on bad bytes, as the dump did);
// floating-point numbers go through the number formatting nlohmann's serializer calls, and a
// number that is not finite is written as null. tests/output/json_writer_test.cpp checks the
// text against nlohmann's dump.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace hsri3d {

class JsonWriter {
 public:
  explicit JsonWriter(int indent = -1) : indent_(indent) {}

  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  // The next member's name (inside an object); its value follows.
  JsonWriter& key(std::string_view name);

  JsonWriter& value(std::string_view s);
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& value(const std::string& s) { return value(std::string_view(s)); }
  JsonWriter& value(double v);
  JsonWriter& value(std::int64_t v);
  JsonWriter& value(std::uint64_t v);
  JsonWriter& value(int v) { return value(static_cast<std::int64_t>(v)); }
  JsonWriter& value(long long v) { return value(static_cast<std::int64_t>(v)); }
  JsonWriter& value(unsigned long long v) { return value(static_cast<std::uint64_t>(v)); }
  JsonWriter& value(bool v);
  JsonWriter& null();
  // A whole tree, laid out at the current depth.
  JsonWriter& value(const nlohmann::json& j);
  JsonWriter& value(const nlohmann::ordered_json& j);

  // key(name).value(v)
  template <class T>
  JsonWriter& member(std::string_view name, const T& v) {
    return key(name).value(v);
  }

  const std::string& text() const { return out_; }
  std::string take() { return std::move(out_); }

 private:
  void before_value();
  void open(char bracket);
  void close(char bracket);

  struct Level {
    bool object;
    int count;  // members or elements written so far
  };
  int indent_;
  std::string out_;
  std::vector<Level> levels_;
  bool after_key_ = false;
};

}  // namespace hsri3d
