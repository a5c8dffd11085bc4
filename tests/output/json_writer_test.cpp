// JsonWriter against nlohmann's own dump: the same bytes for every kind of value,
// every indent and both object orders.
#include "hsri3d/output/json_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

namespace hsri3d {
namespace {

// A string from an alphabet with every case the escaping has: printable ASCII, the six short
// escapes, other control characters, DEL, and valid UTF-8 of two, three and four bytes.
std::string random_string(std::mt19937_64& rng) {
  static const std::string pieces[] = {"a",
                                       "Z",
                                       "7",
                                       " ",
                                       "~",
                                       "/",
                                       "\"",
                                       "\\",
                                       "\b",
                                       "\f",
                                       "\n",
                                       "\r",
                                       "\t",
                                       std::string(1, '\0'),
                                       "\x01",
                                       "\x1f",
                                       "\x7f",
                                       "\xc3\xa9",
                                       "\xe2\x82\xac",
                                       "\xf0\x9d\x84\x9e"};
  const bool plain = rng() % 2 == 0;  // half plain ASCII (the common case)
  std::string s;
  for (int n = static_cast<int>(rng() % 13); n > 0; --n)
    s += pieces[rng() % (plain ? 5 : std::size(pieces))];
  return s;
}

double random_double(std::mt19937_64& rng) {
  static const double special[] = {0.0,
                                   -0.0,
                                   2.0,
                                   1e-7,
                                   386.40000000000003,
                                   1e300,
                                   std::numeric_limits<double>::denorm_min(),
                                   std::numeric_limits<double>::quiet_NaN(),
                                   -std::numeric_limits<double>::infinity()};
  if (rng() % 3 == 0) return special[rng() % std::size(special)];
  return std::ldexp(static_cast<double>(rng() >> 11) * 0x1p-53 - 0.5,
                    static_cast<int>(rng() % 61) - 30);
}

// A whole tree handed to the writer at the top: the text of j.dump(indent).
template <class Json>
std::string json_text(const Json& j, int indent = -1) {
  JsonWriter w(indent);
  w.value(j);
  return w.take();
}

template <class Json>
Json random_value(std::mt19937_64& rng, int depth) {
  switch (rng() % (depth > 0 ? 9 : 7)) {
    case 0:
      return Json(nullptr);
    case 1:
      return Json(rng() % 2 == 0);
    case 2:
      return Json(static_cast<std::int64_t>(rng()));
    case 3:
      return Json(static_cast<std::uint64_t>(rng()));
    case 4:
    case 5:
      return Json(random_double(rng));
    case 6:
      return Json(random_string(rng));
    case 7: {
      Json a = Json::array();
      for (int n = static_cast<int>(rng() % 5); n > 0; --n)
        a.push_back(random_value<Json>(rng, depth - 1));
      return a;
    }
    default: {
      Json o = Json::object();
      for (int n = static_cast<int>(rng() % 5); n > 0; --n)
        o[random_string(rng)] = random_value<Json>(rng, depth - 1);
      return o;
    }
  }
}

// Writes j through the writer's calls (not as one tree), recursively.
template <class Json>
void write_through(JsonWriter& w, const Json& j) {
  if (j.is_object()) {
    w.begin_object();
    for (auto it = j.begin(); it != j.end(); ++it) {
      w.key(it.key());
      write_through(w, *it);
    }
    w.end_object();
  } else if (j.is_array()) {
    w.begin_array();
    for (const auto& e : j) write_through(w, e);
    w.end_array();
  } else if (j.is_string()) {
    w.value(j.template get_ref<const std::string&>());
  } else if (j.is_number_float()) {
    w.value(j.template get<double>());
  } else if (j.is_number_unsigned()) {
    w.value(j.template get<std::uint64_t>());
  } else if (j.is_number_integer()) {
    w.value(j.template get<std::int64_t>());
  } else if (j.is_boolean()) {
    w.value(j.template get<bool>());
  } else {
    w.null();
  }
}

template <class Json>
void expect_same_text_on_random_trees() {
  std::mt19937_64 rng(20261216);
  for (int k = 0; k < 1000; ++k) {
    const Json j = random_value<Json>(rng, 4);
    for (const int indent : {-1, 0, 1, 2, 4}) {
      const std::string expected = j.dump(indent);
      ASSERT_EQ(json_text(j, indent), expected) << "tree " << k << ", indent " << indent;
      JsonWriter calls(indent);
      write_through(calls, j);
      ASSERT_EQ(calls.text(), expected) << "tree " << k << ", indent " << indent;
      // A tree handed to the writer inside an object and an array, at depth 2.
      JsonWriter nested(indent);
      nested.begin_object().key("a").begin_array().value(j).end_array().end_object();
      ASSERT_EQ(nested.text(), Json({{"a", Json::array({j})}}).dump(indent)) << "tree " << k;
    }
  }
}

TEST(JsonWriter, SameBytesAsNlohmannDumpOnRandomTrees) {
  expect_same_text_on_random_trees<nlohmann::json>();
  expect_same_text_on_random_trees<nlohmann::ordered_json>();
}

TEST(JsonWriter, EscapesAndNumbersAsNlohmannWritesThem) {
  EXPECT_EQ(json_text(nlohmann::json(std::string("q\"b\\n\n t\t c\x01 del\x7f e\xc3\xa9"))),
            "\"q\\\"b\\\\n\\n t\\t c\\u0001 del\x7f e\xc3\xa9\"");
  EXPECT_EQ(json_text(nlohmann::json(std::string(1, '\0'))), "\"\\u0000\"");
  EXPECT_EQ(json_text(nlohmann::json(2.0)), "2.0");
  EXPECT_EQ(json_text(nlohmann::json(-0.0)), "-0.0");
  EXPECT_EQ(json_text(nlohmann::json(1e-7)), "1e-07");
  EXPECT_EQ(json_text(nlohmann::json(std::nan(""))), "null");
  EXPECT_EQ(json_text(nlohmann::json(std::numeric_limits<std::int64_t>::min())),
            "-9223372036854775808");
  JsonWriter w(1);
  w.begin_object().member("x", std::nan("")).member("n", -3).member("s", "t").end_object();
  EXPECT_EQ(w.text(), "{\n \"x\": null,\n \"n\": -3,\n \"s\": \"t\"\n}");
}

TEST(JsonWriter, EmptyContainersAndNesting) {
  JsonWriter w(1);
  w.begin_object();
  w.key("a").begin_array().end_array();
  w.key("o").begin_object().end_object();
  w.key("n").begin_object().key("x").begin_array().value(1).value(2).end_array();
  w.key("y").null().end_object();
  w.end_object();
  EXPECT_EQ(w.text(),
            "{\n \"a\": [],\n \"o\": {},\n \"n\": {\n  \"x\": [\n   1,\n   2\n  ],\n  \"y\": "
            "null\n }\n}");
  JsonWriter c;
  c.begin_array().begin_object().end_object().value(true).value("").end_array();
  EXPECT_EQ(c.text(), "[{},true,\"\"]");
}

TEST(JsonWriter, InvalidUtf8IsRefusedAsNlohmannRefusesIt) {
  const nlohmann::json j = std::string("bad \xff byte");
  EXPECT_THROW(j.dump(), nlohmann::json::type_error);
  EXPECT_THROW(json_text(j), nlohmann::json::type_error);
  JsonWriter w(1);
  w.begin_object();
  EXPECT_THROW(w.key("k\xc3"), nlohmann::json::type_error);
  EXPECT_THROW(w.value(std::string("\xe2\x82")), nlohmann::json::type_error);
}

}  // namespace
}  // namespace hsri3d
