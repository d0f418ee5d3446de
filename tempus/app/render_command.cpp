// tempus render, in the order the run goes: the command line checked, the scene read and fitted
// to the device, the outputs and the device's route made, the sinks assembled, the frame
// rendered, the legend and notes said, everything committed, then the window's afterlife. Each
// phase is a method of RenderRun that returns false on failure, after saying why with fail() or
// stopped(); runRender prints that line and returns its exit code, in one place.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <cli/progress.h>
#include <cli/run_gate.h>
#include <cli/stop_signals.h>
#include <grinnell/device/device_sink.h>
#include <grinnell/trace/trace_writer.h>
#include <imageio/image_io.h>
#include <tempus/teaching/box_overlay.h>
#include <tempus/box_writer.h>
#include <tempus/frame_geometry.h>
#include <tempus/frame_sinks.h>
#include <tempus/index_coder.h>
#include <tempus/open_surfaces.h>
#include <tempus/renderer.h>

#include "commands.h"
#include "cursor_inspect.h"
#include "device_output.h"
#include "device_route.h"
#include "file_metadata.h"
#include "render_outputs.h"
#include "stream_sinks.h"
#include "teaching.h"

namespace tempus::app {

namespace {

int hardwareThreads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : int(n);
}

std::string defaultOutput(const std::string& scene) {
  return std::filesystem::path(scene).stem().string() + ".png";
}

imageio::ChannelImage toChannelImage(const RecordsSink& records) {
  imageio::ChannelImage img;
  img.width = records.width();
  img.height = records.height();
  for (const RecordChannel& c : records.channels()) {
    imageio::Channel ch;
    ch.name = c.name;
    ch.type = c.isUint ? imageio::Channel::Type::Uint : imageio::Channel::Type::Float;
    ch.floats = c.floats;
    ch.uints = c.uints;
    img.channels.push_back(std::move(ch));
  }
  return img;
}

// The legend as a table: each index, its colour (the palette's codes) and what it means.
void printLegend(std::ostream& out, const std::string& view, const IndexCoder& coder,
                 const std::vector<LegendEntry>& legend) {
  out << "legend of --view " << view << ":\n";
  char line[64];
  for (const LegendEntry& e : legend) {
    const PaletteColour c =
        e.index < coder.palette().size() ? coder.palette()[e.index] : PaletteColour{};
    std::snprintf(line, sizeof line, "  index %4u  colour %3u %3u %3u  ", e.index, unsigned(c.r),
                  unsigned(c.g), unsigned(c.b));
    out << line << e.label << "\n";
  }
  out << std::flush;
}

// One run of tempus render. The members are declared in the order the run makes them, so they
// are destroyed in the reverse order (the outputs, which name the frames a failed run keeps,
// after the device and its route).
class RenderRun {
 public:
  explicit RenderRun(const RenderArgs& args) : m_args(args) {}

  // The run, phase by phase; the exit code, with the failure's line printed once.
  int run() {
    const bool done = planArguments() && readScene() && fitDevice() && makeOutputs() &&
                      openRoute() && assembleSinks() && startGate() && renderBoxes() &&
                      sayLegendAndNotes() && commit();
    if (done) afterCommit();
    if (!m_line.empty()) std::cerr << "tempus: " << m_line << "\n";
    return m_code;
  }

 private:
  // A phase failed with `error` ("tempus: error: ..."), or with nothing more to print (an empty
  // `error`: the helper that failed said why).
  bool fail(int code, const std::string& error) {
    m_code = code;
    m_line = error.empty() ? std::string() : "error: " + error;
    return false;
  }
  // The run was stopped (Escape, SIGINT, SIGTERM): its line, and nothing is committed.
  bool stopped(const std::string& when) {
    m_progress->clear();
    m_code = m_gate->stopExitCode();
    m_line = m_gate->stopLine() + when + "; nothing written";
    return false;
  }

  bool planArguments();
  bool planDevice();
  bool readScene();
  bool fitDevice();
  bool makeOutputs();
  bool openRoute();
  bool assembleSinks();
  bool startGate();
  void attachTeaching();
  bool renderBoxes();
  bool sayLegendAndNotes();
  bool commit();
  bool commitFiles(std::string& error);
  void afterCommit();
  void inspectPicks();

  const RenderArgs& m_args;
  int m_code = EXIT_OK;
  std::string m_line;  // what runRender prints after "tempus: ", when not empty

  SceneOverrides m_overrides;
  BoxWriterOptions m_writer;
  bool m_nonDefaultDevice = false;  // a device option other than its default was asked for
  TeachingPlan m_teaching;
  surfsup::SymbolTable m_table;
  std::optional<Scene> m_scene;
  bool m_throughDevice = true;
  std::string m_name;    // the scene file's stem
  std::string m_output;  // the image file; empty: none
  std::optional<FrameGeometry> m_geometry;
  std::optional<TeachingSession> m_session;
  RenderOutputs m_outputs;
  std::unique_ptr<grinnell::trace::TraceWriter> m_trace;
  std::optional<grinnell::device::Device> m_device;
  std::uint64_t m_events = 0;
  std::string m_firstEvent;
  std::optional<grinnell::device::DeviceSink> m_deviceSink;
  DeviceRoute m_route;
  std::optional<WordTee> m_words;
  std::optional<BoxWriter> m_boxWriter;
  imageio::Metadata m_pictureMetadata, m_recordsMetadata;
  StreamImageSink m_streamImage;
  StreamRecordsSink m_streamRecords;
  RecordsSink m_records;
  std::vector<BoxSink*> m_sinks;
  std::optional<cli::Progress> m_progress;
  std::optional<cli::RunGate> m_gate;
  std::optional<OpenSurfaceWatch> m_openSurfaces;
  std::vector<LegendEntry> m_legend;
};

// The options checked before the scene is read.
bool RenderRun::planArguments() {
  if (!parseSize(m_args.size, m_overrides) || !parseBox(m_args.box, m_overrides))
    return fail(EXIT_BAD_INPUT, "");
  if (m_args.noShadows) m_overrides.shadows = false;
  m_overrides.seed = m_args.seed;
  if (!planDevice()) return false;
  std::string error;
  if (!planTeaching(m_args.teaching, m_teaching, error)) return fail(EXIT_BAD_INPUT, error);
  if (m_args.inspect && !m_args.window) return fail(EXIT_BAD_INPUT, "--inspect needs --window");
  if (m_args.paused && !m_args.window) return fail(EXIT_BAD_INPUT, "--paused needs --window");
  if (m_args.teaching.legend && m_args.teaching.view.empty()) {
    return fail(EXIT_BAD_INPUT, "--legend needs --view (it is the view's legend)");
  }
  return true;
}

// What the device path needs from the command line.
bool RenderRun::planDevice() {
  std::string error;
  if (!checkDeviceRoute(m_args.device, m_args.window, error)) return fail(EXIT_BAD_INPUT, error);
  m_writer.layout = m_args.config;
  m_writer.colourMap = m_args.lut;
  if (m_args.unpacker) m_writer.encoding = BoxEncoding::ByteUnpacker;
  m_nonDefaultDevice = m_writer.layout != DeviceLayout::Default ||
                       m_writer.colourMap != ColourMapKind::Identity || m_args.unpacker ||
                       !m_args.trace.empty() || m_args.device != "local" || m_args.window;
  return true;
}

bool RenderRun::readScene() {
  m_scene = loadScene(m_args.scene, m_overrides, &m_table, &m_args.edits);
  if (!m_scene) return fail(EXIT_BAD_INPUT, "");
  m_name = std::filesystem::path(m_args.scene).stem().string();
  // A zoomed view (options zoom, zoom-x, zoom-y) is set on the zoom/pan card after the last box.
  m_writer.zoom = displayZoom(m_table);
  return true;
}

// FIDELITY: an image wider or taller than the 512 x 512 refresh memory cannot go through the
// device; it is coded by the same encode8 and written directly (docs/renderer.md, "Screen
// conventions").
bool RenderRun::fitDevice() {
  const Scene& scene = *m_scene;
  m_throughDevice = scene.width <= DEVICE_SIDE && scene.height <= DEVICE_SIDE;
  const std::string larger = "a " + std::to_string(scene.width) + "x" +
                             std::to_string(scene.height) +
                             " image is larger than the device's 512 x 512 memory";
  if (m_throughDevice) {
    const auto refusal = boxWriterRefusal(scene.width, scene.height, m_writer);
    return refusal ? fail(EXIT_BAD_INPUT, *refusal) : true;
  }
  if (m_nonDefaultDevice) {
    return fail(
        EXIT_BAD_INPUT,
        larger +
            ", so --config, --lut, --unpacker, --trace, --device and --window cannot apply to it");
  }
  if (m_writer.zoom.factor != 1) {
    return fail(EXIT_BAD_INPUT, larger + ", so the scene's zoom (option zoom) cannot apply to it");
  }
  std::cerr << "tempus: note: " << larger << "; it bypasses the device\n";
  return true;
}

// The teaching session and every output, made before the render so that an unwritable path
// fails at once; all are committed together after it (render_outputs.h).
bool RenderRun::makeOutputs() {
  // Without -o: <scene>.png, except with --window, where the user only asked to look.
  m_output = !m_args.output.empty() ? m_args.output
             : m_args.window        ? ""
                                    : defaultOutput(m_args.scene);
  if (refuseSameFiles(m_args, m_output, m_table, m_scene->boxCount()))
    return fail(EXIT_BAD_INPUT, "");
  // The geometry before the writer: a teaching view's coder (teaching.h) needs it.
  m_geometry.emplace(prepareFrame(*m_scene, m_teaching.frameOptions()));
  m_session.emplace(m_teaching, *m_scene, *m_geometry);
  std::string error;
  if (int code = EXIT_OK; !m_session->bind(m_throughDevice, m_writer, error, code))
    return fail(code, error);
  if (!m_outputs.create(m_args, m_output, error)) return fail(EXIT_ENVIRONMENT, error);
  m_outputs.keepsFramesOf(*m_session);
  if (m_outputs.trace()) {
    grinnell::trace::TraceHeader header;
    header.config = deviceLayoutName(m_writer.layout);
    header.width = m_scene->width;
    header.height = m_scene->height;
    m_trace = std::make_unique<grinnell::trace::TraceWriter>(*m_outputs.trace(), header);
  }
  return true;
}

// The device in this process, and where its words go besides: a server, a window, the trace.
bool RenderRun::openRoute() {
  m_device.emplace(deviceConfig(m_writer.layout));
  m_device->setEventHandler([this](const grinnell::device::Event& e) {
    if (m_events++ == 0) m_firstEvent = e.str();
  });
  m_deviceSink.emplace(*m_device);
  m_route.setWindowScale(m_args.scale);
  std::string error;
  int code = EXIT_OK;
  if (m_throughDevice &&
      !m_route.open(m_args.device, m_args.window, *m_device, m_writer.layout, error, code)) {
    return fail(code, error);
  }
  m_route.nameWindow(m_name, m_scene->boxCount(), m_scene->width, m_scene->height);
  m_words.emplace(m_route.sinks(*m_deviceSink, m_trace.get()));
  m_boxWriter.emplace(*m_words, m_writer);
  return true;
}

// The boxes' sinks: the box writer, or for a frame too large for the device the image streamed to
// its file box by box (memory stays bounded by the boxes in flight); the records likewise.
bool RenderRun::assembleSinks() {
  m_pictureMetadata =
      videoMetadata(m_args.scene, m_throughDevice, m_writer.layout, m_writer.colourMap);
  m_recordsMetadata = recordsMetadata(m_args.scene, *m_scene, m_table);
  std::string error;
  if (m_throughDevice) {
    m_sinks.push_back(&*m_boxWriter);
  } else {
    if (!m_streamImage.open(m_outputs.image(), *m_scene, m_pictureMetadata, error)) {
      return fail(EXIT_ENVIRONMENT, error);
    }
    m_sinks.push_back(&m_streamImage);
  }
  if (m_args.records.empty()) return true;
  if (m_throughDevice) {
    m_sinks.push_back(&m_records);
  } else {
    if (!m_streamRecords.open(*m_outputs.records(), *m_scene, m_recordsMetadata, error)) {
      return fail(EXIT_ENVIRONMENT, error);
    }
    m_sinks.push_back(&m_streamRecords);
  }
  return true;
}

// Space, N and Escape in the window, SIGINT and SIGTERM: the gate before each box
// (cli/run_gate.h); the progress line leaves paused time out. The signals are caught from here
// on: before, a Ctrl-C (while waiting for a busy server, say) ends the program at once.
bool RenderRun::startGate() {
  cli::catchStopSignals();
  m_progress.emplace("tempus", cli::Progress::modeFor(m_args.quiet));
  m_gate.emplace(m_route.runGate(*m_progress));
  if (m_args.paused) m_gate->startPaused();
  m_route.setRunKeys(*m_gate);
  if (m_teaching.active()) attachTeaching();
  // Open surfaces light passes through are said out loud (a watch that reads the boxes only).
  m_openSurfaces.emplace(*m_scene);
  if (m_openSurfaces->active()) m_sinks.push_back(&*m_openSurfaces);
  return true;
}

// The session around the picture's sink: the pace before each box, the overlay after it.
void RenderRun::attachTeaching() {
  cli::RunGate& gate = *m_gate;
  m_session->attach(*m_sinks.front(), *m_words, *m_device,
                    [&gate](double s) { return gate.pace(s); });
  m_session->onGifFrame([this](int done, int total) {
    if (done == 1) m_progress->begin(m_name + " GIF", total, "frame");
    m_progress->update(done);
    m_route.serve(0.0);
    return !m_gate->stopRequested();
  });
  m_sinks.front() = &*m_session;
}

bool RenderRun::renderBoxes() {
  TeeSink tee(m_sinks);
  RenderOptions options;
  options.threads = m_args.threads > 0 ? m_args.threads : hardwareThreads();
  options.order = m_args.order;
  options.exactRecords = m_teaching.exactRecords();
  cli::RunGate& gate = *m_gate;
  options.proceed = [&gate](int delivered, int) { return gate.beforeBox(delivered); };
  options.progress = [this](int done, int) {
    m_gate->afterBox(done);
    m_progress->update(done);
  };
  m_progress->begin(m_name, m_scene->boxCount(), "box");
  gate.begin(m_name, m_scene->boxCount());
  // A stop before the picture is complete: no output is committed, so none is left.
  return renderFrame(*m_scene, *m_geometry, tee, options) || stopped("");
}

// A view's legend: listed on stdout; drawn through the device's words into the files with
// --legend, else only into the window after the files' picture is taken (afterCommit). Then the
// notes on open surfaces.
bool RenderRun::sayLegendAndNotes() {
  const IndexCoder* coder = m_teaching.active() ? m_session->viewCoder() : nullptr;
  if (coder) m_legend = coder->legend();
  if (coder) printLegend(std::cout, m_args.teaching.view, *coder, m_legend);
  if (!m_legend.empty() && m_throughDevice && m_args.teaching.legend) {
    m_words->write(legendWords(m_legend, m_scene->width, m_scene->height, m_writer.layout));
  }
  surfsup::Diagnostics notes;
  m_openSurfaces->report(notes);
  std::cerr << notes.str();
  return true;
}

bool RenderRun::commit() {
  std::string error;
  if (m_throughDevice && !m_boxWriter->ok()) {
    return fail(EXIT_ENVIRONMENT, "the box writer stopped: " + m_boxWriter->error());
  }
  if (m_throughDevice && !m_route.finish(error)) return fail(EXIT_ENVIRONMENT, error);
  if (m_events > 0) {
    // The writer's words are meant to cause none; say so if they did, but the picture stands.
    std::cerr << "tempus: warning: the device reported " << m_events
              << " event(s); the first: " << m_firstEvent << "\n";
  }
  if (commitFiles(error)) return true;
  if (m_gate->stopRequested()) return stopped(" while its files were being made");
  return fail(EXIT_ENVIRONMENT, error);
}

// Puts the picture, the records, the trace's end and the teaching files into their outputs, then
// commits them all at once, so a failure leaves none of them. Without the device the frame
// bypassed it and its picture and records were streamed. False with `error`.
bool RenderRun::commitFiles(std::string& error) {
  // The teaching files first: a frame that failed during the render is the first error to report.
  if (m_teaching.active() && !m_session->finish(m_outputs.frameList(), m_outputs.gif(), error))
    return false;
  if (m_outputs.hasImage() && m_throughDevice) {
    imageio::Image picture = videoWindow(*m_device, m_scene->width, m_scene->height);
    picture.metadata = m_pictureMetadata;
    if (!imageio::writeImage(m_outputs.image(), picture, error)) return false;
  } else if (m_outputs.hasImage() && !m_streamImage.finish(error)) {
    return false;
  }
  if (m_outputs.records() && m_throughDevice) {
    imageio::ChannelImage channels = toChannelImage(m_records);
    channels.metadata = m_recordsMetadata;
    if (!imageio::writeExr(*m_outputs.records(), channels, error)) return false;
  } else if (m_outputs.records() && !m_streamRecords.finish(error)) {
    return false;
  }
  if (m_trace && !m_trace->finish(error)) return false;
  return m_outputs.commit(error);
}

// The final line, the model's time, then the window: the legend drawn into it, and the picks of
// --inspect or the hold.
void RenderRun::afterCommit() {
  const std::string boxes = std::to_string(m_scene->boxCount()) + " boxes";
  m_progress->finish(m_outputs.any()
                         ? "wrote " + m_outputs.names() + " (" + boxes + ")"
                         : "rendered " + m_name + " (" + boxes + "); nothing written (no -o)");
  if (m_route.windowOpen()) m_gate->complete(true);
  if (m_teaching.pace.kind == Pace::Kind::Vax)
    std::cerr << "tempus: " << m_session->modelSummary() << "\n";
  if (!m_legend.empty() && m_throughDevice && !m_args.teaching.legend && m_route.windowOpen()) {
    grinnell::device::DeviceSink legendSink(*m_device);
    WordTee legendWordsTee(m_route.sinks(legendSink, nullptr));
    legendWordsTee.write(legendWords(m_legend, m_scene->width, m_scene->height, m_writer.layout));
  }
  if (m_args.inspect) {
    inspectPicks();
  } else {
    m_route.hold(m_args.hold);
  }
}

// ENTER in the window prints the record under cursor 1, until Escape. A pick whose ENTER came
// just before Escape is still printed; a stop signal ends the loop.
void RenderRun::inspectPicks() {
  grinnell::device::DeviceSink pickSink(*m_device);
  WordTee pickWords(m_route.sinks(pickSink, nullptr));
  for (bool open = m_route.windowOpen(); open && cli::stopSignal() == 0;) {
    m_route.wait(0.05);
    open = m_route.windowOpen();
    if (const auto pick = readCursorPick(pickWords, *m_device, m_scene->width, m_scene->height)) {
      printPick(std::cout, *pick, *m_scene, *m_geometry, false);
    }
  }
}

}  // namespace

int runRender(const RenderArgs& args) {
  RenderRun run(args);
  return run.run();
}

}  // namespace tempus::app
