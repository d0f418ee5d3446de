#include "commands.h"

#include "stream_sinks.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include <unistd.h>

#include <cli/progress.h>
#include <cli/run_gate.h>
#include <cli/stop_signals.h>
#include <grinnell/device/device_sink.h>
#include <grinnell/trace/trace_writer.h>
#include <imageio/image_io.h>
#include <surfsup/options.h>
#include <surfsup/reader.h>
#include <tempus/box_writer.h>
#include <tempus/frame_geometry.h>
#include <tempus/frame_sinks.h>
#include <tempus/index_coder.h>
#include <tempus/inspect.h>
#include <tempus/open_surfaces.h>
#include <tempus/renderer.h>
#include <tempus/teaching/box_overlay.h>

#include "cursor_inspect.h"
#include "device_output.h"
#include "device_route.h"
#include "file_metadata.h"
#include "render_outputs.h"
#include "teaching.h"

namespace tempus::app {

namespace {

// Applies the command line's edits to the table read; false with a message on stderr.
bool applyEdits(const SceneEdits& edits, surfsup::SymbolTable& table) {
  for (const std::string& edit : edits.options) {
    const std::size_t eq = edit.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "tempus: error: --option '" << edit << "': expected NAME=VALUE, e.g. fusion=union\n";
      return false;
    }
    const std::string name = edit.substr(0, eq);
    const std::string value = edit.substr(eq + 1);
    const surfsup::OptionSpec* spec = surfsup::findOption(name);
    if (!spec) {
      std::cerr << "tempus: error: --option '" << edit << "': unknown option '" << name
                << "'; expected one of:";
      for (const surfsup::OptionSpec& o : surfsup::optionSpecs()) std::cerr << " " << o.name;
      std::cerr << "\n";
      return false;
    }
    if (const auto problem = surfsup::checkOptionValue(*spec, value)) {
      std::cerr << "tempus: error: --option '" << edit << "': " << *problem << "\n";
      return false;
    }
    auto it = std::find_if(table.options.begin(), table.options.end(),
                           [&](const surfsup::OptionValue& o) { return o.name == name; });
    if (it != table.options.end()) {
      it->value = value;
    } else {
      surfsup::OptionValue added;
      added.name = name;
      added.value = value;
      added.where.file = "--option";
      table.options.push_back(added);
    }
  }
  std::optional<surfsup::Sampling> sampling;
  if (edits.sampling == "random") sampling = surfsup::Sampling::Random;
  else if (edits.sampling == "lattice") sampling = surfsup::Sampling::Lattice;
  else if (edits.sampling == "stratified") sampling = surfsup::Sampling::Stratified;
  else if (!edits.sampling.empty()) {
    std::cerr << "tempus: error: --sampling '" << edits.sampling
              << "': expected random, lattice or stratified\n";
    return false;
  }
  if (edits.points && (*edits.points < 1 || *edits.points > MAX_POINTS_PER_LIGHT)) {
    std::cerr << "tempus: error: --points " << *edits.points << ": expected 1 to " << MAX_POINTS_PER_LIGHT << "\n";
    return false;
  }
  for (surfsup::Light& light : table.lights) {
    if (light.kind != surfsup::LightKind::Distributed) continue;
    if (sampling) light.sampling = *sampling;
    if (edits.points) light.points = *edits.points;
  }
  return true;
}

}  // namespace

std::optional<Scene> loadScene(const std::string& path, const SceneOverrides& overrides,
                               surfsup::SymbolTable* tableOut, const SceneEdits* edits) {
  surfsup::SymbolTable local;
  surfsup::SymbolTable& table = tableOut ? *tableOut : local;
  surfsup::Diagnostics diagnostics;
  const bool ok = surfsup::load(path, table, diagnostics);
  std::optional<Scene> scene;
  if (ok && !diagnostics.hasErrors()) {
    if (edits && !applyEdits(*edits, table)) {
      std::cerr << diagnostics.str();
      return scene;
    }
    scene = buildScene(table, overrides, diagnostics);
  }
  std::cerr << diagnostics.str();
  return scene;
}

namespace {

// A side of --size: decimal digits only, read with an overflow check (never wrapped).
std::optional<long long> sizeSide(std::string_view text) {
  if (text.empty() || text.size() > 18) return std::nullopt;
  long long v = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    v = v * 10 + (c - '0');
  }
  return v;
}

}  // namespace

bool parseSize(const std::string& text, SceneOverrides& overrides) {
  if (text.empty()) return true;
  const std::size_t x = text.find_first_of("xX");
  const auto digitsOnly = [](std::string_view t) {
    return !t.empty() && t.find_first_not_of("0123456789") == std::string_view::npos;
  };
  const std::string_view all(text);
  if (x == std::string::npos || !digitsOnly(all.substr(0, x)) || !digitsOnly(all.substr(x + 1))) {
    std::cerr << "tempus: error: --size '" << text << "': expected WxH, e.g. 512x512\n";
    return false;
  }
  const std::optional<long long> w = sizeSide(all.substr(0, x));
  const std::optional<long long> h = sizeSide(all.substr(x + 1));
  if (!w || !h || *w < 1 || *h < 1 || *w > MAX_RENDER_SIDE || *h > MAX_RENDER_SIDE) {
    std::cerr << "tempus: error: --size " << text << ": each side must be from 1 to " << MAX_RENDER_SIDE << "\n";
    return false;
  }
  overrides.width = int(*w);
  overrides.height = int(*h);
  return true;
}

bool parseBox(const std::optional<int>& box, SceneOverrides& overrides) {
  if (!box) return true;
  if (*box < 1 || *box > MAX_BOX_SIDE) {
    std::cerr << "tempus: error: --box " << *box << ": expected 1 to " << MAX_BOX_SIDE << "\n";
    return false;
  }
  overrides.boxSize = *box;
  return true;
}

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

// Puts the picture, the records, the trace's end and the teaching files into their outputs, then
// commits them all at once, so a failure leaves none of them. A null `device` means the frame
// bypassed it and its picture and records were streamed. False with the error printed.
bool commitRender(RenderOutputs& outputs, const grinnell::device::Device* device, const Scene& scene,
                  const imageio::Metadata& pictureMetadata, const imageio::Metadata& recordsMetadata,
                  StreamImageSink& streamImage, StreamRecordsSink& streamRecords, const RecordsSink& records,
                  grinnell::trace::TraceWriter* trace, TeachingSession* session, const cli::RunGate& gate) {
  // The teaching files first: a frame that failed during the render is the first error to report.
  std::string error;
  bool ok = !session || session->finish(outputs.frameList(), outputs.gif(), error);
  if (ok && outputs.hasImage()) {
    if (device) {
      imageio::Image picture = videoWindow(*device, scene.width, scene.height);
      picture.metadata = pictureMetadata;
      ok = imageio::writeImage(outputs.image(), picture, error);
    } else {
      ok = streamImage.finish(error);
    }
  }
  if (ok && outputs.records()) {
    if (device) {
      imageio::ChannelImage channels = toChannelImage(records);
      channels.metadata = recordsMetadata;
      ok = imageio::writeExr(*outputs.records(), channels, error);
    } else {
      ok = streamRecords.finish(error);
    }
  }
  if (ok && trace) ok = trace->finish(error);
  if (ok) ok = outputs.commit(error);
  if (!ok && !gate.stopRequested()) std::cerr << "tempus: error: " << error << "\n";
  return ok;
}

// What the device path needs from the command line, checked before the scene is read.
struct DevicePlan {
  BoxWriterOptions writer;
  bool nonDefault = false;  // a device option other than its default was asked for
};

bool planDevice(const RenderArgs& args, DevicePlan& plan) {
  std::string error;
  if (!checkDeviceRoute(args.device, args.window, error)) {
    std::cerr << "tempus: error: " << error << "\n";
    return false;
  }
  if (!parseDeviceLayout(args.config, plan.writer.layout)) {
    std::cerr << "tempus: error: --config '" << args.config << "': expected default or maryland\n";
    return false;
  }
  if (!parseColourMapKind(args.lut, plan.writer.colourMap)) {
    std::cerr << "tempus: error: --lut '" << args.lut << "': expected identity, gamma or invert\n";
    return false;
  }
  if (args.unpacker) plan.writer.encoding = BoxEncoding::ByteUnpacker;
  plan.nonDefault = plan.writer.layout != DeviceLayout::Default ||
                    plan.writer.colourMap != ColourMapKind::Identity || args.unpacker ||
                    !args.trace.empty() || args.device != "local" || args.window;
  return true;
}

}  // namespace

namespace {

// The legend as a table: each index, its colour (the palette's codes) and what it means.
void printLegend(std::ostream& out, const std::string& view, const IndexCoder& coder,
                 const std::vector<LegendEntry>& legend) {
  out << "legend of --view " << view << ":\n";
  char line[64];
  for (const LegendEntry& e : legend) {
    const PaletteColour c = e.index < coder.palette().size() ? coder.palette()[e.index] : PaletteColour{};
    std::snprintf(line, sizeof line, "  index %4u  colour %3u %3u %3u  ", e.index, unsigned(c.r), unsigned(c.g),
                  unsigned(c.b));
    out << line << e.label << "\n";
  }
  out << std::flush;
}

}  // namespace

int runRender(const RenderArgs& args) {
  SceneOverrides overrides;
  if (!parseSize(args.size, overrides) || !parseBox(args.box, overrides)) return EXIT_BAD_INPUT;
  if (args.noShadows) overrides.shadows = false;
  overrides.seed = args.seed;
  BoxOrder order;
  if (!parseBoxOrder(args.order, order)) {
    std::cerr << "tempus: error: --order '" << args.order
              << "': expected rows, bottom-up, serpentine, columns or centre-out\n";
    return EXIT_BAD_INPUT;
  }
  DevicePlan plan;
  if (!planDevice(args, plan)) return EXIT_BAD_INPUT;
  TeachingPlan teaching;
  std::string error;
  if (!planTeaching(args.teaching, teaching, error) || (args.inspect && !args.window) ||
      (args.paused && !args.window)) {
    std::cerr << "tempus: error: "
              << (!error.empty() ? error : args.inspect && !args.window ? "--inspect needs --window" : "--paused needs --window")
              << "\n";
    return EXIT_BAD_INPUT;
  }
  if (args.teaching.legend && args.teaching.view.empty()) {
    std::cerr << "tempus: error: --legend needs --view (it is the view's legend)\n";
    return EXIT_BAD_INPUT;
  }
  surfsup::SymbolTable table;
  auto scene = loadScene(args.scene, overrides, &table, &args.edits);
  if (!scene) return EXIT_BAD_INPUT;
  // A zoomed view (options zoom, zoom-x, zoom-y) is set on the zoom/pan card after the last box.
  plan.writer.zoom = displayZoom(table);

  // FIDELITY: an image wider or taller than the 512 x 512 refresh memory cannot go through the
  // device; it is coded by the same encode8 and written directly (docs/renderer.md, "Screen
  // conventions").
  const bool throughDevice = scene->width <= DEVICE_SIDE && scene->height <= DEVICE_SIDE;
  if (!throughDevice) {
    if (plan.nonDefault) {
      std::cerr << "tempus: error: a " << scene->width << "x" << scene->height
                << " image is larger than the device's 512 x 512 memory, so --config, --lut, "
                   "--unpacker, --trace, --device and --window cannot apply to it\n";
      return EXIT_BAD_INPUT;
    }
    if (plan.writer.zoom.factor != 1) {
      std::cerr << "tempus: error: a " << scene->width << "x" << scene->height
                << " image is larger than the device's 512 x 512 memory, so the scene's zoom "
                   "(option zoom) cannot apply to it\n";
      return EXIT_BAD_INPUT;
    }
    std::cerr << "tempus: note: a " << scene->width << "x" << scene->height
              << " image is larger than the device's 512 x 512 memory; it bypasses the device\n";
  } else if (const auto refusal = boxWriterRefusal(scene->width, scene->height, plan.writer)) {
    std::cerr << "tempus: error: " << *refusal << "\n";
    return EXIT_BAD_INPUT;
  }

  // Without -o: <scene>.png, except with --window, where the user only asked to look.
  const std::string output = !args.output.empty() ? args.output : args.window ? "" : defaultOutput(args.scene);
  if (refuseSameFiles(args, output, table, scene->boxCount())) return EXIT_BAD_INPUT;
  // The geometry before the writer: a teaching view's coder (teaching.h) needs it.
  const FrameGeometry geometry = prepareFrame(*scene, teaching.frameOptions());
  TeachingSession session(teaching, *scene, geometry);
  if (int code = EXIT_OK; !session.bind(throughDevice, plan.writer, error, code)) {
    std::cerr << "tempus: error: " << error << "\n";
    return code;
  }
  // Every output is created before the render, so an unwritable path fails at once; all are
  // committed together after it (render_outputs.h).
  RenderOutputs outputs;
  if (!outputs.create(args, output, error)) {
    std::cerr << "tempus: error: " << error << "\n";
    return EXIT_ENVIRONMENT;
  }
  outputs.keepsFramesOf(session);
  std::unique_ptr<grinnell::trace::TraceWriter> trace;
  if (outputs.trace()) {
    grinnell::trace::TraceHeader header;
    header.config = deviceLayoutName(plan.writer.layout);
    header.width = scene->width;
    header.height = scene->height;
    trace = std::make_unique<grinnell::trace::TraceWriter>(*outputs.trace(), header);
  }

  grinnell::device::Device device(deviceConfig(plan.writer.layout));
  std::uint64_t events = 0;
  std::string firstEvent;
  device.setEventHandler([&](const grinnell::device::Event& e) {
    if (events++ == 0) firstEvent = e.str();
  });
  grinnell::device::DeviceSink deviceSink(device);
  DeviceRoute route;
  int routeExit = EXIT_OK;
  route.setWindowScale(args.scale);
  if (throughDevice && !route.open(args.device, args.window, device, plan.writer.layout, error, routeExit)) {
    std::cerr << "tempus: error: " << error << "\n";
    return routeExit;
  }
  route.nameWindow(std::filesystem::path(args.scene).stem().string(), scene->boxCount(), scene->width,
                   scene->height);
  WordTee words(route.sinks(deviceSink, trace.get()));
  BoxWriter writer(words, plan.writer);

  // A frame too large for the device streams to its files box by box, so memory stays bounded by
  // the boxes in flight; the records of a large frame stream too.
  const imageio::Metadata pictureMetadata =
      videoMetadata(args.scene, throughDevice, plan.writer.layout, plan.writer.colourMap);
  const imageio::Metadata recordsMeta = recordsMetadata(args.scene, *scene, table);
  StreamImageSink streamImage;
  StreamRecordsSink streamRecords;
  RecordsSink records;
  std::vector<BoxSink*> sinks;
  if (throughDevice) {
    sinks.push_back(&writer);
  } else {
    if (!streamImage.open(outputs.image(), *scene, pictureMetadata, error)) {
      std::cerr << "tempus: error: " << error << "\n";
      return EXIT_ENVIRONMENT;
    }
    sinks.push_back(&streamImage);
  }
  if (!args.records.empty()) {
    if (throughDevice) {
      sinks.push_back(&records);
    } else {
      if (!streamRecords.open(*outputs.records(), *scene, recordsMeta, error)) {
        std::cerr << "tempus: error: " << error << "\n";
        return EXIT_ENVIRONMENT;
      }
      sinks.push_back(&streamRecords);
    }
  }
  // Space, N and Escape in the window, SIGINT and SIGTERM: the gate before each box
  // (cli/run_gate.h); the progress line leaves paused time out. The signals are caught from here
  // on: before, a Ctrl-C (while waiting for a busy server, say) ends the program at once.
  cli::catchStopSignals();
  cli::Progress progress("tempus", cli::Progress::modeFor(args.quiet));
  cli::RunGate gate = route.runGate(progress);
  if (args.paused) gate.startPaused();
  route.setRunKeys(gate);
  const std::string name = std::filesystem::path(args.scene).stem().string();
  if (teaching.active()) {
    // The session around the picture's sink: the pace before each box, the overlay after it.
    session.attach(*sinks.front(), words, device, [&gate](double s) { return gate.pace(s); });
    session.onGifFrame([&](int done, int total) {
      if (done == 1) progress.begin(name + " GIF", total, "frame");
      progress.update(done);
      route.serve(0.0);
      return !gate.stopRequested();
    });
    sinks.front() = &session;
  }
  // Open surfaces light passes through are said out loud (a watch that reads the boxes only).
  OpenSurfaceWatch openSurfaces(*scene);
  if (openSurfaces.active()) sinks.push_back(&openSurfaces);
  TeeSink tee(sinks);
  RenderOptions options;
  options.threads = args.threads > 0 ? args.threads : hardwareThreads();
  options.order = order;
  options.exactRecords = teaching.exactRecords();
  options.proceed = [&gate](int delivered, int) { return gate.beforeBox(delivered); };
  options.progress = [&](int done, int) {
    gate.afterBox(done);
    progress.update(done);
  };
  progress.begin(name, scene->boxCount(), "box");
  gate.begin(name, scene->boxCount());
  if (!renderFrame(*scene, geometry, tee, options)) {
    // A stop before the picture is complete: no output is committed, so none is left.
    progress.clear();
    std::cerr << "tempus: " << gate.stopLine() << "; nothing written\n";
    return gate.stopExitCode();
  }
  // A view's legend: listed on stdout; drawn through the device's words into the files with
  // --legend, else only into the window after the files' picture is taken (below).
  const IndexCoder* coder = teaching.active() ? session.viewCoder() : nullptr;
  const std::vector<LegendEntry> legend = coder ? coder->legend() : std::vector<LegendEntry>{};
  if (coder) printLegend(std::cout, args.teaching.view, *coder, legend);
  if (!legend.empty() && throughDevice && args.teaching.legend) {
    words.write(legendWords(legend, scene->width, scene->height, plan.writer.layout));
  }
  surfsup::Diagnostics notes;
  openSurfaces.report(notes);
  std::cerr << notes.str();

  if (throughDevice && !writer.ok()) {
    std::cerr << "tempus: error: the box writer stopped: " << writer.error() << "\n";
    return EXIT_ENVIRONMENT;
  }
  if (throughDevice && !route.finish(error)) {
    std::cerr << "tempus: error: " << error << "\n";
    return EXIT_ENVIRONMENT;
  }
  if (events > 0) {
    // The writer's words are meant to cause none; say so if they did, but the picture stands.
    std::cerr << "tempus: warning: the device reported " << events << " event(s); the first: "
              << firstEvent << "\n";
  }
  if (!commitRender(outputs, throughDevice ? &device : nullptr, *scene, pictureMetadata, recordsMeta, streamImage,
                    streamRecords, records, trace.get(), teaching.active() ? &session : nullptr, gate)) {
    if (gate.stopRequested()) {
      progress.clear();
      std::cerr << "tempus: " << gate.stopLine() << " while its files were being made; nothing written\n";
      return gate.stopExitCode();
    }
    return EXIT_ENVIRONMENT;
  }
  progress.finish(outputs.any() ? "wrote " + outputs.names() + " (" + std::to_string(scene->boxCount()) + " boxes)"
                                : "rendered " + name + " (" + std::to_string(scene->boxCount()) +
                                      " boxes); nothing written (no -o)");
  if (route.windowOpen()) gate.complete(true);
  if (teaching.pace.kind == Pace::Kind::Vax) std::cerr << "tempus: " << session.modelSummary() << "\n";
  if (!legend.empty() && throughDevice && !args.teaching.legend && route.windowOpen()) {
    grinnell::device::DeviceSink legendSink(device);
    WordTee legendWordsTee(route.sinks(legendSink, nullptr));
    legendWordsTee.write(legendWords(legend, scene->width, scene->height, plan.writer.layout));
  }
  if (args.inspect) {
    // ENTER in the window prints the record under cursor 1, until Escape.
    grinnell::device::DeviceSink pickSink(device);
    WordTee pickWords(route.sinks(pickSink, nullptr));
    // A pick whose ENTER came just before Escape is still printed; a stop signal ends the loop.
    for (bool open = route.windowOpen(); open && cli::stopSignal() == 0;) {
      route.wait(0.05);
      open = route.windowOpen();
      if (const auto pick = readCursorPick(pickWords, device, scene->width, scene->height)) {
        printPick(std::cout, *pick, *scene, geometry, false);
      }
    }
    return EXIT_OK;
  }
  route.hold(args.hold);
  return EXIT_OK;
}

int runPoints(const PointsArgs& args) {
  SceneOverrides overrides;
  overrides.seed = args.seed;
  auto scene = loadScene(args.scene, overrides, nullptr, &args.edits);
  if (!scene) return EXIT_BAD_INPUT;
  for (std::size_t l = 0; l < scene->lights.size(); ++l) {
    const SceneLight& light = scene->lights[l];
    const char* kind = light.kind == surfsup::LightKind::Point      ? "point"
                       : light.kind == surfsup::LightKind::Infinite ? "at infinity"
                                                                    : "distributed";
    std::printf("light %zu '%s' (%s): n = %d\n", l, light.name.c_str(), kind, light.n());
    if (light.atInfinity()) {
      std::printf("  direction %.17g %.17g %.17g\n", light.direction.x, light.direction.y,
                  light.direction.z);
      continue;
    }
    for (std::size_t k = 0; k < light.points.size(); ++k) {
      const Vec3& p = light.points[k];
      std::printf("  %zu %.17g %.17g %.17g\n", k, p.x, p.y, p.z);
    }
  }
  return EXIT_OK;
}

int runInspect(const InspectArgs& args) {
  SceneOverrides overrides;
  if (!parseSize(args.size, overrides)) return EXIT_BAD_INPUT;
  if (args.noShadows) overrides.shadows = false;
  overrides.seed = args.seed;
  auto scene = loadScene(args.scene, overrides, nullptr, &args.edits);
  if (!scene) return EXIT_BAD_INPUT;
  if (args.x < 0 || args.y < 0 || args.x >= scene->width || args.y >= scene->height) {
    std::cerr << "tempus: error: pixel (" << args.x << ", " << args.y << ") is outside the "
              << scene->width << "x" << scene->height << " image\n";
    return EXIT_BAD_INPUT;
  }
  const FrameGeometry geometry = prepareFrame(*scene);
  PrintingTrace trace(std::cout, *scene);
  trace.x = args.x;
  trace.y = args.y;
  const BufferBox box = renderCell(*scene, geometry, args.x, args.y, args.trace ? &trace : nullptr);
  printCellRecord(std::cout, *scene, box, args.x, args.y);
  return EXIT_OK;
}

}  // namespace tempus::app
