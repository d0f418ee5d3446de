// gmr27 replay: execute a trace on the device (paced by its box marks), show it live in a window
// when asked, and write the video output.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include <cli/run_gate.h>
#include <cli/stop_signals.h>
#include <fileio/input_file.h>
#include <grinnell/device/device_sink.h>
#include <grinnell/trace/trace_format.h>
#include <grinnell/trace/trace_reader.h>

#include "commands.h"
#include "event_report.h"
#include "host_io.h"
#include "live_window.h"
#include "program_input.h"

namespace gmr27 {

namespace dev = grinnell::device;
namespace proto = grinnell::protocol;
namespace trc = grinnell::trace;

namespace {

// The device behind a sink that waits at each box mark until `pace` seconds have passed since
// the previous one, so the boxes arrive as they would from a renderer. The run's gate sits at
// each mark (cli/run_gate.h): Space pauses there, N lets one more box through, and Escape, the
// window closed, SIGINT or SIGTERM stop the replay (the words after it are not executed). With a
// window, every wait keeps it alive and its keys working, and the picture is shown as each box
// begins.
class PacedDevice : public dev::DeviceSink {
 public:
  PacedDevice(dev::Device& device, double pace, LiveWindow* window, cli::RunGate& gate)
      : dev::DeviceSink(device), m_pace(pace), m_window(window), m_gate(gate) {}
  using dev::DeviceSink::write;
  void write(std::span<const proto::Word> words) override {
    if (stopped()) return;
    dev::DeviceSink::write(words);
    if (m_window) m_window->service(true);
  }
  void mark(const proto::BoxMark&) override {
    if (stopped()) return;
    // Mark k begins box k: the k boxes before it are complete.
    if (m_marks > 0) m_gate.afterBox(m_marks);
    if (m_pace > 0.0 && m_marks > 0) {
      const std::chrono::duration<double> since = std::chrono::steady_clock::now() - m_last;
      m_gate.pace(m_pace - since.count());
    }
    if (!m_gate.beforeBox(m_marks)) {
      m_stopped = true;
      return;
    }
    m_last = std::chrono::steady_clock::now();
    ++m_marks;
    if (m_window) {
      m_window->boxArrived();
      m_window->show();
    }
  }
  // The trace has ended: its last box is complete.
  void end() {
    if (m_marks > 0 && !stopped()) m_gate.afterBox(m_marks);
  }
  std::size_t read(std::span<proto::Word> out) override {
    if (stopped()) return 0;
    return dev::DeviceSink::read(out);
  }
  bool stopped() const { return m_stopped || m_gate.stopRequested(); }

 private:
  double m_pace;
  LiveWindow* m_window;
  cli::RunGate& m_gate;
  int m_marks = 0;
  bool m_stopped = false;
  std::chrono::steady_clock::time_point m_last{};
};

// The box marks of a trace body (the replay's "box N of M").
class MarkCounter : public proto::WordSink {
 public:
  using proto::WordSink::write;
  void write(std::span<const proto::Word>) override {}
  void mark(const proto::BoxMark&) override { ++marks; }
  std::size_t read(std::span<proto::Word> out) override { return out.size(); }
  int marks = 0;
};

// The window's pixels into an output of their own, committed later with the video output.
std::unique_ptr<fileio::OutputFile> takeScreenshot(LiveWindow& window, const std::string& path, std::string& error) {
  std::unique_ptr<fileio::OutputFile> shot = fileio::OutputFile::create(path, error);
  if (shot && !window.screenshot(*shot, error)) shot.reset();
  return shot;
}

}  // namespace

int replayCommand(const ReplayOptions& o) {
  if (refuseSameFile({{o.output, "-o"}, {o.screenshot, "--screenshot"}}, {{o.trace, "the trace"}})) {
    return EXIT_BAD_INPUT;
  }
  std::string error;
  const std::string name = o.trace == "-" ? "<stdin>" : o.trace;
  fileio::OpenedInput input = fileio::openInputFile(o.trace);
  if (input.status != fileio::InputStatus::Ok) {
    printError(input.error);
    return input.status == fileio::InputStatus::BadInput ? EXIT_BAD_INPUT : EXIT_RUNTIME;
  }
  // The trace is read as it arrives; what is not a trace is held (up to the bound) only to say
  // what it is.
  std::string magic = readSome(*input.stream, grinnell::trace::TRACE_MAGIC.size());
  if (!grinnell::trace::looksLikeTrace(magic)) {
    std::string bytes = std::move(magic);
    while (*input.stream && bytes.size() <= MAX_INPUT_BYTES) bytes += readSome(*input.stream, 65536);
    printError(bytes.size() > MAX_INPUT_BYTES ? name + " is not a trace" : notATrace(bytes, name));
    return EXIT_BAD_INPUT;
  }
  PrefixedBuf buffer(std::move(magic), *input.stream);
  std::istream traceStream(&buffer);
  std::istream* in = &traceStream;
  // With a window the body is read twice (its box marks first, for the status lines), so the
  // trace is held, within MAX_INPUT_BYTES; without one it is replayed as it arrives.
  std::istringstream held;
  if (o.window) {
    std::string whole;
    while (traceStream && whole.size() <= MAX_INPUT_BYTES) whole += readSome(traceStream, 65536);
    if (whole.size() > MAX_INPUT_BYTES) {
      printError(name + ": a trace shown in the window is held whole, and this one is over " +
                 std::to_string(MAX_INPUT_BYTES >> 20) + " MiB");
      return EXIT_BAD_INPUT;
    }
    held.str(std::move(whole));
    in = &held;
  }
  const trc::TraceReadResult head = trc::readTraceHeader(*in);
  if (!head.headerOk) {
    printError(name + ": " + head.error);
    return EXIT_BAD_INPUT;
  }
  const std::optional<dev::Config> config = dev::Config::parse(head.header.config, error);
  if (!config) {
    printError(name + ": the trace names " + error);
    return EXIT_BAD_INPUT;
  }
  EventsMode mode = EventsMode::Off;
  if (!parseEventsMode(o.events, mode, error)) {
    printError(error);
    return EXIT_BAD_INPUT;
  }
  if (o.output.empty() && o.events.empty() && !o.window && !o.strict) {
    printError("nothing to do: add -o FILE or --check");
    return EXIT_BAD_INPUT;
  }
  // The boxes to come, for the status lines: one pass over the body counting its marks.
  int boxes = 0;
  if (o.window) {
    MarkCounter counter;
    static_cast<void>(trc::readTraceBody(*in, head, counter));
    boxes = counter.marks;
    in->clear();
    in->seekg(0);
    static_cast<void>(trc::readTraceHeader(*in));
  }
  dev::Device device(*config);
  device.setStrict(o.strict);
  EventReport events(mode, o.strict);
  device.setEventHandler([&](const dev::Event& e) { events.add(e, name); });
  std::unique_ptr<LiveWindow> window;
  if (o.window) {
    window = LiveWindow::open(device, o.scale, "gmr27 replay " + std::filesystem::path(name).filename().string(), error);
    if (!window) printError(error + "; replaying without a window");
  }
  cli::catchStopSignals();
  LiveWindow* view = window.get();
  cli::RunGate gate(
      "gmr27",
      [view](double s) {
        if (view && s > 0.0) {
          view->waitFor(s, true);
        } else if (view) {
          view->service(true);
        } else if (s > 0.0) {
          std::this_thread::sleep_for(std::chrono::duration<double>(s));
        }
      },
      [view] { return view && view->quit(); });
  if (o.paused) {
    if (!window) {
      printError("--paused needs the window");
      return EXIT_BAD_INPUT;
    }
    gate.startPaused();
  }
  if (window) window->setRunKeys(gate);
  const std::string traceName = name == "<stdin>" ? name : std::filesystem::path(name).filename().string();
  gate.begin(traceName, boxes);
  PacedDevice sink(device, o.pace, window.get(), gate);
  const trc::TraceReadResult body = trc::readTraceBody(*in, head, sink);
  sink.end();
  if (sink.stopped()) {
    // A stop before the trace's end writes nothing: the picture is not complete.
    std::cerr << "gmr27: " << gate.stopLine() << "; nothing written\n";
    return gate.stopExitCode();
  }
  std::unique_ptr<fileio::OutputFile> shot;
  if (window) {
    window->done();
    gate.complete(o.hold != 0.0);
    window->show();
    if (!o.screenshot.empty() && !(shot = takeScreenshot(*window, o.screenshot, error))) {
      printError(error);
      return EXIT_RUNTIME;
    }
    window->hold(o.hold);
  }
  const bool noScreenshot = !window && !o.screenshot.empty();
  if (noScreenshot) printError("--screenshot needs the window; '" + o.screenshot + "' is not written");

  events.summarise(name);
  int status = EXIT_OK;
  if (!body.ok) {
    printError(name + ": " + body.error);
    status = EXIT_BAD_INPUT;
  }
  if (device.halted()) {
    printError(name + ": strict mode: " + device.haltEvent()->str());
    status = EXIT_BAD_INPUT;
  }
  // The picture of every word executed is written even after a damaged record: it is the whole
  // state of the device, as a real frame buffer would hold it when the link broke. The
  // screenshot and the picture are committed together.
  std::vector<fileio::OutputFile*> others;
  if (shot) others.push_back(shot.get());
  if (!writeVideoWith(device, head.header.width, head.header.height, o.output, others, error)) {
    printError(error);
    return EXIT_RUNTIME;
  }
  if (!o.output.empty() && status != EXIT_OK) {
    printError("wrote '" + o.output + "' from the " + std::to_string(device.counters().words) +
               " words executed before the error");
  }
  return status == EXIT_OK && noScreenshot ? EXIT_RUNTIME : status;
}

}  // namespace gmr27
