#pragma once
// Where tempus render's words go besides the device in this process: a link to a gmr27 device
// server (--device unix:PATH), which then answers the host's reads, and a live window
// (--window) that shows the boxes arriving (docs/live.md). The local device still makes the
// output file from the same words.
#include <memory>
#include <string>
#include <vector>

#include <cli/run_gate.h>
#include <grinnell/device/device.h>
#include <grinnell/protocol/word_sink.h>
#include <tempus/box_writer.h>

namespace tempus::app {

// Checks --device (local or unix:PATH) and --window before the scene is read.
bool checkDeviceRoute(const std::string& device, bool window, std::string& error);

class DeviceRoute {
 public:
  DeviceRoute();
  ~DeviceRoute();
  // The window's scale (1 to 4), before open().
  void setWindowScale(int scale) { m_scale = scale; }
  // What the window shows: its title ("NAME - box K/N", then "NAME - done"), where S's snapshot
  // goes (NAME-NNN.png) and the picture (width x height at device (0, 0)) the first zoom centres on.
  void nameWindow(const std::string& name, int boxes, int width, int height);
  // The title says the picture is done (finish() says it too).
  void windowDone();
  // Connects to the server (waiting while it serves another client) and checks that its device
  // has the layout the words are for; opens the window (without a display: a warning, no
  // window). False with `error` and the exit code when the link cannot be made.
  bool open(const std::string& device, bool window, grinnell::device::Device& local,
            DeviceLayout layout, std::string& error, int& exitCode);
  // The sinks in the tee's order: the link first (it answers reads), the local device, the
  // trace, the window.
  std::vector<grinnell::protocol::WordSink*> sinks(grinnell::protocol::WordSink& local,
                                                   grinnell::protocol::WordSink* trace);
  // Sends what is left and closes the link; false with the link's first error.
  bool finish(std::string& error);
  // Shows the finished picture until Escape or close, or for `seconds` when not negative.
  void hold(double seconds);
  // Waits `seconds` (a paced box): serving the window's events and keys while it is open,
  // sleeping otherwise.
  void wait(double seconds);
  // Whether a window is open and its user has not closed it.
  bool windowOpen() const;
  // A window was opened and its user pressed Escape or closed it.
  bool windowQuit() const;
  // Waits up to `seconds` serving the window's events and keys (0: those pending), or sleeps
  // without a window: the run gate's wait (cli/run_gate.h).
  void serve(double seconds);
  // Space, N and Shift+Right in the window go to `gate`, and its pauses to the title ("NAME - paused").
  void setRunKeys(cli::RunGate& gate);
  // The gate before each box of a run on this route: it waits by serving the window, and Escape
  // or closing the window stops the run; paused time is left out of `progress`.
  cli::RunGate runGate(cli::Progress& progress);

 private:
  struct Parts;
  std::unique_ptr<Parts> m_parts;
  int m_scale = 1;
};

}  // namespace tempus::app
