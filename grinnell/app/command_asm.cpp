// gmr27 asm: assemble a word script into raw little-endian words or a trace file.
#include <iostream>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <grinnell/device/script_runner.h>
#include <grinnell/protocol/word_script.h>
#include <grinnell/trace/trace_writer.h>

#include "commands.h"
#include "host_io.h"

namespace gmr27 {

namespace dev = grinnell::device;
namespace proto = grinnell::protocol;
namespace trc = grinnell::trace;

namespace {

// Collects raw words as little-endian bytes.
class RawBytes : public proto::WordSink {
 public:
  using proto::WordSink::write;
  void write(std::span<const proto::Word> words) override {
    for (proto::Word w : words) {
      bytes.push_back(char(w & 0xFFu));
      bytes.push_back(char(w >> 8));
    }
  }
  std::string bytes;
};

// The raw words into their file (fileio): every write checked, nothing left when one fails.
int writeRawWords(const std::string& path, const std::string& bytes) {
  std::string error;
  std::unique_ptr<fileio::OutputFile> out = fileio::OutputFile::create(path, error);
  if (out) out->write(bytes);  // a failed write is reported by commit()
  if (!out || !out->commit(error)) {
    printError(error);
    return EXIT_RUNTIME;
  }
  return EXIT_OK;
}

}  // namespace

int asmCommand(const AsmOptions& o) {
  if (refuseSameFile({{o.output, "-o"}}, {{o.script, "the script"}})) return EXIT_BAD_INPUT;
  int code = EXIT_OK;
  const std::optional<std::string> text = readInput(o.script, code);
  if (!text) return code;
  std::string error;
  const std::string name = o.script == "-" ? "<stdin>" : o.script;
  proto::Script script;
  std::vector<proto::ScriptDiagnostic> diagnostics;
  dev::Config config;
  bool strict = false;
  if (!proto::assemble(*text, name, script, diagnostics) ||
      !dev::scriptConfig(script, o.config, config, strict, diagnostics)) {
    for (const proto::ScriptDiagnostic& d : diagnostics) {
      if (d.pos.line > 0) {
        std::cerr << d.str() << "\n";
      } else {
        printError(d.message);
      }
    }
    return EXIT_BAD_INPUT;
  }
  if (!o.trace) {
    RawBytes raw;
    feedScript(script, raw);
    if (o.output == "-") {
      std::cout.write(raw.bytes.data(), std::streamsize(raw.bytes.size()));
      return std::cout ? EXIT_OK : EXIT_RUNTIME;
    }
    return writeRawWords(o.output, raw.bytes);
  }
  trc::TraceHeader header;
  header.config = config.spec();
  header.width = dev::MEMORY_SIZE;
  header.height = config.displayedLines;
  if (!o.size.empty() && !parseSize(o.size, header.width, header.height, error)) {
    printError(error);
    return EXIT_BAD_INPUT;
  }
  if (o.output == "-") {
    trc::TraceWriter writer(std::cout, header);
    feedScript(script, writer);
    if (!writer.finish(error)) {
      printError(error);
      return EXIT_RUNTIME;
    }
    return EXIT_OK;
  }
  std::unique_ptr<trc::TraceWriter> writer = trc::TraceWriter::create(o.output, header, error);
  if (!writer) {
    printError(error);
    return EXIT_RUNTIME;
  }
  feedScript(script, *writer);
  if (!writer->finish(error)) {
    printError(error);
    return EXIT_RUNTIME;
  }
  return EXIT_OK;
}

}  // namespace gmr27
