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
  PacedDevice(dev::Device& device, double pace, LiveWindow* window, cli::RunGate& gate,
              cli::Progress& progress)
      : dev::DeviceSink(device),
        m_pace(pace),
        m_window(window),
        m_gate(gate),
        m_progress(progress) {}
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
std::unique_ptr<fileio::OutputFile> takeScreenshot(LiveWindow& window, const std::string& path,
                                                   std::string& error) {
  std::unique_ptr<fileio::OutputFile> shot = fileio::OutputFile::create(path, error);
  if (shot && !window.screenshot(*shot, error)) shot.reset();
  return shot;
}

// The trace as it is read: the bytes read to tell that it is one put back before the rest of the
// input, and, when its box marks are counted first, the whole of it held. `in` is where the
// header and the body are read from.
struct TraceInput {
  fileio::OpenedInput input;
  std::unique_ptr<PrefixedBuf> buffer;
  std::unique_ptr<std::istream> stream;
  std::istringstream held;
  std::unique_ptr<PrefixedBuf> rest;
  std::unique_ptr<std::istream> restStream;
  std::istream* in = nullptr;
  bool counted = false;  // held whole, so its body can be read twice
};

// Opens the trace, read as it arrives; what is not a trace is held (up to the bound) only to say
// what it is. Returns EXIT_OK, or the exit code after printing what went wrong.
int openTrace(const std::string& path, const std::string& name, TraceInput& t) {
  t.input = fileio::openInputFile(path);
  if (t.input.status != fileio::InputStatus::Ok) {
    printError(t.input.error);
    return t.input.status == fileio::InputStatus::BadInput ? EXIT_BAD_INPUT : EXIT_RUNTIME;
  }
  std::string magic = readSome(*t.input.stream, grinnell::trace::TRACE_MAGIC.size());
  if (!grinnell::trace::looksLikeTrace(magic)) {
    std::string bytes = std::move(magic);
    while (*t.input.stream && bytes.size() <= MAX_INPUT_BYTES)
      bytes += readSome(*t.input.stream, 65536);
    printError(bytes.size() > MAX_INPUT_BYTES ? name + " is not a trace" : notATrace(bytes, name));
    return EXIT_BAD_INPUT;
  }
  t.buffer = std::make_unique<PrefixedBuf>(std::move(magic), *t.input.stream);
  t.stream = std::make_unique<std::istream>(t.buffer.get());
  t.in = t.stream.get();
  return EXIT_OK;
}

// With a window, or a progress line on a terminal, the body is read twice (its box marks first,
// for the status lines and the estimate), so the trace is held, within MAX_INPUT_BYTES;
// otherwise it is replayed as it arrives. A trace too big to hold is refused with a window;
// without one it is replayed as it arrives, and only the final line is printed. Returns EXIT_OK,
// or the exit code after printing what went wrong.
int holdTrace(bool window, bool liveProgress, const std::string& name, TraceInput& t) {
  if (!window && !liveProgress) return EXIT_OK;
  std::string whole;
  while (*t.stream && whole.size() <= MAX_INPUT_BYTES) whole += readSome(*t.stream, 65536);
  if (whole.size() <= MAX_INPUT_BYTES) {
    t.held.str(std::move(whole));
    t.in = &t.held;
    t.counted = true;
  } else if (window) {
    printError(name + ": a trace shown in the window is held whole, and this one is over " +
               std::to_string(MAX_INPUT_BYTES >> 20) + " MiB");
    return EXIT_BAD_INPUT;
  } else {
    t.rest = std::make_unique<PrefixedBuf>(std::move(whole), *t.stream);
    t.restStream = std::make_unique<std::istream>(t.rest.get());
    t.in = t.restStream.get();
  }
  return EXIT_OK;
}

// The device configuration the trace's header names, or nothing after printing what is wrong
// with the header.
std::optional<dev::Config> traceConfig(const trc::TraceReadResult& head, const std::string& name) {
  if (!head.headerOk) {
    printError(name + ": " + head.error);
    return std::nullopt;
  }
  std::string error;
  std::optional<dev::Config> config = dev::Config::parse(head.header.config, error);
  if (!config) printError(name + ": the trace names " + error);
  return config;
}

// The live view of the replay, or none (after saying so) when the window cannot be opened.
std::unique_ptr<LiveWindow> openWindow(dev::Device& device, int scale, const std::string& name) {
  std::string error;
  std::unique_ptr<LiveWindow> window = LiveWindow::open(
      device, scale, "gmr27 replay " + std::filesystem::path(name).filename().string(), error);
  if (!window) printError(error + "; replaying without a window");
  return window;
}

// The boxes to come, for the status lines and the progress: one pass over the held body counting
// its marks, after which `in` is back at the body's start.
int countBoxes(std::istream& in, const trc::TraceReadResult& head) {
  MarkCounter counter;
  static_cast<void>(trc::readTraceBody(in, head, counter));
  in.clear();
  in.seekg(0);
  static_cast<void>(trc::readTraceHeader(in));
  return counter.marks;
}

// The run's gate: its waits keep the window (if any) alive, or sleep without one.
cli::RunGate makeGate(LiveWindow* view, cli::Progress& progress) {
  return cli::RunGate(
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
}

// The finished picture in the window: the screenshot taken (into `shot`, committed later with
// the video output), then held. Returns EXIT_OK, or the exit code after printing what went wrong.
int finishWindow(const ReplayOptions& o, LiveWindow& window, cli::RunGate& gate,
                 cli::Progress& progress, std::unique_ptr<fileio::OutputFile>& shot) {
  window.done();
  gate.complete(o.hold != 0.0);
  window.show();
  std::string error;
  if (!o.screenshot.empty() && !(shot = takeScreenshot(window, o.screenshot, error))) {
    printError(error);
    return EXIT_RUNTIME;
  }
  // The time the finished picture is held counts toward no progress time.
  const auto holdStart = std::chrono::steady_clock::now();
  window.hold(o.hold);
  progress.exclude(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - holdStart).count());
  return EXIT_OK;
}

// What a replay that ran to the trace's end leaves to report and write.
struct ReplayEnd {
  const trc::TraceReadResult& head;
  const trc::TraceReadResult& body;
  int boxes;
  fileio::OutputFile* shot;
};

// The trace's and strict mode's errors, the video output and the final line. Returns the exit
// code.
int writeReplay(const ReplayOptions& o, const std::string& name, const std::string& traceName,
                const dev::Device& device, const ReplayEnd& end, cli::Progress& progress) {
  int status = EXIT_OK;
  if (!end.body.ok) {
    printError(name + ": " + end.body.error);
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
  if (end.shot) others.push_back(end.shot);
  std::string error;
  if (!writeVideoWith(device, end.head.header.width, end.head.header.height, o.output, others,
                      error)) {
    printError(error);
    return EXIT_RUNTIME;
  }
  if (!o.output.empty() && status != EXIT_OK) {
    printError("wrote '" + o.output + "' from the " + std::to_string(device.counters().words) +
               " words executed before the error");
  }
  if (status == EXIT_OK) {
    const std::string count =
        " (" + std::to_string(end.boxes) + (end.boxes == 1 ? " box)" : " boxes)");
    progress.finish(o.output.empty() ? "replayed " + traceName + count + "; nothing written (no -o)"
                                     : "wrote " + o.output + count);
  }
  return status;
}

}  // namespace

namespace {

// The run gate's start and keys: paused at the start when asked (which needs the window), and
// the window's keys and box count.
bool armGate(const ReplayOptions& o, LiveWindow* window, cli::RunGate& gate, int boxes) {
  if (o.paused) {
    if (!window) {
      printError("--paused needs the window");
      return false;
    }
    gate.startPaused();
  }
  if (window) {
    window->setBoxes(boxes);
    window->setRunKeys(gate);
  }
  return true;
}

}  // namespace

int replayCommand(const ReplayOptions& o) {
  if (refuseSameFile({{o.output, "-o"}, {o.screenshot, "--screenshot"}},
                     {{o.trace, "the trace"}})) {
    return EXIT_BAD_INPUT;
  }
  const std::string name = o.trace == "-" ? "<stdin>" : o.trace;
  TraceInput t;
  if (const int s = openTrace(o.trace, name, t); s != EXIT_OK) return s;
  cli::Progress progress("gmr27", cli::Progress::modeFor(o.quiet));
  const bool live = progress.mode() == cli::Progress::Mode::Live;
  if (const int s = holdTrace(o.window, live, name, t); s != EXIT_OK) return s;
  const trc::TraceReadResult head = trc::readTraceHeader(*t.in);
  const std::optional<dev::Config> config = traceConfig(head, name);
  if (!config) return EXIT_BAD_INPUT;
  if (o.output.empty() && o.events == EventsMode::Off && !o.window && !o.strict) {
    printError("nothing to do: add -o FILE or --check");
    return EXIT_BAD_INPUT;
  }
  const int boxes = t.counted ? countBoxes(*t.in, head) : 0;
  dev::Device device(*config);
  device.setStrict(o.strict);
  EventReport events(o.events, o.strict);
  device.setEventHandler([&](const dev::Event& e) { events.add(e, name); });
  const std::unique_ptr<LiveWindow> window = o.window ? openWindow(device, o.scale, name) : nullptr;
  cli::catchStopSignals();
  cli::RunGate gate = makeGate(window.get(), progress);
  if (!armGate(o, window.get(), gate, boxes)) return EXIT_BAD_INPUT;
  const std::string traceName =
      name == "<stdin>" ? name : std::filesystem::path(name).filename().string();
  progress.begin(traceName, boxes, "box");
  gate.begin(traceName, boxes);
  PacedDevice sink(device, o.pace, window.get(), gate, progress);
  const trc::TraceReadResult body = trc::readTraceBody(*t.in, head, sink);
  sink.end();
  progress.clear();
  if (sink.stopped()) {
    // A stop before the trace's end writes nothing: the picture is not complete.
    std::cerr << "gmr27: " << gate.stopLine() << "; nothing written\n";
    return gate.stopExitCode();
  }
  std::unique_ptr<fileio::OutputFile> shot;
  if (window) {
    if (const int s = finishWindow(o, *window, gate, progress, shot); s != EXIT_OK) return s;
  }
  const bool noScreenshot = !window && !o.screenshot.empty();
  if (noScreenshot)
    printError("--screenshot needs the window; '" + o.screenshot + "' is not written");
  events.summarise(name);
  const int status =
      writeReplay(o, name, traceName, device, {head, body, sink.boxes(), shot.get()}, progress);
  return status == EXIT_OK && noScreenshot ? EXIT_RUNTIME : status;
}

}  // namespace gmr27
