// gmr27 disasm: list raw words, a trace or a script's words as word-script text, one mnemonic
// per word (byte-unpacker data as data).
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <grinnell/device/config.h>
#include <grinnell/protocol/disassembler.h>
#include <fileio/input_file.h>
#include <grinnell/trace/trace_format.h>
#include <grinnell/trace/trace_reader.h>

#include "commands.h"
#include "host_io.h"
#include "program_input.h"
#include "unpacker_data.h"

namespace gmr27 {

namespace dev = grinnell::device;
namespace proto = grinnell::protocol;
namespace trc = grinnell::trace;

namespace {

// How much is read at a time, and to tell a trace, a script and raw words apart.
constexpr std::size_t PROBE_BYTES = 65536;

// Prints each word as it arrives; marks become comments and reads .read directives, so the
// listing is itself a word script that runs the same words.
// Byte-unpacker data is listed as data (.word with its bytes as a comment), not as commands.
class Lister : public proto::WordSink {
 public:
  Lister(std::ostream& out, bool offsets, const dev::Config& config)
      : m_out(out), m_offsets(offsets), m_unpacker(config) {}
  using proto::WordSink::write;
  void write(std::span<const proto::Word> words) override {
    for (proto::Word w : words) {
      std::string data;
      const bool isData = m_unpacker.next(w, data);
      std::string line = isData ? ".word " + proto::octal(w) : proto::disassemble(w);
      std::string comment = m_offsets ? std::to_string(m_offset) + ": " + proto::octal(w) : "";
      if (isData) comment += (comment.empty() ? "" : ", ") + data;
      if (!comment.empty()) {
        line.resize(std::max<std::size_t>(line.size() + 1, 24), ' ');
        line += "; " + comment;
      }
      m_out << line << "\n";
      ++m_offset;
    }
  }
  void mark(const proto::BoxMark& b) override {
    m_out << "; box " << b.index << ": x " << b.x << " y " << b.y << " w " << b.w << " h " << b.h
          << "\n";
  }
  std::size_t read(std::span<proto::Word> out) override {
    m_out << ".read " << out.size() << "\n";
    return 0;
  }

 private:
  std::ostream& m_out;
  bool m_offsets;
  UnpackerData m_unpacker;
  std::uint64_t m_offset = 0;
};

// Raw words, or a script's words with its marks and reads, on the default configuration's
// card map (a trace names its own). With an odd number of bytes the whole words are listed
// before the error.
int listProgram(const std::string& bytes, const std::string& name, const DisasmOptions& o) {
  Program program;
  const int code = makeProgram(bytes, name, o.raw, program);
  if (code != EXIT_OK && program.kind != InputKind::Raw) return code;
  Lister lister(std::cout, o.offsets, dev::Config::standard());
  feedScript(program.script, lister);
  std::cout.flush();
  return code;
}

// A trace as it arrives: its header as directives, then each block's words.
int listTrace(std::istream& in, const std::string& name, const DisasmOptions& o) {
  std::string error;
  const trc::TraceReadResult head = trc::readTraceHeader(in);
  if (!head.headerOk) {
    printError(name + ": " + head.error);
    return EXIT_BAD_INPUT;
  }
  std::cout << "; GMR-27 trace, format version " << head.header.version << ", image "
            << head.header.width << "x" << head.header.height << "\n";
  // The configuration as directives, so that `gmr27 run` of the listing uses it too.
  const std::optional<dev::Config> config = dev::Config::parse(head.header.config, error);
  if (config) {
    std::cout << ".config " << config->name << "\n";
    const std::optional<dev::Config> preset = dev::Config::parse(config->name, error);
    for (const dev::Config::OptionInfo& opt : dev::Config::options()) {
      if (config->get(opt.name) != preset->get(opt.name)) {
        std::cout << ".set " << opt.name << " " << *config->get(opt.name) << "\n";
      }
    }
  } else {
    std::cout << "; configuration '" << head.header.config << "' is not known here\n";
  }
  Lister lister(std::cout, o.offsets, config ? *config : dev::Config::standard());
  const trc::TraceReadResult body = trc::readTraceBody(in, head, lister);
  std::cout.flush();
  if (!body.ok) {
    printError(name + ": " + body.error);
    return EXIT_BAD_INPUT;
  }
  return EXIT_OK;
}

// Raw words as they arrive, `head` first: nothing is held but one chunk. An odd number of bytes
// is the error decodeRawWords gives, after the whole words.
int listRawStream(std::string head, std::istream& in, const std::string& name,
                  const DisasmOptions& o) {
  Lister lister(std::cout, o.offsets, dev::Config::standard());
  std::string pending = std::move(head);
  std::uint64_t total = 0;
  std::vector<proto::Word> words;
  for (;;) {
    total += pending.size();
    words.resize(pending.size() / 2);
    for (std::size_t i = 0; i < words.size(); ++i) {
      words[i] = proto::Word(static_cast<unsigned char>(pending[2 * i]) |
                             (static_cast<unsigned char>(pending[2 * i + 1]) << 8));
    }
    lister.write(words);
    const bool odd = pending.size() % 2 != 0;
    std::string next = readSome(in, PROBE_BYTES);
    if (next.empty()) {
      std::cout.flush();
      if (!odd) return EXIT_OK;
      printError(halfWordError(name, total));
      return EXIT_BAD_INPUT;
    }
    if (odd) {
      next.insert(next.begin(), pending.back());
      --total;
    }
    pending = std::move(next);
  }
}

}  // namespace

int disasmCommand(const DisasmOptions& o) {
  fileio::OpenedInput input = fileio::openInputFile(o.input);
  if (input.status != fileio::InputStatus::Ok) {
    printError(input.error);
    return input.status == fileio::InputStatus::BadInput ? EXIT_BAD_INPUT : EXIT_RUNTIME;
  }
  fileio::InputStream& in = *input.stream;
  const std::string name = o.input == "-" ? "<stdin>" : o.input;
  std::string head = readSome(in, PROBE_BYTES);
  const auto readFailed = [&] {
    if (in.readError() == 0) return false;
    printError("cannot read '" + name + "': " + std::strerror(in.readError()));
    return true;
  };
  if (readFailed()) return EXIT_RUNTIME;
  int code = EXIT_OK;
  if (!o.raw && grinnell::trace::looksLikeTrace(head)) {
    PrefixedBuf buffer(std::move(head), in);
    std::istream trace(&buffer);
    code = listTrace(trace, name, o);
  } else if (o.raw || !mayBeginText(head)) {
    code = listRawStream(std::move(head), in, name, o);
  } else {
    // Text so far: a word script must be held whole to be assembled, up to the bound.
    std::string bytes = std::move(head);
    while (in) {
      std::string more = readSome(in, PROBE_BYTES);
      if (bytes.size() + more.size() > MAX_INPUT_BYTES) {
        printError("cannot read '" + name + "': it is larger than " +
                   fileio::describeBytes(MAX_INPUT_BYTES) + ", the most gmr27 reads of one input");
        return EXIT_BAD_INPUT;
      }
      bytes += more;
    }
    if (readFailed()) return EXIT_RUNTIME;
    return listProgram(bytes, name, o);
  }
  return readFailed() ? EXIT_RUNTIME : code;
}

}  // namespace gmr27
