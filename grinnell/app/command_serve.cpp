// gmr27 serve: the device behind a UNIX socket, serving host programs one at a time, shown live
// in a window when asked, its picture written to a file when it stops (docs/live.md).
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <grp.h>

#include <fileio/output_file.h>
#include <grinnell/link/device_server.h>
#include <imageio/image_io.h>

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

// --mode: octal permission bits that keep the owner's read and write (a client must write to
// connect) and name nothing beyond read and write.
bool parseMode(const std::string& text, mode_t& mode, std::string& error) {
  char* end = nullptr;
  errno = 0;
  const unsigned long v = text.empty() ? 0 : std::strtoul(text.c_str(), &end, 8);
  if (text.empty() || errno != 0 || *end != '\0' || (v & ~0666ul) != 0 || (v & 0600ul) != 0600ul) {
    error = "--mode '" + text +
            "' is not a socket mode (octal, read and write bits only, at least 0600: "
            "0600, 0660 or 0666)";
    return false;
  }
  mode = mode_t(v);
  return true;
}

// --group: a group name or number.
bool parseGroup(const std::string& text, gid_t& gid, std::string& error) {
  if (const group* g = ::getgrnam(text.c_str())) {
    gid = g->gr_gid;
    return true;
  }
  char* end = nullptr;
  const unsigned long v = text.empty() ? 0 : std::strtoul(text.c_str(), &end, 10);
  if (!text.empty() && *end == '\0' && v < 0xffffffffu) {
    gid = gid_t(v);
    return true;
  }
  error = "--group '" + text + "' names no group";
  return false;
}

// The -o file can be written: its folder exists and takes a file, and its format is known. A
// picture of one pixel goes into a temporary that is then given up, so nothing is left behind.
bool checkOutput(const std::string& path, std::string& error) {
  std::unique_ptr<fileio::OutputFile> out = fileio::OutputFile::create(path, error);
  if (!out) return false;
  imageio::Image probe;
  probe.width = probe.height = 1;
  probe.channels = 3;
  probe.pixels.assign(3, 0);
  return imageio::writeImage(*out, probe, error);  // not committed: the destructor removes it
}

// The link server's settings from the command line; the caller sets what a box mark does.
grinnell::link::ServerOptions serverOptions(const ServeOptions& o, mode_t socketMode,
                                            gid_t socketGroup) {
  grinnell::link::ServerOptions options;
  options.queue = !o.noQueue;
  options.helloTimeout = o.helloTimeout;
  options.idleTimeout = o.idleTimeout;
  options.replyTimeout = o.replyTimeout;
  options.maxConnecting = std::size_t(o.maxConnecting);
  options.socketMode = socketMode;
  options.socketGroup = socketGroup;
  if (!o.quiet) options.log = note;
  return options;
}

// SIGINT and SIGTERM stop the server (onStopSignal); a client gone away (SIGPIPE) does not.
void catchStopSignals(grinnell::link::DeviceServer& server) {
  g_server = &server;
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  std::signal(SIGPIPE, SIG_IGN);
}

// Serves clients until a signal stops the server or the window is closed, then executes what
// they sent before the stop.
void serveUntilStopped(grinnell::link::DeviceServer& server, LiveWindow* window) {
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
  server
      .drain();  // whatever clients sent before the stop is executed before the picture is written
  g_server = nullptr;
  if (g_signal != 0) note(std::string("stopped by ") + (g_signal == SIGINT ? "SIGINT" : "SIGTERM"));
}

// The clients' picture into -o (when given): EXIT_OK, or EXIT_RUNTIME when it cannot be written.
int writeClientsPicture(const dev::Device& device, const grinnell::link::DeviceServer& server,
                        int width, int height, const std::string& output) {
  if (output.empty()) return EXIT_OK;
  std::string error;
  if (!writeVideo(device, width, height, output, error)) {
    printError(error);
    return EXIT_RUNTIME;
  }
  const std::uint64_t n = server.clientsServed();
  note("wrote " + output + " (" + std::to_string(device.counters().words) + " words from " +
       std::to_string(n) + (n == 1 ? " client)" : " clients)"));
  return EXIT_OK;
}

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
  const EventsMode mode = o.events;
  mode_t socketMode = 0600;
  gid_t socketGroup = gid_t(-1);
  if (!parseMode(o.mode, socketMode, error) ||
      (!o.group.empty() && !parseGroup(o.group, socketGroup, error))) {
    printError(error);
    return EXIT_BAD_INPUT;
  }
  // Found now, not when the clients' picture is to be written.
  if (!o.output.empty() && !checkOutput(o.output, error)) {
    printError(error + "; the server did not start");
    return EXIT_RUNTIME;
  }
  dev::Device device(*config);
  EventReport events(mode, false, "gmr27 serve: ");
  device.setEventHandler([&](const dev::Event& e) { events.add(e, "the device"); });

  std::unique_ptr<LiveWindow> window;
  grinnell::link::ServerOptions options = serverOptions(o, socketMode, socketGroup);
  // Each box is shown as it begins, so the picture grows box by box as in 1984.
  options.onMark = [&](const grinnell::protocol::BoxMark&) {
    if (window) {
      window->boxArrived();
      window->show();
    }
  };
  grinnell::link::DeviceServer server(device, options);
  if (!server.listen(o.socket, error)) {
    printError(error);
    return EXIT_RUNTIME;
  }
  if (o.window) {
    window = LiveWindow::open(device, o.scale, "gmr27 serve", error);
    if (!window) printError(error + "; serving without a window");
  }

  catchStopSignals(server);
  note("listening at " + o.socket + " (configuration " + config->spec() +
       "); SIGINT or SIGTERM stops it");
  serveUntilStopped(server, window.get());
  events.summarise("the device");
  return writeClientsPicture(device, server, width, height,
                             o.output);  // the server's destructor removes the socket
}

}  // namespace gmr27
