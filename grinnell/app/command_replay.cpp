// gmr27 replay: execute a trace on the device (paced by its box marks), show it live in a window
// when asked, and write the video output.
#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include <grinnell/device/device_sink.h>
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
// the previous one, so the boxes arrive as they would from a renderer. With a window, the wait
// keeps the window alive and its keys working, the picture is shown as each box begins, and
// Escape stops the replay (the words after it are not executed).
class PacedDevice : public dev::DeviceSink {
 public:
  PacedDevice(dev::Device& device, double pace, LiveWindow* window)
      : dev::DeviceSink(device), m_pace(pace), m_window(window) {}
  using dev::DeviceSink::write;
  void write(std::span<const proto::Word> words) override {
    if (stopped()) return;
    dev::DeviceSink::write(words);
    if (m_window) m_window->service(true);
  }
  void mark(const proto::BoxMark&) override {
    if (stopped()) return;
    if (m_pace > 0.0) {
      if (m_started) {
        const auto until = m_last + std::chrono::duration<double>(m_pace);
        if (m_window) {
          const std::chrono::duration<double> left = until - std::chrono::steady_clock::now();
          if (left.count() > 0.0) m_window->waitFor(left.count(), true);
        } else {
          std::this_thread::sleep_until(until);
        }
      }
      m_last = std::chrono::steady_clock::now();
      m_started = true;
    }
    if (m_window) m_window->show();
  }
  std::size_t read(std::span<proto::Word> out) override {
    if (stopped()) return 0;
    return dev::DeviceSink::read(out);
  }
  bool stopped() const { return m_window && m_window->quit(); }

 private:
  double m_pace;
  LiveWindow* m_window;
  bool m_started = false;
  std::chrono::steady_clock::time_point m_last{};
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
  std::ifstream file;
  std::istringstream piped;
  std::istream* in = nullptr;
  if (o.trace == "-") {
    std::ostringstream all;
    all << std::cin.rdbuf();
    piped.str(all.str());
    in = &piped;
  } else {
    file.open(o.trace, std::ios::binary);
    if (!file) {
      printError("cannot read '" + o.trace + "': no such file or no permission");
      return EXIT_RUNTIME;
    }
    in = &file;
  }
  if (const std::string other = notATrace(*in, name); !other.empty()) {
    printError(other);
    return EXIT_BAD_INPUT;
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
  dev::Device device(*config);
  device.setStrict(o.strict);
  EventReport events(mode, o.strict);
  device.setEventHandler([&](const dev::Event& e) { events.add(e, name); });
  std::unique_ptr<LiveWindow> window;
  if (o.window) {
    window = LiveWindow::open(device, o.scale, error);
    if (!window) printError(error + "; replaying without a window");
  }
  PacedDevice sink(device, o.pace, window.get());
  const trc::TraceReadResult body = trc::readTraceBody(*in, head, sink);
  std::unique_ptr<fileio::OutputFile> shot;
  if (window) {
    if (sink.stopped()) {
      printError("replay stopped in the window after " + std::to_string(device.counters().words) + " words");
    }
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
