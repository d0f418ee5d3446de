// The JSON reader (see json.h): nlohmann-json's strict parser drives a SAX handler that builds
// JsonValue trees. The library reports an error's byte offset; the line and column are computed
// here from that offset, and each value's start is found from the bytes between two events,
// which can only be white space, ',' and ':'.
#include "perfplot/json.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <system_error>
#include <utility>

#include <nlohmann/json.hpp>

namespace perfplot {

std::string formatError(std::string_view file, const SourceError& error) {
  std::string out(file);
  if (error.line > 0) out += ":" + std::to_string(error.line) + ":" + std::to_string(error.column);
  return out + ": error: " + error.message;
}

const JsonValue* JsonValue::find(std::string_view key) const {
  if (kind != Kind::Object) return nullptr;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (keys[i] == key) return &items[i];
  }
  return nullptr;
}

namespace {

using Json = nlohmann::json;

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

bool isNumberChar(char c) {
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
}

// Google Benchmark writes NaN, -NaN, Infinity and -Infinity, which JSON lacks. Outside strings,
// each such literal is overwritten in a copy by a number of the same length ("0e0", "0.000000"),
// so every byte offset stays true, and its offset is remembered with the value it stands for.
struct NonFinite {
  std::size_t offset;  // where the literal starts (its '-' if signed)
  double value;
};

std::string replaceNonFinite(std::string_view text, std::vector<NonFinite>& found) {
  std::string work(text);
  bool inString = false;
  for (std::size_t i = 0; i < work.size(); ++i) {
    const char c = work[i];
    if (inString) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        inString = false;
      }
      continue;
    }
    if (c == '"') {
      inString = true;
      continue;
    }
    if (c != 'N' && c != 'I') continue;
    const bool negative = i > 0 && work[i - 1] == '-';
    const std::size_t start = negative ? i - 1 : i;
    // Only at the start of a token: "1NaN" or "xNaN" stay as they are, for the parser to refuse.
    if (start > 0 && (std::isalnum(static_cast<unsigned char>(work[start - 1])) ||
                      isNumberChar(work[start - 1]))) {
      continue;
    }
    const std::string_view rest = std::string_view(work).substr(i);
    if (rest.substr(0, 3) == "NaN") {
      work.replace(i, 3, "0e0");
      found.push_back({start, negative ? -std::numeric_limits<double>::quiet_NaN()
                                       : std::numeric_limits<double>::quiet_NaN()});
      i += 2;
    } else if (rest.substr(0, 8) == "Infinity") {
      work.replace(i, 8, "0.000000");
      found.push_back({start, negative ? -std::numeric_limits<double>::infinity()
                                       : std::numeric_limits<double>::infinity()});
      i += 7;
    }
  }
  return work;
}

class TreeBuilder : public nlohmann::json_sax<Json> {
 public:
  TreeBuilder(std::string_view text, std::vector<NonFinite> nonFinite)
      : m_text(text), m_nonFinite(std::move(nonFinite)) {
    if (m_text.substr(0, 3) == "\xEF\xBB\xBF") m_scan = 3;  // the library skips a byte-order mark
  }

  bool null() override { return scalar(JsonValue::Kind::Null, 4); }
  bool boolean(bool b) override {
    if (!scalar(JsonValue::Kind::Bool, b ? 4 : 5)) return false;
    last().boolean = b;
    return true;
  }
  bool number_integer(number_integer_t) override { return number(); }
  bool number_unsigned(number_unsigned_t) override { return number(); }
  bool number_float(number_float_t, const string_t&) override { return number(); }
  bool string(string_t& s) override {
    const std::size_t start = tokenStart();
    m_scan = stringEnd(start);
    if (!add(JsonValue::Kind::String, start)) return false;
    last().text = std::move(s);
    return true;
  }
  bool binary(binary_t&) override { return fail(tokenStart(), "binary values are not JSON"); }

  bool start_object(std::size_t) override { return open(JsonValue::Kind::Object); }
  bool start_array(std::size_t) override { return open(JsonValue::Kind::Array); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

  bool key(string_t& name) override {
    const std::size_t start = tokenStart();
    m_scan = stringEnd(start);
    JsonValue& object = m_stack.back();
    for (const std::string& k : object.keys) {
      if (k == name) return fail(start, "duplicate member name \"" + name + "\" in an object");
    }
    object.keys.push_back(std::move(name));
    return true;
  }

  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& ex) override {
    // `position` counts the bytes read, the offending one included.
    std::string message = ex.what();
    const std::size_t at = message.find(", column ");
    const std::size_t colon = at == std::string::npos ? std::string::npos : message.find(": ", at);
    if (colon != std::string::npos) {
      message = message.substr(colon + 2);
    } else if (message.rfind("[json.exception.", 0) == 0 &&
               message.find("] ") != std::string::npos) {
      message = message.substr(message.find("] ") + 2);
    }
    return fail(position > 0 ? position - 1 : 0, message);
  }

  bool failed() const { return m_failed; }
  const SourceError& error() const { return m_error; }
  JsonValue takeRoot() { return std::move(m_root); }

 private:
  // Where the next token starts: after the previous event's token, past white space, ',' and ':'.
  std::size_t tokenStart() const {
    std::size_t i = m_scan;
    while (i < m_text.size() && (isSpace(m_text[i]) || m_text[i] == ',' || m_text[i] == ':')) ++i;
    return i;
  }

  // One past the closing quote of the string token starting at `start` (already validated).
  std::size_t stringEnd(std::size_t start) const {
    std::size_t i = start + 1;
    while (i < m_text.size() && m_text[i] != '"') i += m_text[i] == '\\' ? 2 : 1;
    return i + 1;
  }

  void place(std::size_t offset, int& line, int& column) const {
    if (offset > m_text.size()) offset = m_text.size();
    line = 1;
    std::size_t lineStart = 0;
    for (std::size_t i = 0; i < offset; ++i) {
      if (m_text[i] == '\n') {
        ++line;
        lineStart = i + 1;
      }
    }
    column = int(offset - lineStart) + 1;
  }

  bool fail(std::size_t offset, std::string message) {
    if (m_failed) return false;
    m_failed = true;
    place(offset, m_error.line, m_error.column);
    m_error.message = std::move(message);
    return false;
  }

  JsonValue& last() { return m_stack.empty() ? m_root : m_stack.back().items.back(); }

  bool add(JsonValue::Kind kind, std::size_t start) {
    JsonValue v;
    v.kind = kind;
    place(start, v.line, v.column);
    if (m_stack.empty()) {
      m_root = std::move(v);
    } else {
      m_stack.back().items.push_back(std::move(v));
    }
    return true;
  }

  bool scalar(JsonValue::Kind kind, std::size_t length) {
    const std::size_t start = tokenStart();
    m_scan = start + length;
    return add(kind, start);
  }

  bool number() {
    const std::size_t start = tokenStart();
    std::size_t end = start;
    while (end < m_text.size() && isNumberChar(m_text[end])) ++end;
    m_scan = end;
    double value = 0.0;
    bool special = false;
    for (const NonFinite& n : m_nonFinite) {
      if (n.offset == start) {
        value = n.value;
        special = true;
      }
    }
    if (!special) {
      const std::string_view digits = m_text.substr(start, end - start);
      const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
      if (ec != std::errc() || ptr != digits.data() + digits.size() || !std::isfinite(value)) {
        return fail(start,
                    "the number " + std::string(digits) + " is outside the range of a double");
      }
    }
    if (!add(JsonValue::Kind::Number, start)) return false;
    last().number = value;
    return true;
  }

  bool open(JsonValue::Kind kind) {
    const std::size_t start = tokenStart();
    m_scan = start + 1;
    if (int(m_stack.size()) >= MAX_JSON_DEPTH) {
      return fail(start, "arrays and objects nested deeper than " + std::to_string(MAX_JSON_DEPTH) +
                             " levels");
    }
    JsonValue v;
    v.kind = kind;
    place(start, v.line, v.column);
    m_stack.push_back(std::move(v));
    return true;
  }

  bool close() {
    m_scan = tokenStart() + 1;
    JsonValue done = std::move(m_stack.back());
    m_stack.pop_back();
    if (m_stack.empty()) {
      m_root = std::move(done);
    } else {
      m_stack.back().items.push_back(std::move(done));
    }
    return true;
  }

  std::string_view m_text;  // the bytes parsed (NaN and Infinity replaced), for places and digits
  std::vector<NonFinite> m_nonFinite;
  std::size_t m_scan = 0;
  std::vector<JsonValue> m_stack;  // the open arrays and objects, outermost first
  JsonValue m_root;
  bool m_failed = false;
  SourceError m_error;
};

}  // namespace

std::optional<JsonValue> parseJson(std::string_view text, SourceError& error) {
  std::vector<NonFinite> nonFinite;
  const std::string work = replaceNonFinite(text, nonFinite);
  // The builder reads the copy: its offsets are the text's, and its numbers are numbers.
  TreeBuilder builder(work, std::move(nonFinite));
  bool ok = false;
  try {
    ok = Json::sax_parse(work.begin(), work.end(), &builder, nlohmann::detail::input_format_t::json,
                         true, false);
  } catch (const std::exception& e) {
    // The handler never throws; anything from the library is reported at the start of the text.
    if (!builder.failed()) {
      error = SourceError{1, 1, e.what()};
      return std::nullopt;
    }
  }
  if (!ok || builder.failed()) {
    error = builder.error();
    if (error.message.empty()) error = SourceError{1, 1, "the JSON value could not be read"};
    return std::nullopt;
  }
  return builder.takeRoot();
}

}  // namespace perfplot
