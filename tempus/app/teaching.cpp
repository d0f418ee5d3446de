#include "teaching.h"

#include <algorithm>
#include <chrono>  // iwyu maps std::chrono to libstdc++'s bits/chrono.h
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <system_error>
#include <thread>

#include <tempus/teaching/box_overlay.h>
#include <tempus/teaching/box_stats.h>
#include <tempus/teaching/teaching_views.h>
#include <tempus/teaching/volume_wireframe.h>

#include "device_output.h"

namespace tempus::app {

namespace {

bool sleepFor(double seconds) {
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  return true;
}

}  // namespace

std::string framePath(const std::string& dir, int index, int total) {
  const std::size_t digits =
      std::max<std::size_t>(4, std::to_string(std::max(0, total - 1)).size());
  std::string number = std::to_string(index);
  number.insert(0, digits - std::min(digits, number.size()), '0');
  return (std::filesystem::path(dir) / ("frame-" + number + ".png")).string();
}

std::string frameListPath(const std::string& dir) {
  return dir.empty() ? std::string() : (std::filesystem::path(dir) / "frames.txt").string();
}

bool TeachingPlan::active() const {
  return pace.kind != Pace::Kind::None || args.outlines || !args.frames.empty() ||
         !args.gif.empty() || view.has_value() || !volumes.empty() || model;
}

FrameOptions TeachingPlan::frameOptions() const {
  FrameOptions o;
  o.keepSolids = !volumes.empty();
  return o;
}

bool planTeaching(const TeachingArgs& args, TeachingPlan& plan, std::string& error) {
  plan.args = args;
  if (!parsePace(args.pace, plan.pace, error)) return false;
  if (!args.view.empty()) {
    ViewSpec spec;
    if (!parseViewSpec(args.view, spec, error)) return false;
    plan.view = spec;
  }
  if (!args.volumes.empty()) {
    if (!parseVolumesSpec(args.volumes, plan.volumes, error)) return false;
  }
  return true;
}

TeachingSession::TeachingSession(const TeachingPlan& plan, const Scene& scene,
                                 const FrameGeometry& geometry)
    : m_plan(plan), m_scene(scene), m_geometry(geometry), m_wait(sleepFor) {}

bool TeachingSession::bind(bool throughDevice, BoxWriterOptions& writer, std::string& error,
                           int& exitCode) {
  exitCode = 2;
  const TeachingArgs& a = m_plan.args;
  const bool drawing =
      a.outlines || !a.frames.empty() || !a.gif.empty() || m_plan.view || !m_plan.volumes.empty();
  if (drawing && !throughDevice) {
    error = "--outlines, --frames, --gif, --view and --volumes need the device, and a " +
            std::to_string(m_scene.width) + "x" + std::to_string(m_scene.height) +
            " image is larger than its 512 x 512 memory";
    return false;
  }
  if (!a.gif.empty() && m_scene.boxCount() > MAX_GIF_FRAMES) {
    error = "--gif keeps at most " + std::to_string(MAX_GIF_FRAMES) + " boxes and this frame has " +
            std::to_string(m_scene.boxCount()) + " (use a larger --box)";
    return false;
  }
  if (m_plan.view) {
    m_coder = attachViewCoder(*m_plan.view, m_scene, m_geometry, writer, error);
    if (!m_coder) return false;
  }
  if (!m_plan.volumes.empty()) {
    auto wireframe = volumesWireframe(m_scene, m_geometry, m_plan.volumes, error);
    if (!wireframe) return false;
    m_wireframe = std::move(*wireframe);
    if (m_wireframe.empty()) {
      std::cerr << "tempus: note: --volumes " << a.volumes
                << ": no edge of the volume is in view\n";
    }
  }
  if (!a.frames.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.frames, ec);
    if (ec || !std::filesystem::is_directory(a.frames)) {
      error = "cannot make the frames directory '" + a.frames +
              "': " + (ec ? ec.message() : "not a directory");
      exitCode = 1;
      return false;
    }
  }
  m_writer = writer;
  return true;
}

void TeachingSession::attach(BoxSink& writer, grinnell::protocol::WordSink& words,
                             const grinnell::device::Device& device,
                             std::function<bool(double)> wait) {
  m_inner = &writer;
  m_words = &words;
  m_device = &device;
  if (wait) m_wait = std::move(wait);
}

void TeachingSession::beginFrame(const Scene& scene, const std::vector<BoxPlace>& order) {
  m_total = int(order.size());
  m_delivered = 0;
  m_model = VaxFrameModel{};
  if (m_plan.model || m_plan.pace.kind == Pace::Kind::Vax)
    m_model.begin(m_scene, m_geometry, m_writer);
  m_inner->beginFrame(scene, order);
}

void TeachingSession::deliver(const BoxPlace& place, const BufferBox& box) {
  const int w = place.rect.x1 - place.rect.x0, h = place.rect.y1 - place.rect.y0;
  const std::vector<grinnell::protocol::Word> outline =
      m_plan.args.outlines ? boxOutlineWords(place, m_scene.height, m_writer.layout)
                           : std::vector<grinnell::protocol::Word>{};
  double wait = m_plan.pace.kind == Pace::Kind::Seconds ? m_plan.pace.seconds : 0.0;
  if (m_plan.model || m_plan.pace.kind == Pace::Kind::Vax) {
    BoxStats stats = countBoxOperations(m_scene, m_geometry, box);
    stats.words = BoxWriter::boxWords(w, h, m_writer) + outline.size();
    // Box 0 also waits for the frame's set-up and the prologue.
    const double seconds = m_model.add(stats, m_delivered == 0);
    if (m_plan.pace.kind == Pace::Kind::Vax) wait = seconds * m_plan.pace.scale;
  }
  if (wait > 0.0 && !m_wait(wait))
    return;  // the run was stopped during the wait: the box does not go
  m_inner->deliver(place, box);
  if (!outline.empty()) m_words->write(outline);
  ++m_delivered;
  if (!m_plan.args.frames.empty() || !m_plan.args.gif.empty()) {
    record();
    const PixelRect& r = place.rect;
    char line[160];
    std::snprintf(line, sizeof line, "box %d: x %d y %d w %d h %d", place.index, r.x0, r.y0, w, h);
    m_frameLines.push_back(line);
  }
}

void TeachingSession::record() {
  imageio::Image frame = videoWindow(*m_device, m_scene.width, m_scene.height);
  if (!m_plan.args.frames.empty() && m_error.empty()) {
    // Each frame is committed as it is made; after a failure no later frame is written.
    std::string error;
    if (imageio::writeImage(framePath(m_plan.args.frames, m_delivered - 1, m_total), frame,
                            error)) {
      ++m_framesWritten;
    } else {
      m_error = error;
    }
  }
  if (!m_plan.args.gif.empty()) m_gif.push_back(std::move(frame));
}

void TeachingSession::endFrame() {
  // The wireframes after the last box, before the writer's epilogue (a zoom), so a zoomed view
  // magnifies them with the picture.
  if (!m_wireframe.empty() && m_words) m_words->write(segmentWords(m_wireframe, m_writer.layout));
  m_inner->endFrame();
}

bool TeachingSession::finish(fileio::OutputFile* frameList, fileio::OutputFile* gif,
                             std::string& error) {
  if (!m_error.empty()) {
    error = m_error;
    return false;
  }
  if (frameList) {
    // frames.txt: frame k is the video output after the k-th box to arrive; this names the box.
    for (std::size_t k = 0; k < m_frameLines.size(); ++k) {
      frameList->write("frame " + std::to_string(k) + ": " + m_frameLines[k] + "\n");
    }
    if (!frameList->complete(error)) return false;
  }
  if (gif) {
    const int delay = m_plan.pace.kind == Pace::Kind::Seconds
                          ? int(std::clamp(std::lround(m_plan.pace.seconds * 100.0), 2L, 65535L))
                          : 10;
    // The finished picture (with any wireframe and zoom) held for about a second and a half.
    const imageio::Image last = videoWindow(*m_device, m_scene.width, m_scene.height);
    for (int k = std::max(1, 150 / delay); k > 0; --k) m_gif.push_back(last);
    if (!imageio::writeGif(*gif, m_gif, delay, error, m_gifFrame)) return false;
  }
  return true;
}

std::string TeachingSession::modelSummary() const {
  return vaxModelSummary(m_model.frame(), m_delivered);
}

}  // namespace tempus::app
