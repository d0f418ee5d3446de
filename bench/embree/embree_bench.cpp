// TEMPUS beside a ray tracer (peer.h): the same frame, Figure 15 at 512 x 512 with its 30 point
// sources and with 1,024 under `option fusion union`, rendered by TEMPUS (the whole frame: tiling,
// shadows, shading) and traced by Embree (a primary ray per pixel and a shadow ray per point
// source from each visible point; no shading), each on one and two threads, in the same run.
//
// Before timing, each Embree benchmark renders the frame with TEMPUS, traces it once and compares
// the counts cell by cell (peer::compare): it stops with an error when a cell away from the shadow
// faces differs, and reports the counts as counters. Built only when Embree is found.
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include <benchmark/benchmark.h>

#include <surfsup/reader.h>
#include <tempus/frame_geometry.h>
#include <tempus/renderer.h>

#include "../bench_frames.h"
#include "../bench_scenes.h"
#include "peer.h"

namespace {

using tempus::Scene;

// Figure 15's scene with n point sources, under the union fusion or the paper's Max rule.
Scene fig15With(int n, bool unite) { return bench::sceneFromText(bench::fig15With(n, unite)); }

const Scene& sceneOf(int which) {
  static const Scene fig15 = fig15With(30, false);
  static const Scene fig15Union = fig15With(1024, true);
  return which == 0 ? fig15 : fig15Union;
}

// TEMPUS's whole frame (bench_frames.h), as `frame/*` and `unionFrame/*` time it.
void tempusFrame(benchmark::State& state, const Scene& scene) {
  bench::renderFrames(state, scene, int(state.range(0)));
}

// The ray tracer's frame, after the comparison.
void embreeFrame(benchmark::State& state, const Scene& scene, int threads, bench::peer::Rays rays) {
  bench::peer::FrameCounts ours, theirs;
  {
    bench::peer::RecordsSink sink(ours);
    tempus::RenderOptions ro;
    ro.threads = 2;
    tempus::renderFrame(scene, tempus::prepareFrame(scene), sink, ro);
  }
  bench::peer::EmbreeFrame peer(scene, threads, rays);
  peer.trace(theirs, threads);
  const bench::peer::Comparison c = bench::peer::compare(scene, ours, theirs);
  state.counters["compared"] = double(c.compared);
  state.counters["shadowed"] = double(c.shadowed);
  state.counters["on_shadow_face"] = double(c.onShadowFace);
  state.counters["seen_differently"] = double(c.seenDifferently);
  state.counters["mismatches"] = double(c.mismatches);
  if (c.mismatches != 0) {
    const auto& f = c.first.front();
    state.SkipWithError(("counts differ at " + std::to_string(c.mismatches) +
                         " cells away from the shadow faces, "
                         "first (" +
                         std::to_string(f.x) + ", " + std::to_string(f.y) + "): TEMPUS " +
                         std::to_string(f.tempus) + ", Embree " + std::to_string(f.peer))
                            .c_str());
    return;
  }
  for (auto _ : state) {
    peer.trace(theirs, threads);
    benchmark::DoNotOptimize(theirs.blocked.data());
  }
  state.counters["shadow_rays"] = double(peer.shadowRays());
  state.counters["Mrays_per_s"] = benchmark::Counter(double(peer.shadowRays()) * 1e-6,
                                                     benchmark::Counter::kIsIterationInvariantRate);
}

// peer/SCENE_RENDERER/THREADS: SCENE fig15 is Figure 15, union1024 the same with 1,024 point
// sources and union; RENDERER is TEMPUS or Embree, its shadow rays in packets of 16 or one by one.
enum class By { Tempus, EmbreePackets, EmbreeSingle };
void peer(benchmark::State& state, int which, By by) {
  const Scene& scene = sceneOf(which);
  if (by == By::Tempus) {
    tempusFrame(state, scene);
  } else {
    embreeFrame(state, scene, int(state.range(0)),
                by == By::EmbreePackets ? bench::peer::Rays::Packets : bench::peer::Rays::Single);
  }
}

// peerPointSources/N/THREADS: Embree on Figure 15's scene with n point sources, the paper's Max
// rule (one caster, so the levels are counts): the ray tracer's side of `pointSources/N/THREADS`.
void peerPointSources(benchmark::State& state) {
  const Scene scene = fig15With(int(state.range(0)), false);
  embreeFrame(state, scene, int(state.range(1)), bench::peer::Rays::Packets);
}

}  // namespace

BENCHMARK(peerPointSources)
    ->ArgsProduct({{1, 4, 16, 64, 256, 1024}, {2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(peer, fig15_tempus, 0, By::Tempus)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(peer, fig15_embree, 0, By::EmbreePackets)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(peer, fig15_embree_single, 0, By::EmbreeSingle)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(peer, union1024_tempus, 1, By::Tempus)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(peer, union1024_embree, 1, By::EmbreePackets)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
