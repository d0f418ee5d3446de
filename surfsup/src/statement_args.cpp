#include "statement_args.h"

#include <algorithm>
#include <cctype>
#include <utility>

#include "number_parse.h"
#include "text_format.h"

namespace surfsup {

bool validName(const std::string& text) {
  if (text.empty()) return false;
  const auto c0 = static_cast<unsigned char>(text.front());
  if (!std::isalpha(c0) && c0 != '_') return false;
  return std::all_of(text.begin(), text.end(), [](char ch) {
    const auto c = static_cast<unsigned char>(ch);
    return std::isalnum(c) || c == '_' || c == '-' || c == '.';
  });
}

StatementArgs::StatementArgs(const std::string& file, const Line& line, Diagnostics& diagnostics,
                             std::size_t first)
    : m_file(file), m_line(line), m_diagnostics(diagnostics), m_pos(first) {}

void StatementArgs::error(const Token& t, std::string message) { error(at(t), std::move(message)); }

void StatementArgs::error(const SourceLocation& where, std::string message) {
  m_diagnostics.error(where, std::move(message));
  m_failed = true;
}

const Token* StatementArgs::peek(std::size_t ahead) const {
  return m_pos + ahead < m_line.tokens.size() ? &m_line.tokens[m_pos + ahead] : nullptr;
}

namespace {
std::string describe(const Token& t) {
  return t.kind == Token::Kind::String ? "the string " + t.text : "'" + t.text + "'";
}
}  // namespace

const Token* StatementArgs::next(const std::string& what, const char* expected) {
  if (done()) {
    const Token& lastToken = m_line.tokens.back();
    error({m_file, m_line.number, lastToken.column + int(lastToken.text.size()) + 1},
          std::string("expected ") + expected + " for " + what + ", found the end of the line");
    return nullptr;
  }
  return &m_line.tokens[m_pos];
}

std::optional<std::string> StatementArgs::name(const std::string& what) {
  const Token* t = next(what, "a name");
  if (t == nullptr) return std::nullopt;
  if (t->kind != Token::Kind::Word || !validName(t->text)) {
    error(*t, "expected a name for " + what + ", found " + describe(*t) +
                  " (a name is a letter or '_', then letters, digits, '_', '-' or '.')");
    if (t->kind != Token::Kind::Word) ++m_pos;
    return std::nullopt;
  }
  ++m_pos;
  m_last = t;
  return t->text;
}

std::optional<std::string> StatementArgs::word(const std::string& what) {
  const Token* t = next(what, "a word");
  if (t == nullptr) return std::nullopt;
  if (t->kind != Token::Kind::Word) {
    error(*t, "expected a word for " + what + ", found " + describe(*t));
    ++m_pos;
    return std::nullopt;
  }
  ++m_pos;
  m_last = t;
  return t->text;
}

std::optional<std::string> StatementArgs::string(const std::string& what) {
  const Token* t = next(what, "a double-quoted string");
  if (t == nullptr) return std::nullopt;
  if (t->kind != Token::Kind::String) {
    error(*t, "expected a double-quoted string for " + what + ", found " + describe(*t));
    if (t->kind != Token::Kind::Word) ++m_pos;
    return std::nullopt;
  }
  ++m_pos;
  m_last = t;
  return t->value;
}

std::optional<double> StatementArgs::real(const std::string& what) {
  const Token* t = next(what, "a number");
  if (t == nullptr) return std::nullopt;
  if (t->kind == Token::Kind::Word) {
    // Not consumed: it may be the next parameter's keyword.
    if (isNonFiniteWord(t->text)) {
      error(*t, "'" + t->text + "' is not a finite number (for " + what + ")");
    } else {
      error(*t, "expected a number for " + what + ", found '" + t->text + "'");
    }
    return std::nullopt;
  }
  ++m_pos;
  m_last = t;
  if (t->kind == Token::Kind::String) {
    error(*t, "expected a number for " + what + ", found " + describe(*t));
    return std::nullopt;
  }
  if (isNonFiniteWord(t->text)) {  // "-inf", "+nan"
    error(*t, "'" + t->text + "' is not a finite number (for " + what + ")");
    return std::nullopt;
  }
  const ParsedReal r = parseReal(t->text);
  switch (r.error) {
    case NumberError::None: return r.value;
    case NumberError::Malformed:
      error(*t, "malformed number '" + t->text + "' for " + what);
      return std::nullopt;
    case NumberError::NotFinite:
    case NumberError::OutOfRange:
      error(*t, "number '" + t->text + "' for " + what +
                    " is out of range: it is not a finite double-precision value");
      return std::nullopt;
  }
  return std::nullopt;
}

std::optional<long long> StatementArgs::integer(const std::string& what) {
  const Token* t = next(what, "an integer");
  if (t == nullptr) return std::nullopt;
  if (t->kind == Token::Kind::Word) {
    error(*t, "expected an integer for " + what + ", found '" + t->text + "'");
    return std::nullopt;
  }
  ++m_pos;
  m_last = t;
  if (t->kind == Token::Kind::String) {
    error(*t, "expected an integer for " + what + ", found " + describe(*t));
    return std::nullopt;
  }
  const ParsedInteger r = parseInteger(t->text);
  switch (r.error) {
    case NumberError::None: return r.value;
    case NumberError::Malformed:
      if (parseReal(t->text).error == NumberError::None) {
        error(*t, "expected an integer for " + what + ", found '" + t->text + "'");
      } else {
        error(*t, "malformed number '" + t->text + "' for " + what);
      }
      return std::nullopt;
    case NumberError::NotFinite:
    case NumberError::OutOfRange:
      error(*t, "integer '" + t->text + "' for " + what + " is out of range");
      return std::nullopt;
  }
  return std::nullopt;
}

std::optional<glm::dvec3> StatementArgs::vec3(const std::string& what) {
  glm::dvec3 v{0.0};
  for (int i = 0; i < 3; ++i) {
    const auto x = real(what);
    if (!x) return std::nullopt;
    v[i] = *x;
  }
  return v;
}

std::optional<bool> StatementArgs::onOff(const std::string& what) {
  const Token* t = next(what, "on or off");
  if (t == nullptr) return std::nullopt;
  if (t->text != "on" && t->text != "off") {
    error(*t, "expected on or off for " + what + ", found " + describe(*t));
    if (t->kind != Token::Kind::Word) ++m_pos;
    return std::nullopt;
  }
  ++m_pos;
  m_last = t;
  return t->text == "on";
}

bool StatementArgs::atLeast(double value, double min, bool exclusive, const std::string& what) {
  if (exclusive ? value > min : value >= min) return true;
  error(*m_last, what + " must be " + (exclusive ? "> " : ">= ") + formatReal(min, 17) +
                     ", found " + m_last->text);
  return false;
}

// FIDELITY: the paper gives intensities as (hue, saturation, value) only; RGB is accepted too,
// and both become linear RGB (docs/renderer.md, "Screen conventions": Colour).
std::optional<Colour> StatementArgs::colour(const std::string& what) {
  const Token* t = next(what, "hsv or rgb");
  if (t == nullptr) return std::nullopt;
  if (t->text != "hsv" && t->text != "rgb") {
    error(*t, "expected hsv or rgb for " + what + ", found " + describe(*t));
    if (t->kind != Token::Kind::Word) ++m_pos;
    return std::nullopt;
  }
  ++m_pos;
  m_last = t;
  const bool hsv = t->text == "hsv";
  static const char* const HSV_NAMES[] = {"hue", "saturation", "value"};
  static const char* const RGB_NAMES[] = {"red", "green", "blue"};
  glm::dvec3 v{0.0};
  for (int i = 0; i < 3; ++i) {
    const std::string part = hsv ? HSV_NAMES[i] : RGB_NAMES[i];
    const auto x = real("the " + part + " of " + what);
    if (!x) return std::nullopt;
    v[i] = *x;
    if (hsv && i == 1 && (*x < 0.0 || *x > 1.0)) {
      error(*m_last, "the saturation of " + what + " must be from 0 to 1, found " + m_last->text);
      return std::nullopt;
    }
    if ((!hsv || i == 2) && *x < 0.0) {
      error(*m_last, "the " + part + " of " + what + " must be >= 0, found " + m_last->text);
      return std::nullopt;
    }
  }
  return hsv ? Colour::fromHsv(v.x, v.y, v.z) : Colour::fromRgb(v);
}

void StatementArgs::expectEnd(const std::string& after) {
  if (!done()) {
    error(m_line.tokens[m_pos], "unexpected " + describe(m_line.tokens[m_pos]) + " after " + after);
    m_pos = m_line.tokens.size();
  }
}

std::map<std::string, const Token*> StatementArgs::params(const std::vector<Param>& list,
                                                          const std::string& statement) {
  std::map<std::string, const Token*> seen;
  const auto find = [&](const std::string& key) -> const Param* {
    for (const Param& p : list) {
      if (p.key == key) return &p;
    }
    return nullptr;
  };
  const auto resync = [&] {
    while (!done()) {
      const Token& t = m_line.tokens[m_pos];
      if (t.kind == Token::Kind::Word && find(t.text) != nullptr) return;
      ++m_pos;
    }
  };
  while (!done()) {
    const Token& key = m_line.tokens[m_pos];
    const Param* p = key.kind == Token::Kind::Word ? find(key.text) : nullptr;
    if (p == nullptr) {
      std::string known;
      for (const Param& q : list) {
        if (!q.unused.empty()) continue;
        known += (known.empty() ? "" : ", ") + q.key;
      }
      if (key.kind == Token::Kind::Word) {
        error(key, "unknown parameter '" + key.text + "' for " + statement +
                       "; expected one of: " + known);
      } else {
        error(key, "expected a parameter name for " + statement + ", found " + describe(key) +
                       "; expected one of: " + known);
      }
      ++m_pos;
      resync();
      continue;
    }
    ++m_pos;
    m_last = &key;
    if (!p->unused.empty()) {
      error(key, "parameter '" + key.text + "' is unused " + p->unused);
      resync();
      continue;
    }
    const auto first = seen.find(key.text);
    if (first != seen.end() && !p->repeats) {
      error(key, "parameter '" + key.text + "' is given twice (first at column " +
                     std::to_string(first->second->column) + ")");
    } else if (first == seen.end()) {
      seen[key.text] = &key;
    }
    if (!p->read()) resync();
  }
  return seen;
}

}  // namespace surfsup
