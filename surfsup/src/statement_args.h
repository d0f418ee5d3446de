#pragma once
// Reading the words of one statement: positional arguments first, then keyword-value
// parameters in any order, each given at most once unless it may repeat. Every problem is an
// error at the token that caused it; after a bad value the reader skips to the next known
// keyword so that one slip gives one error, and independent slips on one line are all reported.
#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "lexer.h"
#include "surfsup/colour.h"
#include "surfsup/diagnostics.h"

namespace surfsup {

class StatementArgs {
 public:
  StatementArgs(const std::string& file, const Line& line, Diagnostics& diagnostics,
                std::size_t first = 1);

  SourceLocation at(const Token& t) const { return {m_file, m_line.number, t.column}; }
  SourceLocation start() const { return at(m_line.tokens.front()); }
  void error(const Token& t, std::string message);
  void error(const SourceLocation& where, std::string message);
  bool failed() const { return m_failed; }
  Diagnostics& diagnostics() { return m_diagnostics; }

  bool done() const { return m_pos >= m_line.tokens.size(); }
  const Token* peek(std::size_t ahead = 0) const;
  const Token* last() const { return m_last; }
  std::size_t position() const { return m_pos; }

  // Positional readers. Each reports its own error ("expected a number for 'ka'") and returns
  // nothing; `what` names the value in the messages.
  std::optional<std::string> name(const std::string& what);
  std::optional<std::string> word(const std::string& what);
  std::optional<std::string> string(const std::string& what);
  std::optional<double> real(const std::string& what);
  std::optional<long long> integer(const std::string& what);
  std::optional<glm::dvec3> vec3(const std::string& what);
  std::optional<bool> onOff(const std::string& what);
  // "hsv H S V" or "rgb R G B", with H finite, S in [0, 1], V >= 0, R G B >= 0.
  std::optional<Colour> colour(const std::string& what);
  // The reals `min` <= x (or < x when `exclusive`) as a range check on the value just read.
  bool atLeast(double value, double min, bool exclusive, const std::string& what);

  // Reports every token left over: "unexpected 'x' after the object's size".
  void expectEnd(const std::string& after);

  // A keyword-value parameter. `read` consumes its value and returns false on a bad value.
  // When `unused` is set the keyword is known but means nothing here, and giving it is an error
  // with that explanation ("parameter 'seed' is unused with 'sampling lattice'").
  struct Param {
    std::string key;
    std::function<bool()> read;
    bool repeats = false;
    std::string unused;
  };
  // Reads parameters up to the end of the line; `statement` names the statement in messages.
  // Returns each given keyword's first token, for checks across parameters.
  std::map<std::string, const Token*> params(const std::vector<Param>& params,
                                             const std::string& statement);

 private:
  const Token* next(const std::string& what, const char* expected);

  const std::string& m_file;
  const Line& m_line;
  Diagnostics& m_diagnostics;
  std::size_t m_pos;
  const Token* m_last = nullptr;
  bool m_failed = false;
};

// Whether a word is a valid name: a letter or '_', then letters, digits, '_', '-' or '.'.
bool validName(const std::string& text);

}  // namespace surfsup
