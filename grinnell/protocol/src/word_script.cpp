// The word-script assembler: text lines to command words (docs/gmr27.md, "Word scripts").
//
// Sources: docs/reference/gmr27-sources.md, "Word format", "Write mode" and "Update mode" for the
// mnemonics, the symbol names (UMD grdefs.c, Utah fb.h) and the bit layouts.
#include <grinnell/protocol/word_script.h>

#include <optional>
#include <span>
#include <utility>

#include <grinnell/protocol/disassembler.h>
#include <grinnell/protocol/instruction.h>
#include <grinnell/protocol/number.h>
#include <grinnell/protocol/opcode.h>

#include "script_lexer.h"

namespace grinnell::protocol {
namespace {

using script::equalsIgnoringCase;
using script::Symbol;
using script::symbolsOf;
using script::Tok;
using script::TokKind;

// ".name", built by appending (GCC 12 warns falsely about `"." + std::string` at -O3).
std::string dotted(std::string_view name) {
  std::string s(1, '.');
  s.append(name);
  return s;
}

// The work of one assemble() call: the output, the diagnostics and the .repeat stack.
class Assembler {
 public:
  Assembler(std::string_view file, Script& out, std::vector<ScriptDiagnostic>& errors,
            const AssembleOptions& options)
      : m_file(file), m_out(out), m_errors(errors), m_options(options) {}

  void run(std::string_view text);

 private:
  struct Repeat {
    std::size_t wordStart;
    std::size_t directiveStart;
    long long count;
    SourcePos pos;
  };

  void line(std::string_view text);
  void command(Opcode op, const std::vector<Tok>& toks);
  void directive(const std::vector<Tok>& toks);
  // The directive's helpers; toks[0] is the directive itself. A number from lo to hi at toks[k]:
  std::optional<long long> directiveNumber(const std::vector<Tok>& toks, std::size_t k,
                                           long long lo, long long hi, std::string_view what);
  bool noMoreAfter(const std::vector<Tok>& toks, std::size_t k);        // nothing from toks[k] on
  bool beforeWords(const Tok& head);                                    // no command word yet
  void keepDirective(const std::vector<Tok>& toks, std::size_t count);  // into the script
  void endRepeat(const Tok& at);
  void emit(Word w, int column);
  void error(int column, std::string message);

  // Parses term ('|' term)* from toks[i...]; advances i. Negative numbers stand alone.
  std::optional<long long> expression(const std::vector<Tok>& toks, std::size_t& i,
                                      std::span<const Symbol> symbols, std::string_view what);
  // One term of an expression: a number, or one of `symbols` by name (any case).
  std::optional<long long> term(const Tok& t, std::span<const Symbol> symbols,
                                std::string_view what);
  // The operand (or LPR's two) from toks[i...] into `in`; advances i. False on an error.
  bool operands(Opcode op, const std::vector<Tok>& toks, std::size_t& i, Instruction& in);
  // Checks that v fits an unsigned field of `bits` bits (negative values down to -(2^bits - 1)
  // are taken as two's complement) and returns it cut to the field.
  std::optional<unsigned> fit(long long v, int bits, const Tok& at, std::string_view what);

  std::string m_file;
  Script& m_out;
  std::vector<ScriptDiagnostic>& m_errors;
  const AssembleOptions& m_options;
  std::vector<Repeat> m_repeats;
  int m_line = 0;
  bool m_overflow = false;
  std::size_t m_errorCount = 0;
};

void Assembler::error(int column, std::string message) {
  ++m_errorCount;
  constexpr std::size_t MAX_REPORTED = 100;
  if (m_errorCount <= MAX_REPORTED) {
    m_errors.push_back({m_file, {m_line, column}, std::move(message)});
  } else if (m_errorCount == MAX_REPORTED + 1) {
    m_errors.push_back({m_file, {m_line, column}, "too many errors; stopping here"});
  }
}

void Assembler::run(std::string_view text) {
  std::size_t start = 0;
  while (start <= text.size() && !m_overflow) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    ++m_line;
    std::string_view ln = text.substr(start, end - start);
    if (!ln.empty() && ln.back() == '\r') ln.remove_suffix(1);
    line(ln);
    if (m_errorCount > 100) break;
    start = end + 1;
  }
  for (const Repeat& r : m_repeats) {
    m_line = r.pos.line;
    error(r.pos.column, ".repeat without a matching .end");
  }
}

void Assembler::line(std::string_view text) {
  std::vector<Tok> toks;
  if (const std::optional<script::LexError> e = script::lexLine(text, toks)) {
    error(e->column, e->message);
    return;
  }
  if (toks.empty()) return;
  const Tok& head = toks.front();
  if (head.kind != TokKind::Name) {
    error(head.column,
          "expected a mnemonic or a directive, found '" + std::string(head.text) + "'");
    return;
  }
  if (head.text.front() == '.') {
    directive(toks);
    return;
  }
  const std::optional<Opcode> op = opcodeNamed(head.text);
  if (!op) {
    error(head.column, "unknown mnemonic '" + std::string(head.text) + "'");
    return;
  }
  command(*op, toks);
}

std::optional<long long> Assembler::expression(const std::vector<Tok>& toks, std::size_t& i,
                                               std::span<const Symbol> symbols,
                                               std::string_view what) {
  long long value = 0;
  bool negative = false;
  int terms = 0;
  while (true) {
    if (i >= toks.size() || toks[i].kind == TokKind::Pipe || toks[i].kind == TokKind::Plus) {
      const int column = i < toks.size() ? toks[i].column : (toks.empty() ? 1 : toks.back().column);
      error(column, "expected " + std::string(what) + (terms ? " after '|'" : ""));
      return std::nullopt;
    }
    const Tok& t = toks[i];
    const std::optional<long long> v = term(t, symbols, what);
    if (!v) return std::nullopt;
    if (*v < 0) {
      if (terms > 0) {
        error(t.column, "a negative number cannot be combined with '|'");
        return std::nullopt;
      }
      negative = true;
      value = *v;
    } else {
      value |= *v;
    }
    ++terms;
    ++i;
    if (i < toks.size() && toks[i].kind == TokKind::Pipe) {
      if (negative) {
        error(toks[i].column, "a negative number cannot be combined with '|'");
        return std::nullopt;
      }
      ++i;
      continue;
    }
    return value;
  }
}

std::optional<long long> Assembler::term(const Tok& t, std::span<const Symbol> symbols,
                                         std::string_view what) {
  if (t.kind == TokKind::Number) {
    const std::optional<long long> v = parseNumber(t.text);
    if (!v) {
      error(t.column, "'" + std::string(t.text) +
                          "' is not a number (octal 0777, decimal 511, hex 0x1FF, 'A')");
    }
    return v;
  }
  for (const Symbol& s : symbols) {
    if (equalsIgnoringCase(s.name, t.text)) return s.value;
  }
  std::string message = "unknown name '" + std::string(t.text) + "' in " + std::string(what);
  if (!symbols.empty()) {
    message += " (expected a number or one of";
    for (const Symbol& s : symbols) message += " " + std::string(s.name);
    message += ")";
  }
  error(t.column, message);
  return std::nullopt;
}

std::optional<unsigned> Assembler::fit(long long v, int bits, const Tok& at,
                                       std::string_view what) {
  const long long limit = 1LL << bits;
  if (v >= limit || v <= -limit) {
    error(at.column, std::string(what) + " " + std::string(at.text) + " does not fit in " +
                         std::to_string(bits) + " bits (0 to " + octal(unsigned(limit - 1)) +
                         ", or down to -" + std::to_string(limit - 1) + ")");
    return std::nullopt;
  }
  return unsigned(v & (limit - 1));
}

void Assembler::emit(Word w, int column) {
  if (m_overflow) return;
  if (m_out.words.size() >= m_options.maxWords) {
    error(column,
          "the script expands to more than " + std::to_string(m_options.maxWords) + " words");
    m_overflow = true;
    return;
  }
  m_out.words.push_back(w);
  m_out.wordPos.push_back({m_line, column});
}

bool Assembler::operands(Opcode op, const std::vector<Tok>& toks, std::size_t& i, Instruction& in) {
  const OpcodeLayout& l = layout(op);
  const std::string name(l.mnemonic);
  auto at = [&](std::size_t k) -> const Tok& {
    return toks[k < toks.size() ? k : toks.size() - 1];
  };
  const std::size_t first = i;
  const std::optional<long long> v = expression(toks, i, symbolsOf(op), "the operand of " + name);
  if (!v) return false;
  if (op == Opcode::LPR && i < toks.size() && toks[i].kind != TokKind::Plus) {
    // Two operands: the register number and its 9-bit data.
    const std::size_t second = i;
    const std::optional<long long> data = expression(toks, i, {}, "the data of LPR");
    if (!data) return false;
    const std::optional<unsigned> reg = fit(*v, 3, at(first), "LPR register");
    const std::optional<unsigned> d = fit(*data, 9, at(second), "LPR data");
    if (!reg || !d) return false;
    in.reg = *reg;
    in.operand = *d;
  } else if (op == Opcode::LPR) {
    const std::optional<unsigned> all = fit(*v, 12, at(first), "LPR operand");
    if (!all) return false;
    in.reg = *all >> 9;
    in.operand = *all & 0777;
  } else {
    int bits = 0;
    for (unsigned m = l.operandMask; m != 0; m >>= 1) bits += int(m & 1u);
    const std::optional<unsigned> f = fit(*v, bits, at(first), name + " operand");
    if (!f) return false;
    in.operand = *f;
  }
  return true;
}

void Assembler::command(Opcode op, const std::vector<Tok>& toks) {
  const OpcodeLayout& l = layout(op);
  const std::string name(l.mnemonic);
  Instruction in;
  in.opcode = op;
  std::size_t i = 1;
  auto at = [&](std::size_t k) -> const Tok& {
    return toks[k < toks.size() ? k : toks.size() - 1];
  };

  if (isRegisterLoad(op) && i < toks.size() && toks[i].kind == TokKind::Name &&
      equalsIgnoringCase(toks[i].text, "W")) {
    in.w = true;
    ++i;
  }
  const bool hasOperand = l.operandMask != 0 || l.regMask != 0;
  if (hasOperand && (i >= toks.size() || toks[i].kind == TokKind::Plus)) {
    error(toks[0].column, name + " needs an operand");
    return;
  }
  if (hasOperand && !operands(op, toks, i, in)) return;
  if (i < toks.size() && toks[i].kind == TokKind::Plus) {
    const std::size_t plus = i++;
    const std::optional<long long> v = expression(toks, i, {}, "don't-care bits after '+'");
    if (!v) return;
    if (*v < 0 || (*v & ~(long long)l.dontCareMask) != 0) {
      error(at(plus + 1).column, l.dontCareMask == 0
                                     ? name + " has no don't-care bits"
                                     : "bits " + octal(unsigned(*v & 0177777)) +
                                           " are not don't-care bits of " + name + " (they are " +
                                           octal(l.dontCareMask) + ")");
      return;
    }
    in.dontCare = Word(*v);
  }
  if (i < toks.size()) {
    error(toks[i].column,
          hasOperand ? "unexpected '" + std::string(toks[i].text) + "' after the operand of " + name
                     : name + " takes no operand");
    return;
  }
  emit(encodeInstruction(in), toks[0].column);
}

std::optional<long long> Assembler::directiveNumber(const std::vector<Tok>& toks, std::size_t k,
                                                    long long lo, long long hi,
                                                    std::string_view what) {
  const Tok& head = toks.front();
  const std::string_view name = head.text.substr(1);
  if (k >= toks.size() || toks[k].kind != TokKind::Number) {
    error(k < toks.size() ? toks[k].column : head.column,
          dotted(name) + " needs " + std::string(what));
    return std::nullopt;
  }
  const std::optional<long long> v = parseNumber(toks[k].text);
  if (!v || *v < lo || *v > hi) {
    error(toks[k].column, dotted(name) + " needs " + std::string(what) + " from " +
                              std::to_string(lo) + " to " + std::to_string(hi));
    return std::nullopt;
  }
  return v;
}

bool Assembler::noMoreAfter(const std::vector<Tok>& toks, std::size_t k) {
  if (k < toks.size()) {
    error(toks[k].column, "unexpected '" + std::string(toks[k].text) + "' after ." +
                              std::string(toks.front().text.substr(1)));
    return false;
  }
  return true;
}

bool Assembler::beforeWords(const Tok& head) {
  if (!m_out.words.empty() || !m_repeats.empty()) {
    error(head.column, dotted(head.text.substr(1)) + " must come before the first command word");
    return false;
  }
  return true;
}

void Assembler::keepDirective(const std::vector<Tok>& toks, std::size_t count) {
  const Tok& head = toks.front();
  if (m_out.directives.size() >= m_options.maxDirectives) {
    error(head.column, "the script expands to more than " +
                           std::to_string(m_options.maxDirectives) + " directives");
    m_overflow = true;
    return;
  }
  Directive d;
  d.name = std::string(head.text.substr(1));
  for (std::size_t k = 1; k < toks.size(); ++k)
    d.args.push_back({std::string(toks[k].text), toks[k].column});
  d.pos = {m_line, head.column};
  d.wordOffset = m_out.words.size();
  d.count = count;
  m_out.directives.push_back(std::move(d));
}

void Assembler::directive(const std::vector<Tok>& toks) {
  const Tok& head = toks.front();
  const std::string_view name = head.text.substr(1);
  const auto number = [&](std::size_t k, long long lo, long long hi, std::string_view what) {
    return directiveNumber(toks, k, lo, hi, what);
  };
  const auto noMore = [&](std::size_t k) { return noMoreAfter(toks, k); };
  const auto keep = [&](std::size_t count) { keepDirective(toks, count); };
  if (name == "word") {
    std::size_t i = 1;
    const std::optional<long long> v = expression(toks, i, {}, "the value of .word");
    if (!v || !noMore(i)) return;
    const std::optional<unsigned> w = fit(*v, 16, toks[1], ".word value");
    if (w) emit(Word(*w), head.column);
  } else if (name == "repeat") {
    const std::optional<long long> n = number(1, 0, 1000000, "a repeat count");
    if (!n || !noMore(2)) return;
    constexpr std::size_t MAX_DEPTH = 8;
    if (m_repeats.size() >= MAX_DEPTH) {
      error(head.column, ".repeat is nested more than 8 deep");
      return;
    }
    m_repeats.push_back({m_out.words.size(), m_out.directives.size(), *n, {m_line, head.column}});
  } else if (name == "end") {
    if (noMore(1)) endRepeat(head);
  } else if (name == "read") {
    const std::optional<long long> n = number(1, 1, 65536, "a word count");
    if (n && noMore(2)) keep(std::size_t(*n));
  } else if (name == "box") {
    // A box mark: index, x, y, w, h in image coordinates. Not a word; traces record it.
    for (std::size_t k = 1; k <= 5; ++k) {
      if (!number(k, -2147483647LL, 2147483647LL, "five numbers (index x y w h)")) return;
    }
    if (noMore(6)) keep(0);
  } else if (name == "config") {
    if (toks.size() != 2 || toks[1].kind != TokKind::Name) {
      error(head.column, ".config needs one configuration name (default or maryland)");
      return;
    }
    if (beforeWords(head)) keep(0);
  } else if (name == "set") {
    if (toks.size() != 3 || toks[1].kind != TokKind::Name) {
      error(head.column, ".set needs an option name and a value, like '.set lsm-masks-wid off'");
      return;
    }
    if (beforeWords(head)) keep(0);
  } else if (name == "strict") {
    if (noMore(1) && beforeWords(head)) keep(0);
  } else if (name == "expect") {
    if (toks.size() < 2) {
      error(head.column, ".expect needs what to check, like '.expect Ea 0123'");
      return;
    }
    keep(0);
  } else {
    error(head.column,
          "unknown directive '" + std::string(head.text) +
              "' (expected .word, .repeat, .end, .read, .box, .config, .set, .strict or .expect)");
  }
}

void Assembler::endRepeat(const Tok& at) {
  if (m_repeats.empty()) {
    error(at.column, ".end without a .repeat");
    return;
  }
  const Repeat r = m_repeats.back();
  m_repeats.pop_back();
  std::vector<Word>& words = m_out.words;
  std::vector<SourcePos>& pos = m_out.wordPos;
  std::vector<Directive>& dirs = m_out.directives;
  const std::size_t segWords = words.size() - r.wordStart;
  const std::size_t segDirs = dirs.size() - r.directiveStart;
  if (r.count == 0) {
    words.resize(r.wordStart);
    pos.resize(r.wordStart);
    dirs.resize(r.directiveStart);
    return;
  }
  const std::size_t extra = std::size_t(r.count - 1);
  if (segWords != 0 && extra > (m_options.maxWords - words.size()) / segWords) {
    error(at.column,
          "the script expands to more than " + std::to_string(m_options.maxWords) + " words");
    m_overflow = true;
    return;
  }
  if (segDirs != 0 && extra > (m_options.maxDirectives - dirs.size()) / segDirs) {
    error(at.column, "the script expands to more than " + std::to_string(m_options.maxDirectives) +
                         " directives");
    m_overflow = true;
    return;
  }
  words.reserve(words.size() + segWords * extra);
  pos.reserve(pos.size() + segWords * extra);
  for (std::size_t k = 0; k < extra; ++k) {
    const std::size_t shift = segWords * (k + 1);
    for (std::size_t d = 0; d < segDirs; ++d) {
      Directive copy = dirs[r.directiveStart + d];
      copy.wordOffset += shift;
      dirs.push_back(std::move(copy));
    }
    words.insert(words.end(), words.begin() + std::ptrdiff_t(r.wordStart),
                 words.begin() + std::ptrdiff_t(r.wordStart + segWords));
    pos.insert(pos.end(), pos.begin() + std::ptrdiff_t(r.wordStart),
               pos.begin() + std::ptrdiff_t(r.wordStart + segWords));
  }
}

}  // namespace

std::string ScriptDiagnostic::str() const {
  return file + ":" + std::to_string(pos.line) + ":" + std::to_string(pos.column) +
         ": error: " + message;
}

bool assemble(std::string_view text, std::string_view file, Script& out,
              std::vector<ScriptDiagnostic>& errors, const AssembleOptions& options) {
  out = Script{};
  out.file = std::string(file);
  const std::size_t before = errors.size();
  Assembler(file, out, errors, options).run(text);
  if (errors.size() != before) {
    out.words.clear();
    out.wordPos.clear();
    out.directives.clear();
    return false;
  }
  return true;
}

bool assembleLine(std::string_view line, Word& out, std::string& error) {
  Script script;
  std::vector<ScriptDiagnostic> errors;
  if (line.find('\n') != std::string_view::npos) {
    error = "one line expected";
    return false;
  }
  if (!assemble(line, "", script, errors)) {
    error = errors.front().message;
    return false;
  }
  if (script.words.size() != 1 || !script.directives.empty()) {
    error = "the line is not one command word";
    return false;
  }
  out = script.words.front();
  return true;
}

}  // namespace grinnell::protocol
