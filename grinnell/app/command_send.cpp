// gmr27 send: a trace, a word script or raw words to a device server over the link, with its box
// marks and host reads; each read's words are printed (docs/live.md).
#include <chrono>
#include <cstddef>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <grinnell/link/link_sink.h>
#include <grinnell/protocol/disassembler.h>
#include <grinnell/protocol/word_script.h>
#include <grinnell/trace/trace_reader.h>

#include "commands.h"
#include "host_io.h"
#include "program_input.h"

namespace gmr27 {

namespace proto = grinnell::protocol;

namespace {

// Forwards to the link, waiting at each box mark until `pace` seconds have passed since the
// previous one, and printing the words of each host read on standard output.
class SendSink : public proto::WordSink {
 public:
  SendSink(grinnell::link::LinkSink& link, double pace) : m_link(link), m_pace(pace) {}
  using proto::WordSink::write;
  void write(std::span<const proto::Word> words) override { m_link.write(words); }
  void mark(const proto::BoxMark& box) override {
    if (m_pace > 0.0) {
      m_link.flush();
      if (m_started) std::this_thread::sleep_until(m_last + std::chrono::duration<double>(m_pace));
      m_last = std::chrono::steady_clock::now();
      m_started = true;
    }
    m_link.mark(box);
  }
  std::size_t read(std::span<proto::Word> out) override {
    const std::size_t n = m_link.read(out);
    if (m_link.ok()) {
      for (std::size_t i = 0; i < out.size(); ++i)
        std::cout << (i ? " " : "") << proto::octal(out[i]);
      std::cout << "\n";
    }
    return n;
  }

 private:
  grinnell::link::LinkSink& m_link;
  double m_pace;
  bool m_started = false;
  std::chrono::steady_clock::time_point m_last{};
};

// What is sent: a trace (its header read here, its body as it is sent) or an assembled script,
// and the configuration it was written for ("" when it names none).
struct SendInput {
  bool trace = false;
  std::istringstream in;
  grinnell::trace::TraceReadResult head;
  proto::Script script;
  std::string config;
};

// Reads the trace's header, or assembles the word script (noting the .expect statements send does
// not check). EXIT_OK, or the exit code of the error it has printed.
int prepareInput(const std::string& bytes, const std::string& name, bool raw, SendInput& s) {
  s.trace = classifyInput(bytes, raw) == InputKind::Trace;
  s.in.str(bytes);
  if (s.trace) {
    s.head = grinnell::trace::readTraceHeader(s.in);
    if (!s.head.headerOk) {
      printError(name + ": " + s.head.error);
      return EXIT_BAD_INPUT;
    }
    s.config = s.head.header.config;
    return EXIT_OK;
  }
  Program program;
  if (const int code = makeProgram(bytes, name, raw, program); code != EXIT_OK) return code;
  s.script = std::move(program.script);
  std::size_t expects = 0;
  for (const proto::Directive& d : s.script.directives) {
    if (d.name == "config" && !d.args.empty()) s.config = d.args[0].text;
    expects += d.name == "expect";
  }
  if (expects > 0) {
    std::cerr << name << ": note: " << expects
              << " .expect statements are not checked by send (gmr27 run --check checks them)\n";
  }
  return EXIT_OK;
}

}  // namespace

int sendCommand(const SendOptions& o) {
  int readCode = EXIT_OK;
  const std::optional<std::string> bytes = readInput(o.input, readCode);
  if (!bytes) return readCode;
  std::string error;
  const std::string name = o.input == "-" ? "<stdin>" : o.input;
  SendInput input;
  if (const int code = prepareInput(*bytes, name, o.raw, input); code != EXIT_OK) return code;
  const std::string& config = input.config;

  grinnell::link::LinkOptions link;
  link.wait = !o.noWait;
  link.onWaiting = [&](const std::string& text) {
    std::cerr << "gmr27 send: waiting: " << text << "\n";
  };
  std::unique_ptr<grinnell::link::LinkSink> sink =
      grinnell::link::LinkSink::connect(o.device, link, error);
  if (!sink) {
    printError(error);
    return grinnell::link::isLinkAddress(o.device) ? EXIT_RUNTIME : EXIT_BAD_INPUT;
  }
  if (!config.empty() && config.substr(0, config.find(':')) !=
                             sink->deviceConfig().substr(0, sink->deviceConfig().find(':'))) {
    std::cerr << name << ": warning: written for the " << config
              << " configuration; the server's device is " << sink->deviceConfig() << "\n";
  }
  SendSink paced(*sink, o.pace);
  int status = EXIT_OK;
  if (input.trace) {
    const grinnell::trace::TraceReadResult body =
        grinnell::trace::readTraceBody(input.in, input.head, paced);
    if (!body.ok) {
      printError(name + ": " + body.error + "; the words before it were sent");
      status = EXIT_BAD_INPUT;
    }
  } else {
    feedScript(input.script, paced);
  }
  if (!sink->finish(error)) {
    printError(error);
    return EXIT_RUNTIME;
  }
  return status;
}

}  // namespace gmr27
