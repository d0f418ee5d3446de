// How the renderer's cost grows: with the number of point sources, the image size, the number of
// casters and the buffer box size (the paper's own time/space trade-off: "the number of buffer
// boxes vs. the size of the buffer boxes"). Each iteration renders the frame from the loaded scene
// (point sets made once), into a sink that keeps nothing. docs/performance.md has the tables.
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include <benchmark/benchmark.h>

#include <surfsup/reader.h>

#include "bench_frames.h"
#include "bench_scenes.h"

namespace {

using bench::fig15With;
using bench::sceneFromText;
using tempus::Scene;

// k x k boxes (k^2 casters) on a floor under Figure 15's light (n = 30).
std::string gridOfCasters(int count) {
  std::string s =
      "object floor rectangle 40 40\nobject cube box 0.6 0.6 0.6\nobject panel rectangle 3 3\n"
      "material grey colour hsv 0 0 0.8 ka 0.3 kd 0.8\ninstance ground floor material grey\n";
  int side = 1;
  while (side * side < count) ++side;
  for (int i = 0; i < count; ++i) {
    const double x = (i % side - (side - 1) / 2.0) * 1.2, y = (i / side - (side - 1) / 2.0) * 1.2;
    s += "instance c" + std::to_string(i) + " cube material grey translate " + std::to_string(x) +
         " " + std::to_string(y) + " 0.3\n";
  }
  s += "light lamp distributed panel rotate x 180 translate 0 0 6 intensity hsv 0 0 8 points 30 "
       "seed 1\n"
       "camera eye 0 -16 14 look 0 0 0 up 0 0 1 fov 40\nambient hsv 0 0 0.4\noption c 2\n";
  return s;
}

void render(benchmark::State& state, const Scene& s, int threads) {
  bench::renderFrames(state, s, threads);
}

void pointSources(benchmark::State& state) {
  const Scene s = sceneFromText(fig15With(int(state.range(0)), false));
  render(state, s, int(state.range(1)));
}

void unionFrame(benchmark::State& state) {
  const Scene s = sceneFromText(fig15With(1024, true));
  render(state, s, int(state.range(0)));
}

void imageSize(benchmark::State& state) {
  tempus::SceneOverrides o;
  o.width = o.height = int(state.range(0));
  const Scene s = sceneFromText(fig15With(30, false), o);
  render(state, s, 2);
}

void casters(benchmark::State& state) {
  const Scene s = sceneFromText(gridOfCasters(int(state.range(0))));
  render(state, s, 2);
}

void boxSize(benchmark::State& state) {
  tempus::SceneOverrides o;
  o.boxSize = int(state.range(0));
  const Scene s = sceneFromText(fig15With(30, false), o);
  render(state, s, 1);
}

}  // namespace

BENCHMARK(pointSources)
    ->ArgsProduct({{1, 4, 16, 64, 256, 1024}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(unionFrame)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(imageSize)
    ->Arg(512)
    ->Arg(1024)
    ->Arg(2048)
    ->Arg(4096)
    ->Arg(8192)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(casters)->Arg(1)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(boxSize)
    ->Arg(16)
    ->Arg(32)
    ->Arg(64)
    ->Arg(128)
    ->Arg(256)
    ->Arg(512)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
