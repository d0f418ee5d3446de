#include "reproduce.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <optional>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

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

// One figure's scene, read and checked, its teaching plan and its session bound to the writer's
// options; the exit code of a failure (reported), or EXIT_OK.
struct FigureSetup {
  surfsup::SymbolTable table;
  std::optional<Scene> scene;
  BoxWriterOptions writer;
  TeachingPlan plan;
  std::optional<FrameGeometry> geometry;
  std::optional<TeachingSession> session;
};

int setUpFigure(const fs::path& scenePath, const fs::path& output, const ReproduceArgs& args,
                FigureSetup& f) {
  f.scene = loadScene(scenePath.string(), SceneOverrides{}, &f.table);
  if (!f.scene) return EXIT_BAD_INPUT;
  if (refuseSameFiles({{output.string(), "the figure"}}, f.table)) return EXIT_BAD_INPUT;
  f.writer.zoom = displayZoom(f.table);  // Figures 9 and 14: the zoom/pan card after the frame
  std::string error;
  if (const auto refusal = boxWriterRefusal(f.scene->width, f.scene->height, f.writer)) {
    error = scenePath.string() + ": " + *refusal;
  }
  TeachingArgs teachingArgs;
  teachingArgs.pace = args.pace;
  teachingArgs.outlines = args.outlines;
  int code = EXIT_BAD_INPUT;
  if (error.empty() && planTeaching(teachingArgs, f.plan, error)) {
    f.plan.model = true;
    f.geometry.emplace(prepareFrame(*f.scene, f.plan.frameOptions()));
    f.session.emplace(f.plan, *f.scene, *f.geometry);
    if (f.session->bind(true, f.writer, error, code)) return EXIT_OK;
  }
  std::cerr << "tempus: error: " << error << "\n";
  return code;
}

// One figure through the shared device: 0, FIGURE_STOPPED, or the exit code of its failure
// (reported).
int renderFigure(const fs::path& scenePath, const fs::path& outDir, const ReproduceArgs& args,
                 grinnell::device::Device& device, DeviceRoute& route, Figure& figure,
                 BoxPool& pool, cli::RunGate& gate, cli::Progress& progress,
                 const std::string& counting) {
  const fs::path output = outDir / (scenePath.stem().string() + ".png");
  FigureSetup f;
  if (const int code = setUpFigure(scenePath, output, args, f); code != EXIT_OK) return code;
  const Scene& scene = *f.scene;
  grinnell::device::DeviceSink deviceSink(device);
  WordTee words(route.sinks(deviceSink, nullptr));
  BoxWriter writer(words, f.writer);
  f.session->attach(writer, words, device, [&gate](double s) { return gate.pace(s); });
  RenderOptions options;
  options.pool = &pool;  // every figure reuses the boxes of the one before
  options.threads =
      args.threads > 0 ? args.threads : std::max(1, int(std::thread::hardware_concurrency()));
  options.order = args.order;
  options.exactRecords = f.plan.exactRecords();
  options.proceed = [&gate](int delivered, int) { return gate.beforeBox(delivered); };
  options.progress = [&](int done, int) {
    gate.afterBox(done);
    progress.update(done);
  };
  figure.stem = scenePath.stem().string();
  progress.begin(figure.stem + " (" + counting + ")", scene.boxCount(), "box");
  gate.begin(figure.stem, scene.boxCount());
  route.nameWindow(figure.stem, scene.boxCount(), scene.width, scene.height);
  if (!renderFrame(scene, *f.geometry, *f.session, options)) return FIGURE_STOPPED;
  route.windowDone();
  std::string error;
  if (!writer.ok()) {
    std::cerr << "tempus: error: " << scenePath.string()
              << ": the box writer stopped: " << writer.error() << "\n";
    return EXIT_BAD_INPUT;
  }
  figure.image = videoWindow(device, scene.width, scene.height);
  if (!imageio::writeImage(output.string(), figure.image, error)) {
    std::cerr << "tempus: error: " << error << "\n";
    return EXIT_ENVIRONMENT;
  }
  progress.clear();
  std::printf("wrote %s  %dx%d, %d boxes; %s\n", output.string().c_str(), scene.width, scene.height,
              scene.boxCount(), f.session->modelSummary().c_str());
  std::fflush(stdout);
  return EXIT_OK;
}

// The figures' folder: --scenes, else ./scenes, else the scenes installed with tempus.
std::string sceneFolder(const ReproduceArgs& args) {
  if (!args.scenes.empty()) return args.scenes;
  if (fs::is_directory("scenes")) return "scenes";
  const auto installed = installedData("scenes");
  return installed ? installed->string() : "scenes";
}

// The run's checks before any figure: the pace, the scenes and the output folder. The exit code
// of a failure (reported), or EXIT_OK.
int checkReproduce(const ReproduceArgs& args, std::vector<fs::path>& scenes) {
  Pace pace;
  std::string error;
  if (!parsePace(args.pace, pace, error)) {
    std::cerr << "tempus: error: " << error << "\n";
    return EXIT_BAD_INPUT;
  }
  const std::string sceneDir = sceneFolder(args);
  scenes = figureScenes(sceneDir);
  if (scenes.empty()) {
    std::cerr << "tempus: error: no figure scenes (fig*.surf) in '" << sceneDir
              << "': run from the repository's top folder or give --scenes DIR\n";
    return EXIT_BAD_INPUT;
  }
  std::error_code ec;
  fs::create_directories(args.out, ec);
  if (ec || !fs::is_directory(args.out)) {
    std::cerr << "tempus: error: cannot make the output folder '" << args.out
              << "': " << (ec ? ec.message() : "not a folder") << "\n";
    return EXIT_ENVIRONMENT;
  }
  return EXIT_OK;
}

// One device for every figure, and one window on it: each frame's prologue resets the maps, the
// video path and the zoom and erases the picture, so no figure sees the one before.
class Reproduction {
 public:
  explicit Reproduction(const ReproduceArgs& args)
      : m_args(args),
        m_device(deviceConfig(DeviceLayout::Default)),
        m_progress("tempus", cli::Progress::modeFor(args.quiet)) {
    m_device.setEventHandler([this](const grinnell::device::Event& e) {
      if (m_events++ == 0) m_firstEvent = e.str();
    });
  }

  int run(const std::vector<fs::path>& scenes) {
    if (const int code = openWindow(); code != EXIT_OK) return code;
    // Space, N and Escape in the window, SIGINT and SIGTERM: the gate before each box.
    cli::catchStopSignals();
    m_gate.emplace(m_route.runGate(m_progress));
    if (m_args.paused) m_gate->startPaused();
    m_route.setRunKeys(*m_gate);
    if (const int code = renderFigures(scenes); code != EXIT_OK) return code;
    return writeSheet();
  }

 private:
  int openWindow();
  int renderFigures(const std::vector<fs::path>& scenes);
  int writeSheet();
  // A stop: the figures finished are kept, the one in progress and the sheet are not written.
  int stopped(const std::string& where) {
    m_progress.clear();
    std::cerr << "tempus: " << where << "; no contact sheet\n";
    noteKeptFigures(m_sheet.size(), m_args.out);
    return m_gate->stopExitCode();
  }

  const ReproduceArgs& m_args;
  grinnell::device::Device m_device;
  std::uint64_t m_events = 0;
  std::string m_firstEvent;
  DeviceRoute m_route;
  cli::Progress m_progress;
  std::optional<cli::RunGate> m_gate;
  std::vector<SheetEntry> m_sheet;
};

int Reproduction::openWindow() {
  std::string error;
  int code = EXIT_OK;
  m_route.setWindowScale(m_args.scale);
  if (!m_args.noWindow && displayPresent() &&
      !m_route.open("local", true, m_device, DeviceLayout::Default, error, code)) {
    std::cerr << "tempus: error: " << error << "\n";
    return code;
  }
  if (m_route.windowOpen()) {
    std::printf(
        "showing each figure in the window as its boxes arrive (H lists the keys, Space pauses, N "
        "steps, Escape stops)\n");
  } else if (m_args.paused) {
    std::cerr << "tempus: error: --paused needs the window (a display, and no --no-window)\n";
    return EXIT_BAD_INPUT;
  }
  return EXIT_OK;
}

int Reproduction::renderFigures(const std::vector<fs::path>& scenes) {
  cli::RunGate& gate = *m_gate;
  int worst = EXIT_OK;
  BoxPool pool;
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    Figure figure;
    const std::string counting =
        "figure " + std::to_string(k + 1) + " of " + std::to_string(scenes.size());
    const int result = renderFigure(scenes[k], m_args.out, m_args, m_device, m_route, figure, pool,
                                    gate, m_progress, counting);
    if (result == FIGURE_STOPPED) return stopped(gate.stopLine() + "; it is not written");
    if (result != EXIT_OK) {
      worst = std::max(worst, result);
      continue;
    }
    m_sheet.push_back({figureLabel(figure.stem), std::move(figure.image)});
    if (m_route.windowOpen()) gate.pace(m_args.hold);
    if (gate.stopRequested()) return stopped("stopped after " + figure.stem);
  }
  if (worst != EXIT_OK) {
    std::cerr << "tempus: error: " << scenes.size() - m_sheet.size() << " of " << scenes.size()
              << " figures failed; no contact sheet\n";
    noteKeptFigures(m_sheet.size(), m_args.out);
  }
  return worst;
}

int Reproduction::writeSheet() {
  grinnell::device::DeviceSink deviceSink(m_device);
  WordTee words(m_route.sinks(deviceSink, nullptr));
  const imageio::Image contact = composeContactSheet(m_sheet, words, m_device);
  if (m_gate->stopRequested()) return stopped("stopped before the contact sheet");
  const fs::path sheetPath = fs::path(m_args.out) / "contact-sheet.png";
  std::string error;
  if (!imageio::writeImage(sheetPath.string(), contact, error)) {
    std::cerr << "tempus: error: " << error << "\n";
    noteKeptFigures(m_sheet.size(), m_args.out);
    return EXIT_ENVIRONMENT;
  }
  std::printf("wrote %s  %dx%d, %zu figures\n", sheetPath.string().c_str(), contact.width,
              contact.height, m_sheet.size());
  std::fflush(stdout);
  m_progress.finish("wrote " + std::to_string(m_sheet.size()) +
                    " figures and the contact sheet in '" + m_args.out + "'");
  if (m_events > 0) {
    std::cerr << "tempus: warning: the device reported " << m_events
              << " event(s); the first: " << m_firstEvent << "\n";
  }
  if (!m_route.finish(error)) {
    std::cerr << "tempus: error: " << error << "\n";
    return EXIT_ENVIRONMENT;
  }
  if (m_route.windowOpen()) {
    m_gate->complete(false);
    std::cerr << "tempus: every figure is complete: the window closes in " << m_args.hold
              << " s (Escape or closing it: at once)\n";
    m_route.hold(m_args.hold);
  }
  return EXIT_OK;
}

}  // namespace

int runReproduce(const ReproduceArgs& args) {
  std::vector<fs::path> scenes;
  if (const int code = checkReproduce(args, scenes); code != EXIT_OK) return code;
  Reproduction reproduction(args);
  return reproduction.run(scenes);
}

}  // namespace tempus::app
