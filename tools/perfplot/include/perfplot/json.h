#pragma once
// A strict JSON reader (RFC 8259) for Google Benchmark's output, built on nlohmann-json's parser:
// objects, arrays, strings with every escape, numbers, true, false and null, as a small tree that
// remembers where each value starts, so later checks can name a line and column too.
//
// Strict means: no comments, no trailing commas, no single quotes, no leading zeros or '+' signs,
// no raw control characters in strings, valid UTF-8 and paired surrogates only, no duplicate keys
// in an object, nothing but white space after the value. One extension: the number literals
// NaN, -NaN, Infinity and -Infinity, because Google Benchmark writes them for non-finite values.
//
// Any input gives either a value or an error with its line and column (both from 1; columns count
// bytes, computed from the library's byte offset) and what was expected there; nothing throws,
// and nesting is bounded.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace perfplot {

// Where an input is wrong and why. A line of 0 means the error has no place in the text.
struct SourceError {
  int line = 0;
  int column = 0;
  std::string message;
};

// "file:line:col: error: message", or "file: error: message" without a place.
std::string formatError(std::string_view file, const SourceError& error);

struct JsonValue {
  enum class Kind { Null, Bool, Number, String, Array, Object };

  Kind kind = Kind::Null;
  bool boolean = false;
  double number = 0.0;
  std::string text;               // a string's contents, decoded to UTF-8
  std::vector<JsonValue> items;   // an array's elements, or an object's member values
  std::vector<std::string> keys;  // an object's member names, in order, parallel to `items`
  int line = 0;                   // where the value starts
  int column = 0;

  bool isObject() const { return kind == Kind::Object; }
  bool isArray() const { return kind == Kind::Array; }
  bool isString() const { return kind == Kind::String; }
  bool isNumber() const { return kind == Kind::Number; }
  // The member named `key` of an object, or nullptr (also for a value that is not an object).
  const JsonValue* find(std::string_view key) const;
};

// The deepest nesting of arrays and objects the reader accepts.
inline constexpr int MAX_JSON_DEPTH = 256;

// Parses the whole text as one JSON value, or returns nothing with `error` set.
std::optional<JsonValue> parseJson(std::string_view text, SourceError& error);

}  // namespace perfplot
