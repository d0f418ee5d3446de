#pragma once
// The word-script format: a text form of a word stream that `gmr27 run` executes and the
// disassembler writes (docs/gmr27.md, "Word scripts"). One command per line, the mnemonic and its
// operands ("LEA 0123", "LLB W -1", "LWM Z|V", "LPR 4 017"), comments from ';' to the end of the
// line, and directives that start with '.':
//
//   .word EXPR          one raw word
//   .repeat N ... .end  the lines between, N times (nesting allowed)
//   .read N             the host reads N readback words here (after an RPD)
//   .box I X Y W H      a box mark (not a word; a trace made from the script records it)
//   .config NAME        the device configuration the script is written for
//   .set OPTION VALUE   one configuration switch (docs/conformance.md lists them)
//   .strict             the first error event fails the run (notes do not)
//   .expect ...         a statement about the device state at this point (device/script_runner.h)
//
// The assembler reports every error it finds, each as "file:line:col: error: message", and gives
// back no words when there is one.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <grinnell/protocol/word.h>

namespace grinnell::protocol {

struct SourcePos {
  int line = 0;    // 1-based
  int column = 0;  // 1-based byte column
};

struct ScriptToken {
  std::string text;
  int column = 0;
};

// A directive other than .word, .repeat and .end, in script order.
struct Directive {
  std::string name;               // "read", "box", "config", "set", "strict", "expect"
  std::vector<ScriptToken> args;  // the tokens after the name (operators '|' are tokens too)
  SourcePos pos;
  std::size_t wordOffset = 0;  // number of script words before it
  std::size_t count = 0;       // .read: the number of words to read
};

struct ScriptDiagnostic {
  std::string file;
  SourcePos pos;
  std::string message;
  std::string str() const;  // "file:line:col: error: message"
};

struct Script {
  std::string file;
  std::vector<Word> words;
  std::vector<SourcePos> wordPos;  // where each word was written (one per word)
  std::vector<Directive> directives;
};

struct AssembleOptions {
  // A script may not expand (through .repeat) to more words or directives than this.
  std::size_t maxWords = std::size_t(1) << 22;
  std::size_t maxDirectives = std::size_t(1) << 20;
};

// Assembles `text`, naming it `file` in diagnostics. Returns true when there was no error; on an
// error `out` holds no words and `errors` says what and where.
bool assemble(std::string_view text, std::string_view file, Script& out,
              std::vector<ScriptDiagnostic>& errors, const AssembleOptions& options = {});

// One line of script text (a command or a .word, no directives) as a word: the disassembler's
// inverse. Sets `error` to the message (without a location) and returns false on failure.
bool assembleLine(std::string_view line, Word& out, std::string& error);

}  // namespace grinnell::protocol
