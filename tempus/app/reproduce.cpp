#include "reproduce.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <thread>

#include <cli/progress.h>
#include <cli/run_gate.h>
#include <cli/stop_signals.h>
#include <grinnell/device/device_sink.h>
#include <tempus/box_writer.h>
#include <tempus/frame_geometry.h>
#include <tempus/renderer.h>

#include "commands.h"
#include "contact_sheet.h"
#include "device_output.h"
#include "device_route.h"
#include "installed_data.h"
#include "render_outputs.h"
#include "teaching.h"

namespace tempus::app {

namespace {

namespace fs = std::filesystem;

// scenes/fig*.surf in name order, then the workstation (the gallery's scene beyond the paper).
std::vector<fs::path> figureScenes(const fs::path& dir) {
  std::vector<fs::path> figures;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name.rfind("fig", 0) == 0 && e.path().extension() == ".surf") {
      figures.push_back(e.path());
    }
  }
  std::sort(figures.begin(), figures.end());
  if (fs::is_regular_file(dir / "workstation.surf")) figures.push_back(dir / "workstation.surf");
  return figures;
}

// A window only where one can open: a display, and a program built with the window.
bool displayPresent() {
#ifdef GRINNELL_HAVE_WINDOW
  const char* x = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (w && *w);
#else
  return false;
#endif
}

// Each figure is committed as it is finished, so a run that fails later keeps them: it says so.
void noteKeptFigures(std::size_t kept, const std::string& out) {
  if (kept == 0) return;
  std::cerr << "tempus: note: the " << kept << (kept == 1 ? " figure" : " figures") << " written "
            << (kept == 1 ? "is" : "are") << " kept in '" << out << "' (each a complete file)\n";
}

struct Figure {
  std::string stem;
  imageio::Image image;
};

// A figure stopped by the run gate before it was complete (not an exit code).
constexpr int FIGURE_STOPPED = -1;

// One figure through the shared device: 0, FIGURE_STOPPED, or the exit code of its failure
// (reported).
int renderFigure(const fs::path& scenePath, const fs::path& outDir, const ReproduceArgs& args,
                 BoxOrder order, grinnell::device::Device& device, DeviceRoute& route, Figure& figure,
                 BoxPool& pool, cli::RunGate& gate, cli::Progress& progress, const std::string& counting) {
  BoxWriterOptions writerOptions;
  surfsup::SymbolTable table;
  auto scene = loadScene(scenePath.string(), SceneOverrides{}, &table);
  if (!scene) return EXIT_BAD_INPUT;
  const fs::path output = outDir / (scenePath.stem().string() + ".png");
  if (refuseSameFiles({{output.string(), "the figure"}}, table)) return EXIT_BAD_INPUT;
  writerOptions.zoom = displayZoom(table);  // Figures 9 and 14: the zoom/pan card after the frame
  if (const auto refusal = boxWriterRefusal(scene->width, scene->height, writerOptions)) {
    std::cerr << "tempus: error: " << scenePath.string() << ": " << *refusal << "\n";
    return EXIT_BAD_INPUT;
  }
  TeachingArgs teachingArgs;
  teachingArgs.pace = args.pace;
  teachingArgs.outlines = args.outlines;
  TeachingPlan plan;
  std::string error;
  if (!planTeaching(teachingArgs, plan, error)) {
    std::cerr << "tempus: error: " << error << "\n";
    return EXIT_BAD_INPUT;
  }
  plan.model = true;
  const FrameGeometry geometry = prepareFrame(*scene, plan.frameOptions());
  TeachingSession session(plan, *scene, geometry);
  int code = EXIT_OK;
  if (!session.bind(true, writerOptions, error, code)) {
    std::cerr << "tempus: error: " << error << "\n";
    return code;
  }
  grinnell::device::DeviceSink deviceSink(device);
  WordTee words(route.sinks(deviceSink, nullptr));
  BoxWriter writer(words, writerOptions);
  session.attach(writer, words, device, [&gate](double s) { return gate.pace(s); });
  RenderOptions options;
  options.pool = &pool;  // every figure reuses the boxes of the one before
  options.threads = args.threads > 0 ? args.threads : std::max(1, int(std::thread::hardware_concurrency()));
  options.order = order;
  options.exactRecords = plan.exactRecords();
  options.proceed = [&gate](int delivered, int) { return gate.beforeBox(delivered); };
  options.progress = [&](int done, int) {
    gate.afterBox(done);
    progress.update(done);
  };
  const std::string stem = scenePath.stem().string();
  progress.begin(stem + " (" + counting + ")", scene->boxCount(), "box");
  gate.begin(stem, scene->boxCount());
  route.nameWindow(stem, scene->boxCount(), scene->width, scene->height);
  if (!renderFrame(*scene, geometry, session, options)) return FIGURE_STOPPED;
  route.windowDone();
  if (!writer.ok()) {
    std::cerr << "tempus: error: " << scenePath.string() << ": the box writer stopped: " << writer.error() << "\n";
    return EXIT_BAD_INPUT;
  }
  figure.stem = scenePath.stem().string();
  figure.image = videoWindow(device, scene->width, scene->height);
  if (!imageio::writeImage(output.string(), figure.image, error)) {
    std::cerr << "tempus: error: " << error << "\n";
    return EXIT_ENVIRONMENT;
  }
  progress.clear();
  std::printf("wrote %s  %dx%d, %d boxes; %s\n", output.string().c_str(), scene->width, scene->height,
              scene->boxCount(), session.modelSummary().c_str());
  std::fflush(stdout);
  return EXIT_OK;
}

}  // namespace

int runReproduce(const ReproduceArgs& args) {
  BoxOrder order;
  if (!parseBoxOrder(args.order, order)) {
    std::cerr << "tempus: error: --order '" << args.order
              << "': expected rows, bottom-up, serpentine, columns or centre-out\n";
    return EXIT_BAD_INPUT;
  }
  Pace pace;
  std::string error;
  if (!parsePace(args.pace, pace, error)) {
    std::cerr << "tempus: error: " << error << "\n";
    return EXIT_BAD_INPUT;
  }
  std::string sceneDir = args.scenes;
  if (sceneDir.empty()) {
    sceneDir = "scenes";
    if (!fs::is_directory(sceneDir)) {
      if (const auto installed = installedData("scenes")) sceneDir = installed->string();
    }
  }
  const std::vector<fs::path> scenes = figureScenes(sceneDir);
  if (scenes.empty()) {
    std::cerr << "tempus: error: no figure scenes (fig*.surf) in '" << sceneDir
              << "': run from the repository's top folder or give --scenes DIR\n";
    return EXIT_BAD_INPUT;
  }
  std::error_code ec;
  fs::create_directories(args.out, ec);
  if (ec || !fs::is_directory(args.out)) {
    std::cerr << "tempus: error: cannot make the output folder '" << args.out << "': "
              << (ec ? ec.message() : "not a folder") << "\n";
    return EXIT_ENVIRONMENT;
  }

  // One device for every figure, and one window on it: each frame's prologue resets the maps,
  // the video path and the zoom and erases the picture, so no figure sees the one before.
  grinnell::device::Device device(deviceConfig(DeviceLayout::Default));
  std::uint64_t events = 0;
  std::string firstEvent;
  device.setEventHandler([&](const grinnell::device::Event& e) {
    if (events++ == 0) firstEvent = e.str();
  });
  DeviceRoute route;
  int code = EXIT_OK;
  route.setWindowScale(args.scale);
  if (!args.noWindow && displayPresent() && !route.open("local", true, device, DeviceLayout::Default, error, code)) {
    std::cerr << "tempus: error: " << error << "\n";
    return code;
  }

  if (route.windowOpen()) {
    std::printf("showing each figure in the window as its boxes arrive (H lists the keys, Space pauses, N "
                "steps, Escape stops)\n");
  } else if (args.paused) {
    std::cerr << "tempus: error: --paused needs the window (a display, and no --no-window)\n";
    return EXIT_BAD_INPUT;
  }
  // Space, N and Escape in the window, SIGINT and SIGTERM: the gate before each box.
  cli::catchStopSignals();
  cli::Progress progress("tempus", cli::Progress::modeFor(args.quiet));
  cli::RunGate gate = route.runGate(progress);
  if (args.paused) gate.startPaused();
  route.setRunKeys(gate);
  std::vector<SheetEntry> sheet;
  // A stop: the figures finished are kept, the one in progress and the sheet are not written.
  const auto stopped = [&](const std::string& where) {
    progress.clear();
    std::cerr << "tempus: " << where << "; no contact sheet\n";
    noteKeptFigures(sheet.size(), args.out);
    return gate.stopExitCode();
  };
  int worst = EXIT_OK;
  BoxPool pool;
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    const fs::path& scene = scenes[k];
    Figure figure;
    const std::string counting = "figure " + std::to_string(k + 1) + " of " + std::to_string(scenes.size());
    const int result = renderFigure(scene, args.out, args, order, device, route, figure, pool, gate, progress, counting);
    if (result == FIGURE_STOPPED) return stopped(gate.stopLine() + "; it is not written");
    if (result != EXIT_OK) {
      worst = std::max(worst, result);
      continue;
    }
    sheet.push_back({figureLabel(figure.stem), std::move(figure.image)});
    if (route.windowOpen()) gate.pace(args.hold);
    if (gate.stopRequested()) return stopped("stopped after " + figure.stem);
  }
  if (worst != EXIT_OK) {
    std::cerr << "tempus: error: " << scenes.size() - sheet.size() << " of " << scenes.size()
              << " figures failed; no contact sheet\n";
    noteKeptFigures(sheet.size(), args.out);
    return worst;
  }
  grinnell::device::DeviceSink deviceSink(device);
  WordTee words(route.sinks(deviceSink, nullptr));
  const imageio::Image contact = composeContactSheet(sheet, words, device);
  if (gate.stopRequested()) return stopped("stopped before the contact sheet");
  const fs::path sheetPath = fs::path(args.out) / "contact-sheet.png";
  if (!imageio::writeImage(sheetPath.string(), contact, error)) {
    std::cerr << "tempus: error: " << error << "\n";
    noteKeptFigures(sheet.size(), args.out);
    return EXIT_ENVIRONMENT;
  }
  std::printf("wrote %s  %dx%d, %zu figures\n", sheetPath.string().c_str(), contact.width,
              contact.height, sheet.size());
  std::fflush(stdout);
  progress.finish("wrote " + std::to_string(sheet.size()) + " figures and the contact sheet in '" + args.out + "'");
  if (events > 0) {
    std::cerr << "tempus: warning: the device reported " << events << " event(s); the first: "
              << firstEvent << "\n";
  }
  if (!route.finish(error)) {
    std::cerr << "tempus: error: " << error << "\n";
    return EXIT_ENVIRONMENT;
  }
  if (route.windowOpen()) {
    gate.complete(false);
    std::cerr << "tempus: every figure is complete: the window closes in " << args.hold
              << " s (Escape or closing it: at once)\n";
    route.hold(args.hold);
  }
  return EXIT_OK;
}

}  // namespace tempus::app
