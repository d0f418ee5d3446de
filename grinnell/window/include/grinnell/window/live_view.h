#pragma once
// The live view: a device's video output in a window, shown as the words arrive, and the
// operator's keys turned into words for that device (operator_keys.h).
//
// A host loop (the device server, a paced replay, a render) calls service() between the words
// it feeds the device and show() where a box begins. Keys wait in a queue until their words can
// go without breaking the host's stream: not while the byte unpacker expects data words, and
// not while a host's readback is pending.
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <ostream>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <grinnell/device/device.h>
#include <grinnell/protocol/word_sink.h>
#include <grinnell/window/operator_keys.h>
#include <grinnell/window/window.h>

namespace grinnell::window {

class LiveView {
 public:
  // Opens the window for `device` (its whole displayed frame). Nothing, with `error`, when
  // there is no display. Key reports go to `console` (the key list, what each key did).
  static std::unique_ptr<LiveView> open(device::Device& device, const WindowOptions& options,
                                        std::ostream& console, std::string& error);

  // Handles the window's events and the keys that can go now, and shows the video output when
  // the device changed and a sixtieth of a second has passed since it was last shown.
  // `hostReading`: a host is connected whose readback may be pending.
  void service(bool hostReading = true);
  // Shows the video output now.
  void show();
  // Waits up to `seconds`, handling events and keys (for pacing), then shows what changed.
  void waitFor(double seconds, bool hostReading = true);

  // A key as if it were pressed: queued, then sent by service().
  void press(const OperatorKey& key);
  // Where Space and N go (a run's gate, cli/run_gate.h), and Shift+Right while the handler takes
  // it as a step (it returns whether it took the key; otherwise Shift+Right pans). Without a
  // handler Space and N do nothing.
  void setRunKeys(std::function<bool(OperatorAction)> handler) { m_runKeys = std::move(handler); }

  // Where the host's picture is: the first zoom centres on its middle when cursor 1 is hidden
  // (default: the middle of the displayed frame).
  void setPictureCentre(const ZoomCentre& centre) { m_centre = centre; }
  // What S does with the video output (before window scaling): the host writes it and returns
  // what to print (the path written, or why not). Without a handler S says it cannot.
  void setSnapshotHandler(std::function<std::string(const device::VideoFrame&)> handler) {
    m_snapshot = std::move(handler);
  }

  // The title names what is shown and its state: "NAME - box K/N", "NAME - paused",
  // "NAME - done".
  void setName(const std::string& name, int boxes = 0);
  void boxShown();  // one more box has arrived (the title's K)
  void done();      // the picture is finished
  // The run's gate paused or resumed the arrival of boxes (cli/run_gate.h); a new name keeps it.
  void setPaused(bool paused);
  // The title as the state stands ("NAME - done", "NAME - paused", "NAME - box K/N", or NAME
  // alone before the first box).
  std::string title() const;
  // Escape was pressed or the window was closed.
  bool quit() const;

  Window& window() { return *m_window; }
  device::Device& device() { return m_device; }
  // Every word the keys sent, in order (for tests and the console).
  const std::vector<protocol::Word>& keyWords() const { return m_keyWords; }

 private:
  LiveView(device::Device& device, std::unique_ptr<Window> window, std::ostream& console);
  void runKeys(bool hostReading);
  void runKey(const OperatorKey& key);
  std::uint64_t generation() const;

  device::Device& m_device;
  std::unique_ptr<Window> m_window;
  std::ostream& m_console;
  device::VideoFrame m_frame;
  std::deque<OperatorKey> m_keys;
  std::vector<protocol::Word> m_keyWords;
  std::function<bool(OperatorAction)> m_runKeys;
  bool m_quit = false;
  bool m_toldWaiting = false;
  ZoomCentre m_centre;
  std::function<std::string(const device::VideoFrame&)> m_snapshot;
  std::string m_name;
  int m_boxes = 0, m_shownBoxes = 0;
  bool m_done = false;
  bool m_paused = false;
  std::uint64_t m_shown = ~std::uint64_t(0);
  std::chrono::steady_clock::time_point m_lastShow{};
};

// A sink to put beside the device in a tee (after it): it shows the device's picture at every
// box mark and serves the window's events as the words go by.
class LiveViewSink : public protocol::WordSink {
 public:
  explicit LiveViewSink(LiveView& view) : m_view(view) {}
  using protocol::WordSink::write;
  void write(std::span<const protocol::Word>) override { m_view.service(); }
  void mark(const protocol::BoxMark&) override {
    m_view.boxShown();
    m_view.show();
  }

 private:
  LiveView& m_view;
};

}  // namespace grinnell::window
