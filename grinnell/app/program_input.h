#pragma once
// What a gmr27 command was given: a trace, a word script or raw words, told apart by their bytes
// (docs/gmr27.md, "Inputs"). Raw words are what `gmr27 asm` writes by default and what a DR11-B
// carried: 16-bit little-endian words with nothing around them.
#include <cstddef>
#include <cstdint>
#include <istream>
#include <streambuf>
#include <string>
#include <string_view>
#include <vector>

#include <grinnell/protocol/word.h>
#include <grinnell/protocol/word_script.h>

namespace gmr27 {

enum class InputKind { Trace, Script, Raw };

// "a trace", "a word script", "raw words"
std::string_view inputKindName(InputKind kind);

// With `forceRaw` (--raw) every file is raw words. Otherwise a file that begins with the trace
// magic (GMR27TRC) is a trace; text (UTF-8 with no control characters but white space) is a word
// script; anything else is raw words.
InputKind classifyInput(std::string_view bytes, bool forceRaw);

// Raw little-endian words. An odd length is an error at the last byte: `error` names its byte
// offset and `words` holds the whole words before it.
bool decodeRawWords(std::string_view bytes, const std::string& name,
                    std::vector<grinnell::protocol::Word>& words, std::string& error);

// The message for raw words of an odd number of bytes `bytes`.
std::string halfWordError(const std::string& name, std::uint64_t bytes);

// False only when no input that begins with `head` is text (a script): raw words can then be
// listed as they arrive.
bool mayBeginText(std::string_view head);

// Yields `head` and then the rest of `rest`: the bytes read to tell an input's kind are read
// again by the trace reader, without holding anything more.
class PrefixedBuf : public std::streambuf {
 public:
  PrefixedBuf(std::string head, std::istream& rest);

 protected:
  int_type underflow() override;

 private:
  std::string m_head;
  std::istream& m_rest;
  char m_chunk[65536];
};

// Up to `n` bytes of `in`.
std::string readSome(std::istream& in, std::size_t n);

// A script or raw words, ready to execute or send. Raw words become a script with no directives
// (so no .expect, .read or .box), named after the input.
struct Program {
  std::string name;  // the path, or "<stdin>"
  InputKind kind = InputKind::Script;
  grinnell::protocol::Script script;
};

// Reads `path` ("-" for standard input) as a script or raw words. Returns EXIT_OK, or the exit
// code after printing what went wrong: 1 when the file cannot be read; 2 for a trace (with what
// to run instead), a script with errors (every one, with a hint when --raw may be meant) or an
// odd number of bytes.
int loadProgram(const std::string& path, bool forceRaw, Program& out);
// The same for bytes already read. With an odd number of bytes the whole words before the last
// byte are in `out` all the same.
int makeProgram(std::string_view bytes, const std::string& name, bool forceRaw, Program& out);

// The message for a command that takes a trace and was given something else ("<name> holds raw
// words, not a trace: run them with gmr27 run <name>"), or empty when `bytes` is a trace.
std::string notATrace(std::string_view bytes, const std::string& name);

}  // namespace gmr27
