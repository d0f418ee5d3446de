#include "lexer.h"

#include <cstdio>
#include <utility>

#include "surfsup/reader.h"

namespace surfsup {

namespace {

// The length of the valid UTF-8 sequence at text[i], or 0 when it is not valid (overlong
// forms, surrogates and code points above U+10FFFF are refused).
std::size_t utf8Length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  std::size_t n = 0;
  unsigned lo = 0x80, hi = 0xBF;
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + n > text.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  }
  return n;
}

// Finds the first byte that is not text, reporting it; true when the whole file is text.
bool checkText(const std::string& fileName, std::string_view text, Diagnostics& diagnostics) {
  int line = 1;
  int column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    std::size_t length = 1;
    bool ok = true;
    if (c == '\n') {
      ++line;
      column = 1;
      ++i;
      continue;
    }
    if (c == '\r') {
      ok = i + 1 < text.size() && text[i + 1] == '\n';  // only as part of CR LF
    } else if (c < 0x20) {
      ok = c == '\t';
    } else if (c == 0x7F) {
      ok = false;
    } else if (c >= 0x80) {
      length = utf8Length(text, i);
      ok = length > 0;
    }
    if (!ok) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", c);
      diagnostics.error({fileName, line, column},
                        std::string("file is not text: byte ") + hex +
                            (c >= 0x80 ? " is not valid UTF-8" : " is a control character") +
                            " (binary data?); nothing in this file was read");
      return false;
    }
    i += length;
    column += int(length);
  }
  return true;
}

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r'; }

class LineLexer {
 public:
  LineLexer(const std::string& fileName, std::string_view text, Line& line,
            Diagnostics& diagnostics)
      : m_file(fileName), m_text(text), m_line(line), m_diagnostics(diagnostics) {}

  void run() {
    while (true) {
      while (m_pos < m_text.size() && isSpace(m_text[m_pos])) ++m_pos;
      if (m_pos >= m_text.size()) return;
      const char c = m_text[m_pos];
      if (c == '#') {
        std::size_t end = m_text.size();
        while (end > m_pos && isSpace(m_text[end - 1])) --end;
        m_line.comment = std::string(m_text.substr(m_pos, end - m_pos));
        m_line.commentColumn = int(m_pos) + 1;
        return;
      }
      if (c == '"') {
        if (!string()) return;
      } else {
        word();
      }
    }
  }

 private:
  void error(std::size_t pos, std::string message) {
    m_diagnostics.error({m_file, m_line.number, int(pos) + 1}, std::move(message));
    m_line.bad = true;
  }

  bool string() {
    const std::size_t start = m_pos;
    std::string value;
    ++m_pos;
    while (true) {
      if (m_pos >= m_text.size()) {
        error(start, "unterminated string: expected a closing '\"' on the same line");
        return false;
      }
      const char c = m_text[m_pos];
      if (c == '"') break;
      if (c == '\\') {
        const char e = m_pos + 1 < m_text.size() ? m_text[m_pos + 1] : '\0';
        if (e == '"' || e == '\\') {
          value += e;
          m_pos += 2;
          continue;
        }
        error(m_pos, "unknown escape in string: only \\\" and \\\\ are allowed");
        m_pos += e == '\0' ? 1 : 2;
        continue;
      }
      value += c;
      ++m_pos;
    }
    ++m_pos;
    m_line.tokens.push_back({Token::Kind::String, std::string(m_text.substr(start, m_pos - start)),
                             value, int(start) + 1});
    if (m_pos < m_text.size() && !isSpace(m_text[m_pos]) && m_text[m_pos] != '#') {
      error(m_pos, "expected a space after the closing '\"' of a string");
    }
    return true;
  }

  void word() {
    const std::size_t start = m_pos;
    while (m_pos < m_text.size() && !isSpace(m_text[m_pos]) && m_text[m_pos] != '"' &&
           m_text[m_pos] != '#') {
      ++m_pos;
    }
    std::string text(m_text.substr(start, m_pos - start));
    const char c = text.front();
    const bool number = (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.';
    m_line.tokens.push_back(
        {number ? Token::Kind::Number : Token::Kind::Word, text, text, int(start) + 1});
    if (m_pos < m_text.size() && m_text[m_pos] == '"') {
      error(m_pos, "expected a space before the opening '\"' of a string");
    }
  }

  const std::string& m_file;
  std::string_view m_text;
  Line& m_line;
  Diagnostics& m_diagnostics;
  std::size_t m_pos = 0;
};

}  // namespace

LexedFile lex(const std::string& fileName, std::string_view text, Diagnostics& diagnostics) {
  LexedFile out;
  out.name = fileName;
  if (text.size() > MAX_FILE_BYTES) {
    diagnostics.error({fileName, 1, 1}, "file is larger than the limit of " +
                                            std::to_string(MAX_FILE_BYTES) +
                                            " bytes; nothing in it was read");
    out.text = false;
    return out;
  }
  if (!checkText(fileName, text, diagnostics)) {
    out.text = false;
    return out;
  }
  std::size_t start = 0;
  int number = 1;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    const bool last = end == std::string_view::npos;
    if (last) end = text.size();
    if (last && start == end && number > 1) break;  // the text after the final newline
    Line line;
    line.number = number++;
    LineLexer(fileName, text.substr(start, end - start), line, diagnostics).run();
    out.lines.push_back(std::move(line));
    if (last) break;
    start = end + 1;
  }
  return out;
}

}  // namespace surfsup
