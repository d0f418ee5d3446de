#include "live_window.h"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <utility>
#include <vector>

#include <cli/stop_signals.h>
#include <imageio/image_io.h>
#include <imageio/snapshot.h>

#ifdef GRINNELL_HAVE_WINDOW
#include <grinnell/window/live_view.h>
#endif

namespace gmr27 {

#ifdef GRINNELL_HAVE_WINDOW

struct LiveWindow::Impl {
  std::unique_ptr<grinnell::window::LiveView> view;
  std::string name;
};

std::unique_ptr<LiveWindow> LiveWindow::open(grinnell::device::Device& device, int scale,
                                             const std::string& name, std::string& error) {
  grinnell::window::WindowOptions options;
  options.scale = scale;
  options.title = name;
  options.className = "gmr27";
  auto impl = std::make_unique<Impl>();
  impl->name = name;
  impl->view = grinnell::window::LiveView::open(device, options, std::cout, error);
  if (!impl->view) return nullptr;
  impl->view->setSnapshotHandler([](const grinnell::device::VideoFrame& frame) {
    return imageio::writeSnapshot("gmr27", frame.width, frame.height, frame.rgb);
  });
  std::cout << "The window shows the device; press H or ? for the keys, Escape to quit.\n"
            << std::flush;
  return std::unique_ptr<LiveWindow>(new LiveWindow(std::move(impl)));
}

void LiveWindow::service(bool hostReading) { m_impl->view->service(hostReading); }
void LiveWindow::show() { m_impl->view->show(); }
void LiveWindow::setBoxes(int boxes) { m_impl->view->setName(m_impl->name, boxes); }
void LiveWindow::boxArrived() { m_impl->view->boxShown(); }
void LiveWindow::done() { m_impl->view->done(); }
void LiveWindow::waitFor(double seconds, bool hostReading) {
  m_impl->view->waitFor(seconds, hostReading);
}
bool LiveWindow::quit() const { return m_impl->view->quit(); }

void LiveWindow::setRunKeys(cli::RunGate& gate) {
  grinnell::window::LiveView* view = m_impl->view.get();
  gate.onPauseChange([view](bool paused) { view->setPaused(paused); });
  view->setPaused(gate.paused());
  view->setRunKeys([&gate](grinnell::window::OperatorAction action) {
    if (action == grinnell::window::OperatorAction::Pause) {
      gate.pauseKey();
      return true;
    }
    return gate.stepKey();
  });
}

void LiveWindow::hold(double seconds) {
  const auto start = std::chrono::steady_clock::now();
  while (!quit() && cli::stopSignal() == 0) {
    double step = 0.05;
    if (seconds >= 0.0) {
      const double left =
          seconds - std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (left <= 0.0) break;
      step = std::min(step, left);
    }
    m_impl->view->waitFor(step, false);
  }
}

bool LiveWindow::screenshot(fileio::OutputFile& out, std::string& error) {
  const grinnell::device::VideoFrame shot = m_impl->view->window().screenshot();
  imageio::Image image;
  image.width = shot.width;
  image.height = shot.height;
  image.channels = 3;
  image.pixels = shot.rgb;
  return imageio::writeImage(out, image, error);
}

#else

struct LiveWindow::Impl {};

std::unique_ptr<LiveWindow> LiveWindow::open(grinnell::device::Device&, int, const std::string&,
                                             std::string& error) {
  error =
      "this gmr27 was built without the window (TEMPUS_WINDOW=OFF); use -o FILE to write the "
      "picture";
  return nullptr;
}

void LiveWindow::service(bool) {}
void LiveWindow::show() {}
void LiveWindow::setBoxes(int) {}
void LiveWindow::boxArrived() {}
void LiveWindow::done() {}
void LiveWindow::waitFor(double, bool) {}
bool LiveWindow::quit() const { return false; }
void LiveWindow::hold(double) {}
void LiveWindow::setRunKeys(cli::RunGate&) {}
bool LiveWindow::screenshot(fileio::OutputFile&, std::string& error) {
  error = "no window to take a screenshot of";
  return false;
}

#endif

LiveWindow::LiveWindow(std::unique_ptr<Impl> impl) : m_impl(std::move(impl)) {}
LiveWindow::~LiveWindow() = default;

}  // namespace gmr27
