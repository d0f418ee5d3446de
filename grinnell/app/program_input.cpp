#include "program_input.h"

#include <iostream>
#include <optional>
#include <streambuf>
#include <utility>

#include <grinnell/trace/trace_format.h>

#include "host_io.h"

namespace gmr27 {

namespace proto = grinnell::protocol;

namespace {

// The length of the UTF-8 sequence that starts with `lead`, or 0 when it cannot start one.
std::size_t utf8Length(unsigned char lead) {
  if (lead < 0x80) return 1;
  if (lead >= 0xC2 && lead <= 0xDF) return 2;
  if (lead >= 0xE0 && lead <= 0xEF) return 3;
  if (lead >= 0xF0 && lead <= 0xF4) return 4;
  return 0;
}

bool isText(std::string_view bytes) {
  for (std::size_t i = 0; i < bytes.size();) {
    const unsigned char c = static_cast<unsigned char>(bytes[i]);
    const std::size_t n = utf8Length(c);
    if (n == 0 || i + n > bytes.size()) return false;
    if (n == 1 && ((c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v') ||
                   c == 0x7F)) {
      return false;
    }
    for (std::size_t k = 1; k < n; ++k) {
      if ((static_cast<unsigned char>(bytes[i + k]) & 0xC0) != 0x80) return false;
    }
    i += n;
  }
  return true;
}

}  // namespace

std::string_view inputKindName(InputKind kind) {
  switch (kind) {
    case InputKind::Trace: return "a trace";
    case InputKind::Script: return "a word script";
    case InputKind::Raw: return "raw words";
  }
  return "?";
}

InputKind classifyInput(std::string_view bytes, bool forceRaw) {
  if (forceRaw) return InputKind::Raw;
  if (grinnell::trace::looksLikeTrace(bytes)) return InputKind::Trace;
  return isText(bytes) ? InputKind::Script : InputKind::Raw;
}

bool decodeRawWords(std::string_view bytes, const std::string& name,
                    std::vector<proto::Word>& words, std::string& error) {
  words.resize(bytes.size() / 2);
  for (std::size_t i = 0; i < words.size(); ++i) {
    words[i] = proto::Word(static_cast<unsigned char>(bytes[2 * i]) |
                           (static_cast<unsigned char>(bytes[2 * i + 1]) << 8));
  }
  if (bytes.size() % 2 == 0) return true;
  error = halfWordError(name, bytes.size());
  return false;
}

std::string halfWordError(const std::string& name, std::uint64_t bytes) {
  return name + ": the last byte (byte " + std::to_string(bytes - 1) + ", word offset " +
         std::to_string(bytes / 2) +
         ") is half a word: raw words take an even number of bytes, not " + std::to_string(bytes);
}

bool mayBeginText(std::string_view head) {
  // A text's every prefix that ends between two characters is text, and one of the last four
  // byte positions is such an end (a UTF-8 sequence is at most four bytes long).
  for (std::size_t cut = 0; cut < 4 && cut <= head.size(); ++cut) {
    if (isText(head.substr(0, head.size() - cut))) return true;
  }
  return false;
}

int loadProgram(const std::string& path, bool forceRaw, Program& out) {
  int code = EXIT_OK;
  const std::optional<std::string> bytes = readInput(path, code);
  if (!bytes) return code;
  return makeProgram(*bytes, path == "-" ? "<stdin>" : path, forceRaw, out);
}

int makeProgram(std::string_view bytes, const std::string& name, bool forceRaw, Program& out) {
  std::string error;
  out.name = name;
  out.kind = classifyInput(bytes, forceRaw);
  out.script = proto::Script{};
  out.script.file = out.name;
  if (out.kind == InputKind::Trace) {
    printError(out.name + " is a trace: replay it with gmr27 replay " + out.name);
    return EXIT_BAD_INPUT;
  }
  if (out.kind == InputKind::Raw) {
    if (!decodeRawWords(bytes, out.name, out.script.words, error)) {
      printError(error);
      return EXIT_BAD_INPUT;
    }
    return EXIT_OK;
  }
  std::vector<proto::ScriptDiagnostic> diagnostics;
  if (proto::assemble(bytes, out.name, out.script, diagnostics)) return EXIT_OK;
  for (const proto::ScriptDiagnostic& d : diagnostics) {
    if (d.pos.line > 0) {
      std::cerr << d.str() << "\n";
    } else {
      printError(d.message);
    }
  }
  std::cerr << out.name
            << ": note: read as a word script because it is text; --raw reads it as raw words\n";
  return EXIT_BAD_INPUT;
}

std::string notATrace(std::string_view bytes, const std::string& name) {
  const InputKind kind = classifyInput(bytes, false);
  if (kind == InputKind::Trace) return {};
  return name + " holds " + std::string(inputKindName(kind)) + ", not a trace: run " +
         (kind == InputKind::Raw ? "them" : "it") + " with gmr27 run " + name;
}

PrefixedBuf::PrefixedBuf(std::string head, std::istream& rest)
    : m_head(std::move(head)), m_rest(rest) {
  setg(m_head.data(), m_head.data(), m_head.data() + m_head.size());
}

PrefixedBuf::int_type PrefixedBuf::underflow() {
  if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
  m_rest.read(m_chunk, sizeof m_chunk);
  const std::streamsize n = m_rest.gcount();
  if (n <= 0) return traits_type::eof();
  setg(m_chunk, m_chunk, m_chunk + n);
  return traits_type::to_int_type(*gptr());
}

std::string readSome(std::istream& in, std::size_t n) {
  std::string bytes(n, '\0');
  in.read(bytes.data(), std::streamsize(n));
  bytes.resize(std::size_t(in.gcount()));
  return bytes;
}

}  // namespace gmr27
