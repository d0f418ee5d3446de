#include "device_route.h"

#include <algorithm>
#include <chrono>  // iwyu maps std::chrono to libstdc++'s bits/chrono.h
#include <functional>
#include <iostream>
#include <thread>

#include <cli/stop_signals.h>
#include <grinnell/link/link_sink.h>
#ifdef GRINNELL_HAVE_WINDOW
#include <grinnell/window/live_view.h>
#include <imageio/snapshot.h>
#endif

#include "commands.h"

namespace tempus::app {

struct DeviceRoute::Parts {
  std::unique_ptr<grinnell::link::LinkSink> link;
#ifdef GRINNELL_HAVE_WINDOW
  std::unique_ptr<grinnell::window::LiveView> view;
  std::unique_ptr<grinnell::window::LiveViewSink> viewSink;
#endif
};

bool checkDeviceRoute(const std::string& device, bool window, std::string& error) {
  if (device == "local") return true;
  std::string path;
  if (!grinnell::link::parseLinkAddress(device, path, error)) {
    error = "--device: " + error + " or local";
    return false;
  }
  if (window) {
    error = "--window shows the device in this process; with --device " + device +
            " the picture is on the server (gmr27 serve --window shows it there)";
    return false;
  }
  return true;
}

DeviceRoute::DeviceRoute() : m_parts(std::make_unique<Parts>()) {}
DeviceRoute::~DeviceRoute() = default;

bool DeviceRoute::open(const std::string& device, bool window, grinnell::device::Device& local,
                       DeviceLayout layout, std::string& error, int& exitCode) {
  if (grinnell::link::isLinkAddress(device)) {
    grinnell::link::LinkOptions options;
    options.onWaiting = [](const std::string& text) {
      std::cerr << "tempus: waiting: " << text << "\n";
    };
    m_parts->link = grinnell::link::LinkSink::connect(device, options, error);
    if (!m_parts->link) {
      exitCode = EXIT_ENVIRONMENT;
      return false;
    }
    // The words are written for one layout; the server's device must have it.
    const std::string remote = m_parts->link->deviceConfig();
    if (remote.substr(0, remote.find(':')) != deviceLayoutName(layout)) {
      error = "the server's device is '" + remote + "', the words are for '" +
              std::string(deviceLayoutName(layout)) + "' (use --config " +
              remote.substr(0, remote.find(':')) + ")";
      exitCode = EXIT_BAD_INPUT;
      return false;
    }
  }
  if (window) {
#ifdef GRINNELL_HAVE_WINDOW
    grinnell::window::WindowOptions options;
    options.title = "tempus";
    options.className = "tempus";
    options.scale = m_scale;
    std::string why;
    m_parts->view = grinnell::window::LiveView::open(local, options, std::cout, why);
    if (m_parts->view) {
      m_parts->viewSink = std::make_unique<grinnell::window::LiveViewSink>(*m_parts->view);
      nameWindow("tempus", 0, 0, 0);
    } else {
      std::cerr << "tempus: warning: " << why << "; rendering without a window\n";
    }
#else
    static_cast<void>(local);
    std::cerr << "tempus: warning: this tempus was built without the window (TEMPUS_WINDOW=OFF); "
                 "rendering without it\n";
#endif
  }
  return true;
}

void DeviceRoute::nameWindow(const std::string& name, int boxes, int width, int height) {
#ifdef GRINNELL_HAVE_WINDOW
  if (!m_parts->view) return;
  m_parts->view->setName(name, boxes);
  if (width > 0 && height > 0)
    m_parts->view->setPictureCentre({unsigned(width / 2), unsigned(height / 2)});
  m_parts->view->setSnapshotHandler([name](const grinnell::device::VideoFrame& frame) {
    return imageio::writeSnapshot(name, frame.width, frame.height, frame.rgb);
  });
#else
  static_cast<void>(name);
  static_cast<void>(boxes);
  static_cast<void>(width);
  static_cast<void>(height);
#endif
}

void DeviceRoute::windowDone() {
#ifdef GRINNELL_HAVE_WINDOW
  if (m_parts->view) m_parts->view->done();
#endif
}

std::vector<grinnell::protocol::WordSink*> DeviceRoute::sinks(grinnell::protocol::WordSink& local,
                                                              grinnell::protocol::WordSink* trace) {
  std::vector<grinnell::protocol::WordSink*> out;
  if (m_parts->link) out.push_back(m_parts->link.get());
  out.push_back(&local);
  if (trace) out.push_back(trace);
#ifdef GRINNELL_HAVE_WINDOW
  if (m_parts->viewSink) out.push_back(m_parts->viewSink.get());
#endif
  return out;
}

bool DeviceRoute::finish(std::string& error) {
#ifdef GRINNELL_HAVE_WINDOW
  windowDone();
  if (m_parts->view) m_parts->view->show();
#endif
  return !m_parts->link || m_parts->link->finish(error);
}

void DeviceRoute::hold(double seconds) {
#ifdef GRINNELL_HAVE_WINDOW
  if (!m_parts->view) return;
  const auto start = std::chrono::steady_clock::now();
  while (!m_parts->view->quit() && cli::stopSignal() == 0) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (seconds >= 0.0 && elapsed >= seconds) break;
    m_parts->view->waitFor(seconds >= 0.0 ? std::min(0.05, seconds - elapsed) : 0.05, false);
  }
#else
  static_cast<void>(seconds);
#endif
}

void DeviceRoute::wait(double seconds) {
  if (!(seconds > 0.0)) return;
#ifdef GRINNELL_HAVE_WINDOW
  if (windowOpen()) {
    m_parts->view->waitFor(seconds);
    return;
  }
#endif
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
}

bool DeviceRoute::windowQuit() const {
#ifdef GRINNELL_HAVE_WINDOW
  return m_parts->view && m_parts->view->quit();
#else
  return false;
#endif
}

void DeviceRoute::serve(double seconds) {
#ifdef GRINNELL_HAVE_WINDOW
  if (windowOpen()) {
    if (seconds > 0.0) {
      m_parts->view->waitFor(seconds);
    } else {
      m_parts->view->service();
    }
    return;
  }
#endif
  if (seconds > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
}

cli::RunGate DeviceRoute::runGate(cli::Progress& progress) {
  return cli::RunGate(
      "tempus", [this](double s) { serve(s); }, [this] { return windowQuit(); }, &progress);
}

void DeviceRoute::setRunKeys(cli::RunGate& gate) {
#ifdef GRINNELL_HAVE_WINDOW
  if (!m_parts->view) return;
  grinnell::window::LiveView* view = m_parts->view.get();
  gate.onPauseChange([view](bool paused) { view->setPaused(paused); });
  view->setPaused(gate.paused());
  view->setRunKeys([&gate](grinnell::window::OperatorAction action) {
    if (action == grinnell::window::OperatorAction::Pause) {
      gate.pauseKey();
      return true;
    }
    return gate.stepKey();
  });
#else
  static_cast<void>(gate);
#endif
}

bool DeviceRoute::windowOpen() const {
#ifdef GRINNELL_HAVE_WINDOW
  return m_parts->view && !m_parts->view->quit();
#else
  return false;
#endif
}

}  // namespace tempus::app
