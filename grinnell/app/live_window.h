#pragma once
// The live window for the gmr27 commands (grinnell::window's LiveView), or, in a build without
// the window (TEMPUS_WINDOW=OFF) or with no display, a clear message: the command then goes on
// without it and its -o FILE is still written.
#include <memory>
#include <string>

#include <cli/run_gate.h>
#include <fileio/output_file.h>
#include <grinnell/device/device.h>

namespace gmr27 {

class LiveWindow {
 public:
  // Nothing, with `error` saying why and what to do, when no window can be shown. The title
  // starts with `name` (then its state: "NAME - box K/M", "NAME - paused",
  // "NAME - done"); S writes gmr27-NNN.png.
  static std::unique_ptr<LiveWindow> open(grinnell::device::Device& device, int scale,
                                          const std::string& name, std::string& error);
  ~LiveWindow();

  void service(bool hostReading);                  // events, keys, the picture when it changed
  void show();                                     // the picture now
  void setBoxes(int boxes);                        // the trace's boxes: the title's M
  void boxArrived();                               // a box mark: the title counts it
  void done();                                     // the title says the picture is finished
  void waitFor(double seconds, bool hostReading);  // pacing that keeps the window alive
  bool quit() const;                               // Escape, or the window was closed
  // Space, N and Shift+Right (while paused) go to the run's gate (cli/run_gate.h), and its pauses to
  // the title ("NAME - paused").
  void setRunKeys(cli::RunGate& gate);
  // Keeps the window up until Escape or close, or for `seconds` when that is not negative.
  void hold(double seconds);
  // The window's pixels as presented, as an image into `out` (its content ended, not committed).
  bool screenshot(fileio::OutputFile& out, std::string& error);

 private:
  struct Impl;
  explicit LiveWindow(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> m_impl;
};

}  // namespace gmr27
