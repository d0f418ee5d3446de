#pragma once
// What the frame benchmarks share: a sink that keeps nothing, and the loop that renders whole
// frames from a loaded scene.
#include <algorithm>
#include <cstddef>

#include <benchmark/benchmark.h>

#include <tempus/box_sink.h>
#include <tempus/frame_geometry.h>
#include <tempus/renderer.h>

namespace bench {

// Discards every box, noting the largest box's cell records in bytes.
class NullSink : public tempus::BoxSink {
 public:
  void deliver(const tempus::BoxPlace&, const tempus::BufferBox& box) override {
    benchmark::DoNotOptimize(box.intensity.data());
    const std::size_t bytes =
        box.w.capacity() * sizeof(double) + box.object.capacity() * sizeof(int) +
        box.face.capacity() * sizeof(int) +
        (box.P.capacity() + box.N.capacity() + box.intensity.capacity()) * sizeof(tempus::Vec3) +
        box.flags.capacity() +
        (box.objectLevel.capacity() + box.darkness.capacity() + box.sfEpoch.capacity() +
         box.sbEpoch.capacity()) *
            4 +
        box.unionSets.capacityBytes() + box.faceCount.capacity() * 4;
    boxBytes = std::max(boxBytes, bytes);
  }
  std::size_t boxBytes = 0;
};

// Renders whole frames of `scene` (its volumes built anew each frame, its point sets kept). The
// box pool keeps the buffer boxes' arrays between frames, as a program rendering frame after
// frame does (their contents are set again for every box); with `fresh` every frame allocates its
// boxes anew, as a one-frame `tempus render` does. Counters: the largest box's records, the
// boxes kept, and the records in memory at the peak.
inline void renderFrames(benchmark::State& state, const tempus::Scene& scene, int threads,
                         bool fresh = false) {
  NullSink sink;
  tempus::BoxPool pool;
  tempus::RenderOptions ro;
  ro.threads = threads;
  ro.pool = fresh ? nullptr : &pool;
  for (auto _ : state) {
    const tempus::FrameGeometry g = tempus::prepareFrame(scene);
    tempus::renderFrame(scene, g, sink, ro);
  }
  if (fresh) return;
  state.counters["box_kib"] = double(sink.boxBytes) / 1024.0;
  state.counters["boxes"] = double(pool.kept());
  state.counters["peak_cells_mib"] = double(sink.boxBytes) * double(pool.kept()) / 1048576.0;
}

}  // namespace bench
