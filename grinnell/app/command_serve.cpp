// gmr27 serve: the device behind a UNIX socket, serving host programs one at a time, shown live
// in a window when asked, its picture written to a file when it stops (docs/live.md).
#include <csignal>
#include <iostream>

#include <grinnell/link/device_server.h>

#include "commands.h"
#include "event_report.h"
#include "host_io.h"
#include "live_window.h"

namespace gmr27 {

namespace dev = grinnell::device;

namespace {

grinnell::link::DeviceServer* g_server = nullptr;
volatile std::sig_atomic_t g_signal = 0;

extern "C" void onStopSignal(int signal) {
  g_signal = signal;
  if (g_server) g_server->stop();  // async-signal-safe: a flag and a write to a pipe
}

void note(const std::string& line) { std::cerr << "gmr27 serve: " << line << "\n"; }

}  // namespace

int serveCommand(const ServeOptions& o) {
  std::string error;
  const std::optional<dev::Config> config = dev::Config::parse(o.config, error);
  if (!config) {
    printError(error);
    return EXIT_BAD_INPUT;
  }
  int width = dev::MEMORY_SIZE, height = config->displayedLines;
  if (!o.size.empty() && !parseSize(o.size, width, height, error)) {
    printError(error);
    return EXIT_BAD_INPUT;
  }
  EventsMode mode = EventsMode::Off;
  if (!parseEventsMode(o.events, mode, error)) {
    printError(error);
    return EXIT_BAD_INPUT;
  }
  dev::Device device(*config);
  EventReport events(mode, false, "gmr27 serve: ");
  device.setEventHandler([&](const dev::Event& e) { events.add(e, "the device"); });

  std::unique_ptr<LiveWindow> window;
  grinnell::link::ServerOptions options;
  options.queue = !o.noQueue;
  if (!o.quiet) options.log = note;
  // Each box is shown as it begins, so the picture grows box by box as in 1984.
  options.onMark = [&](const grinnell::protocol::BoxMark&) {
    if (window) window->show();
  };
  grinnell::link::DeviceServer server(device, options);
  if (!server.listen(o.socket, error)) {
    printError(error);
    return EXIT_RUNTIME;
  }
  if (o.window) {
    window = LiveWindow::open(device, o.scale, error);
    if (!window) printError(error + "; serving without a window");
  }

  g_server = &server;
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  std::signal(SIGPIPE, SIG_IGN);
  note("listening at " + o.socket + " (configuration " + config->spec() + "); SIGINT or SIGTERM stops it");

  while (!server.stopped()) {
    server.poll(window ? 10 : -1);
    if (window) {
      window->service(server.serving());
      if (window->quit()) {
        note("the window was closed");
        break;
      }
    }
  }
  g_server = nullptr;
  if (g_signal != 0) note(std::string("stopped by ") + (g_signal == SIGINT ? "SIGINT" : "SIGTERM"));
  events.summarise("the device");

  int status = EXIT_OK;
  if (!o.output.empty()) {
    if (writeVideo(device, width, height, o.output, error)) {
      const std::uint64_t n = server.clientsServed();
      note("wrote " + o.output + " (" + std::to_string(device.counters().words) + " words from " +
           std::to_string(n) + (n == 1 ? " client)" : " clients)"));
    } else {
      printError(error);
      status = EXIT_RUNTIME;
    }
  }
  return status;  // the server's destructor removes the socket
}

}  // namespace gmr27
