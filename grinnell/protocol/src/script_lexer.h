#pragma once
// The word-script lexer and the names a script may use in operands (word_script.cpp's helpers).
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <grinnell/protocol/opcode.h>

namespace grinnell::protocol::script {

enum class TokKind { Name, Number, Pipe, Plus };

struct Tok {
  TokKind kind;
  std::string_view text;
  int column;
};

struct LexError {
  int column;
  std::string message;
};

// Splits one line, up to its ';' comment, into tokens (spaces and commas separate them); or the
// first error.
std::optional<LexError> lexLine(std::string_view line, std::vector<Tok>& toks);

struct Symbol {
  std::string_view name;
  unsigned value;
};

// The names the operand of `op` may use instead of numbers.
std::span<const Symbol> symbolsOf(Opcode op);

bool equalsIgnoringCase(std::string_view a, std::string_view b);

}  // namespace grinnell::protocol::script
