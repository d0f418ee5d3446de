// The renderer, by stage and whole frames, on the figure scenes (no OpenImageIO). Each iteration
// renders from the loaded scene and keeps nothing from the last one but the point sets, which are
// made once per light as in the paper. Run by hand:
//   cmake --preset bench && cmake --build --preset bench && build/bench/bench/bench
#include <stdexcept>
#include <string>
#include <utility>

#include <benchmark/benchmark.h>

#include <grinnell/device/device.h>
#include <grinnell/device/device_sink.h>

#include <surfsup/reader.h>
#include <tempus/box_sink.h>
#include <tempus/box_writer.h>
#include <tempus/frame_geometry.h>
#include <tempus/renderer.h>
#include <tempus/shading.h>
#include <tempus/shadows.h>
#include <tempus/tiling.h>

#include "bench_frames.h"

namespace {

using tempus::Scene;

Scene loadScene(const std::string& name, const tempus::SceneOverrides& overrides = {}) {
  const std::string path = std::string(TEMPUS_SOURCE_DIR) + "/scenes/" + name;
  surfsup::SymbolTable table;
  surfsup::Diagnostics d;
  if (!surfsup::load(path, table, d)) throw std::runtime_error(d.str());
  auto scene = tempus::buildScene(table, overrides, d);
  if (!scene) throw std::runtime_error(d.str());
  return std::move(*scene);
}

// Whole frames (bench_frames.h).
void frame(benchmark::State& state, const char* scene, int threads, bool fresh = false) {
  bench::renderFrames(state, loadScene(scene), threads, fresh);
}

// The whole path of `tempus render` but the file: render, the box writer's words, the device
// executing them, and its video output (the picture a file would be written from).
void frameThroughDevice(benchmark::State& state, const char* scene, int threads) {
  const Scene s = loadScene(scene);
  grinnell::device::Device device(grinnell::device::Config::standard());
  grinnell::device::DeviceSink sink(device);
  tempus::BoxWriter writer(sink, tempus::BoxWriterOptions{});
  grinnell::device::VideoFrame video;
  tempus::BoxPool pool;
  tempus::RenderOptions ro;
  ro.threads = threads;
  ro.pool = &pool;
  for (auto _ : state) {
    const tempus::FrameGeometry g = tempus::prepareFrame(s);
    tempus::renderFrame(s, g, writer, ro);
    device.video(video);
    benchmark::DoNotOptimize(video.rgb.data());
  }
  state.counters["words"] = double(writer.words());
}

void stages(benchmark::State& state, const char* scene, int stage) {
  const Scene s = loadScene(scene);
  const auto order = tempus::boxOrder(s, tempus::BoxOrder::RowMajor);
  tempus::FrameGeometry g = tempus::prepareFrame(s);
  tempus::BufferBox box;
  for (auto _ : state) {
    if (stage == 0) {  // shadow volumes: every (caster, point source), built and projected
      g = tempus::prepareFrame(s);
      continue;
    }
    for (const auto& place : order) {
      box.allocate(place.rect, int(s.lights.size()));
      tempus::tilePolygons(box, g.opaque);
      tempus::resolveCells(box, s);
      if (stage >= 2) tempus::shadowBox(box, s, g);
      if (stage >= 3) tempus::shadeBox(box, s);
    }
  }
}

}  // namespace

BENCHMARK_CAPTURE(stages, volumes_fig15, "fig15.surf", 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(stages, tiling_fig15, "fig15.surf", 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(stages, tiling_shadows_fig15, "fig15.surf", 2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(stages, tiling_shadows_shading_fig15, "fig15.surf", 3)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(frame, fig07_1thread, "fig07.surf", 1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(frame, fig15_1thread, "fig15.surf", 1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(frame, fig15_2threads, "fig15.surf", 2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(frame, fig07_2threads, "fig07.surf", 2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(frame, fig15_1thread_fresh, "fig15.surf", 1, true)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(frame, fig15_2threads_fresh, "fig15.surf", 2, true)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(frameThroughDevice, fig15_1thread, "fig15.surf", 1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(frameThroughDevice, fig15_2threads, "fig15.surf", 2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
