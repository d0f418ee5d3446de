// gmr27 replay: execute a trace on the device (paced by its box marks), show it live in a window
// when asked, and write the video output.
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include <cli/progress.h>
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
// begins. Each complete box moves the progress line on.
class PacedDevice : public dev::DeviceSink {
 public:
  PacedDevice(dev::Device& device, double pace, LiveWindow* window, cli::RunGate& gate, cli::Progress& progress)
      : dev::DeviceSink(device), m_pace(pace), m_window(window), m_gate(gate), m_progress(progress) {}
  using dev::DeviceSink::write;
  void write(std::span<const proto::Word> words) override {
    if (stopped()) return;
    dev::DeviceSink::write(words);
    if (m_window) m_window->service(true);
  }
  void mark(const proto::BoxMark&) override {
    if (stopped()) return;
    // Mark k begins box k: the k boxes before it are complete.
    if (m_marks > 0) boxDone();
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
    if (m_marks > 0 && !stopped()) boxDone();
  }
  int boxes() const { return m_marks; }
  std::size_t read(std::span<proto::Word> out) override {
    if (stopped()) return 0;
    return dev::DeviceSink::read(out);
  }
  bool stopped() const { return m_stopped || m_gate.stopRequested(); }

 private:
  void boxDone() {
    m_gate.afterBox(m_marks);
    m_progress.update(m_marks);
  }

  double m_pace;
  LiveWindow* m_window;
  cli::RunGate& m_gate;
  cli::Progress& m_progress;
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
  cli::Progress progress("gmr27", cli::Progress::modeFor(o.quiet));
  // With a window, or a progress line on a terminal, the body is read twice (its box marks
  // first, for the status lines and the estimate), so the trace is held, within MAX_INPUT_BYTES;
  // otherwise it is replayed as it arrives. A trace too big to hold is refused with a window;
  // without one it is replayed as it arrives, and only the final line is printed.
  std::istringstream held;
  std::unique_ptr<PrefixedBuf> rest;
  std::unique_ptr<std::istream> restStream;
  bool counted = false;
  if (o.window || progress.mode() == cli::Progress::Mode::Live) {
    std::string whole;
    while (traceStream && whole.size() <= MAX_INPUT_BYTES) whole += readSome(traceStream, 65536);
    if (whole.size() <= MAX_INPUT_BYTES) {
      held.str(std::move(whole));
      in = &held;
      counted = true;
    } else if (o.window) {
      printError(name + ": a trace shown in the window is held whole, and this one is over " +
                 std::to_string(MAX_INPUT_BYTES >> 20) + " MiB");
      return EXIT_BAD_INPUT;
    } else {
      rest = std::make_unique<PrefixedBuf>(std::move(whole), traceStream);
      restStream = std::make_unique<std::istream>(rest.get());
      in = restStream.get();
    }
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
  const EventsMode mode = o.events;
  if (o.output.empty() && o.events == EventsMode::Off && !o.window && !o.strict) {
    printError("nothing to do: add -o FILE or --check");
    return EXIT_BAD_INPUT;
  }
  // The boxes to come, for the status lines and the progress: one pass over the body counting its
  // marks.
  int boxes = 0;
  if (counted) {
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
      [view] { return view && view->quit(); }, &progress);
  if (o.paused) {
    if (!window) {
      printError("--paused needs the window");
      return EXIT_BAD_INPUT;
    }
    gate.startPaused();
  }
  if (window) {
    window->setBoxes(boxes);
    window->setRunKeys(gate);
  }
  const std::string traceName = name == "<stdin>" ? name : std::filesystem::path(name).filename().string();
  progress.begin(traceName, boxes, "box");
  gate.begin(traceName, boxes);
  PacedDevice sink(device, o.pace, window.get(), gate, progress);
  const trc::TraceReadResult body = trc::readTraceBody(*in, head, sink);
  sink.end();
  if (sink.stopped()) {
    // A stop before the trace's end writes nothing: the picture is not complete.
    progress.clear();
    std::cerr << "gmr27: " << gate.stopLine() << "; nothing written\n";
    return gate.stopExitCode();
  }
  progress.clear();
  std::unique_ptr<fileio::OutputFile> shot;
  if (window) {
    window->done();
    gate.complete(o.hold != 0.0);
    window->show();
    if (!o.screenshot.empty() && !(shot = takeScreenshot(*window, o.screenshot, error))) {
      printError(error);
      return EXIT_RUNTIME;
    }
    // The time the finished picture is held counts toward no progress time.
    const auto holdStart = std::chrono::steady_clock::now();
    window->hold(o.hold);
    progress.exclude(std::chrono::duration<double>(std::chrono::steady_clock::now() - holdStart).count());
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
  if (status == EXIT_OK) {
    const std::string count = " (" + std::to_string(sink.boxes()) + (sink.boxes() == 1 ? " box)" : " boxes)");
    progress.finish(o.output.empty() ? "replayed " + traceName + count + "; nothing written (no -o)"
                                     : "wrote " + o.output + count);
  }
  return status == EXIT_OK && noScreenshot ? EXIT_RUNTIME : status;
}

}  // namespace gmr27
