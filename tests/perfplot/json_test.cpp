// The strict JSON reader: what it accepts and decodes, and where and why it refuses the rest.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "perfplot/json.h"

namespace {

using perfplot::JsonValue;
using perfplot::parseJson;
using perfplot::SourceError;

JsonValue parsed(const std::string& text) {
  SourceError error;
  std::optional<JsonValue> v = parseJson(text, error);
  EXPECT_TRUE(v.has_value()) << text << ": " << error.line << ":" << error.column << " "
                             << error.message;
  return v ? *v : JsonValue{};
}

TEST(Json, ObjectsArraysAndScalars) {
  const JsonValue v = parsed(
      R"({"a": [1, -2.5, 3e2, 0, -0, 1E-2, 12.5e+1], "b": {"c": true, "d": false, "e": null}, "s": "x"})");
  ASSERT_TRUE(v.isObject());
  ASSERT_EQ(v.keys.size(), 3u);
  EXPECT_EQ(v.keys[0], "a");
  EXPECT_EQ(v.keys[1], "b");
  EXPECT_EQ(v.keys[2], "s");
  const JsonValue* a = v.find("a");
  ASSERT_TRUE(a && a->isArray());
  ASSERT_EQ(a->items.size(), 7u);
  const double want[] = {1.0, -2.5, 300.0, 0.0, 0.0, 0.01, 125.0};
  for (std::size_t i = 0; i < 7; ++i) EXPECT_EQ(a->items[i].number, want[i]) << i;
  EXPECT_TRUE(std::signbit(a->items[4].number));  // -0 keeps its sign
  const JsonValue* b = v.find("b");
  ASSERT_TRUE(b && b->isObject());
  EXPECT_EQ(b->find("c")->kind, JsonValue::Kind::Bool);
  EXPECT_TRUE(b->find("c")->boolean);
  EXPECT_FALSE(b->find("d")->boolean);
  EXPECT_EQ(b->find("e")->kind, JsonValue::Kind::Null);
  EXPECT_EQ(v.find("s")->text, "x");
  EXPECT_EQ(v.find("missing"), nullptr);
  EXPECT_EQ(a->find("a"), nullptr);  // an array has no members
}

TEST(Json, EmptyContainersAndWhiteSpace) {
  const JsonValue v = parsed(" \t\r\n[ {} , [ ] ,\"\" ]\n");
  ASSERT_TRUE(v.isArray());
  ASSERT_EQ(v.items.size(), 3u);
  EXPECT_TRUE(v.items[0].isObject());
  EXPECT_TRUE(v.items[0].keys.empty());
  EXPECT_TRUE(v.items[1].isArray());
  EXPECT_TRUE(v.items[1].items.empty());
  EXPECT_EQ(v.items[2].text, "");
}

TEST(Json, StringEscapesDecodeToUtf8) {
  const JsonValue v = parsed(R"("\" \\ \/ \b \f \n \r \t \u0041 \u00e9 \u20AC \uD83D\uDE00")");
  EXPECT_EQ(v.text, "\" \\ / \b \f \n \r \t A \xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80");
  EXPECT_EQ(parsed("\"h\xC3\xA9llo \xF0\x9F\x98\x80\"").text, "h\xC3\xA9llo \xF0\x9F\x98\x80");
  EXPECT_EQ(parsed(R"("\u0000")").text, std::string(1, '\0'));
}

TEST(Json, GoogleBenchmarkNonFiniteNumbers) {
  const JsonValue v = parsed("[NaN, -NaN, Infinity, -Infinity]");
  ASSERT_EQ(v.items.size(), 4u);
  EXPECT_TRUE(std::isnan(v.items[0].number));
  EXPECT_TRUE(std::isnan(v.items[1].number));
  EXPECT_EQ(v.items[2].number, INFINITY);
  EXPECT_EQ(v.items[3].number, -INFINITY);
}

TEST(Json, ValuesKnowWhereTheyStart) {
  const JsonValue v = parsed("{\n  \"k\": [10,\n    20]\n}");
  EXPECT_EQ(v.line, 1);
  EXPECT_EQ(v.column, 1);
  const JsonValue& k = v.items[0];
  EXPECT_EQ(k.line, 2);
  EXPECT_EQ(k.column, 8);
  EXPECT_EQ(k.items[0].line, 2);
  EXPECT_EQ(k.items[0].column, 9);
  EXPECT_EQ(k.items[1].line, 3);
  EXPECT_EQ(k.items[1].column, 5);
}

TEST(Json, AByteOrderMarkIsSkippedAndCounted) {
  const JsonValue v = parsed("\xEF\xBB\xBF[1]");
  ASSERT_TRUE(v.isArray());
  EXPECT_EQ(v.column, 4);
  EXPECT_EQ(v.items[0].column, 5);
}

TEST(Json, NonFiniteLiteralsInsideStringsStayText) {
  const JsonValue v = parsed(R"({"NaN": "Infinity", "x": -Infinity})");
  EXPECT_EQ(v.keys[0], "NaN");
  EXPECT_EQ(v.items[0].text, "Infinity");
  EXPECT_EQ(v.items[1].number, -INFINITY);
  EXPECT_EQ(v.items[1].column, 26);
}

TEST(Json, NestingUpToTheLimit) {
  const int depth = perfplot::MAX_JSON_DEPTH;
  const JsonValue v =
      parsed(std::string(std::size_t(depth), '[') + std::string(std::size_t(depth), ']'));
  EXPECT_TRUE(v.isArray());
}

struct Bad {
  std::string text;
  int line;
  int column;
  std::string message;  // a part of the message
};

class JsonErrors : public testing::TestWithParam<Bad> {};

TEST_P(JsonErrors, SayWhereAndWhatWasExpected) {
  const Bad& bad = GetParam();
  SourceError error;
  EXPECT_FALSE(parseJson(bad.text, error).has_value());
  EXPECT_EQ(error.line, bad.line) << error.message;
  EXPECT_EQ(error.column, bad.column) << error.message;
  EXPECT_NE(error.message.find(bad.message), std::string::npos) << error.message;
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, JsonErrors,
    testing::Values(
        // The messages are nlohmann-json's; the places are computed from its byte offsets.
        Bad{"", 1, 1, "unexpected end of input; expected '[', '{', or a literal"},
        Bad{"   \n  ", 2, 3, "unexpected end of input"},
        Bad{"{\"a\": 1,}", 1, 9,
            "while parsing object key - unexpected '}'; expected string literal"},
        Bad{"[1, 2,]", 1, 7, "unexpected ']'; expected '[', '{', or a literal"},
        Bad{"[\n1,\n]", 3, 1, "unexpected ']'"},
        Bad{"[1 2]", 1, 4, "while parsing array - unexpected number literal; expected ']'"},
        Bad{"{\"a\": 1 \"b\": 2}", 1, 11,
            "while parsing object - unexpected string literal; expected '}'"},
        Bad{"{\"a\" 1}", 1, 6,
            "while parsing object separator - unexpected number literal; expected ':'"},
        Bad{"{a: 1}", 1, 2, "while parsing object key - invalid literal"},
        Bad{"{'a': 1}", 1, 2, "expected string literal"},
        Bad{"{\n  \"name\": \"x\",\n  \"name\": \"y\"\n}", 3, 3,
            "duplicate member name \"name\" in an object"},
        Bad{"[01]", 1, 3, "unexpected number literal; expected ']'"},
        Bad{"-", 1, 2, "invalid number; expected digit after '-'"},
        Bad{"1.", 1, 3, "invalid number; expected digit after '.'"},
        Bad{"[1.e5]", 1, 4, "expected digit after '.'"},
        Bad{"1e+", 1, 4, "expected digit after exponent sign"}, Bad{"+1", 1, 1, "invalid literal"},
        Bad{"[1e999]", 1, 6, "number overflow parsing '1e999'"},
        Bad{"tru", 1, 4, "invalid literal; last read: 'tru'"},
        Bad{"[True]", 1, 2, "invalid literal"}, Bad{"-Inf", 1, 2, "expected digit after '-'"},
        Bad{"\"abc", 1, 5, "invalid string: missing closing quote"},
        Bad{"[\"ab\\", 1, 6, "invalid string"},
        Bad{"\"a\\q\"", 1, 4, "invalid string: forbidden character after backslash"},
        Bad{"\"\\u12G4\"", 1, 6, "'\\u' must be followed by 4 hex digits"},
        Bad{"\"\\uD800\"", 1, 8, "surrogate U+D800..U+DBFF must be followed by U+DC00..U+DFFF"},
        Bad{"\"\\uD800\\u0041\"", 1, 13, "must be followed by U+DC00..U+DFFF"},
        Bad{"\"\\uDC00\"", 1, 7, "surrogate U+DC00..U+DFFF must follow U+D800..U+DBFF"},
        Bad{"\"a\tb\"", 1, 3, "control character U+0009 (HT) must be escaped"},
        Bad{"\"a\nb\"", 1, 3, "control character U+000A"},
        Bad{"\"\xFF\"", 1, 2, "ill-formed UTF-8 byte"},
        Bad{"\"\xC3(\"", 1, 3, "ill-formed UTF-8 byte"},
        Bad{"\"\xED\xA0\x80\"", 1, 3, "ill-formed UTF-8 byte"},
        Bad{"\"\xC0\xAF\"", 1, 2, "ill-formed UTF-8 byte"},
        Bad{"{} x", 1, 4, "expected end of input"}, Bad{"[", 1, 2, "unexpected end of input"},
        Bad{"{\"a\":", 1, 6, "unexpected end of input"}, Bad{"[NaNx]", 1, 5, "invalid literal"},
        Bad{std::string(300, '['), 1, 257, "arrays and objects nested deeper than 256 levels"}));

TEST(Json, EveryPrefixAndEveryFlippedByteIsAnsweredWithoutCrashing) {
  const std::string doc =
      "{\"benchmarks\": [{\"name\": \"a/1\", \"real_time\": 1.5e+00, \"x\": [true, null, "
      "\"\\u00e9\"]}]}";
  for (std::size_t n = 0; n < doc.size(); ++n) {
    SourceError error;
    const std::optional<JsonValue> v = parseJson(doc.substr(0, n), error);
    EXPECT_FALSE(v.has_value()) << n;  // every proper prefix is incomplete
    EXPECT_EQ(error.line, 1);
    EXPECT_GE(error.column, 1);
    EXPECT_LE(error.column, int(n) + 1);
  }
  for (std::size_t i = 0; i < doc.size(); ++i) {
    for (unsigned bit = 0; bit < 8; ++bit) {
      std::string damaged = doc;
      damaged[i] = char(damaged[i] ^ char(1u << bit));
      SourceError error;
      if (!parseJson(damaged, error)) {
        EXPECT_FALSE(error.message.empty());
      }
    }
  }
}

TEST(Json, ErrorsFormatAsFileLineColumn) {
  EXPECT_EQ(perfplot::formatError("r.json", SourceError{3, 7, "expected ':'"}),
            "r.json:3:7: error: expected ':'");
  EXPECT_EQ(perfplot::formatError("r.json", SourceError{0, 0, "no runs"}),
            "r.json: error: no runs");
}

}  // namespace
