// The box writer and the device: a whole 512 x 512 frame of finished boxes (64 boxes of 64 x 64)
// turned into words, executed by the device, and read out as its video output; no file. The
// boxes are made once, so the renderer's time is not measured. Target: 5 ms or less on one core
// (docs/box-writer.md quotes the median). The byte-unpacker and Maryland (512 x 480) forms are
// measured beside it.
#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

#include <grinnell/device/device.h>
#include <grinnell/device/device_sink.h>
#include <tempus/box_writer.h>
#include <tempus/buffer_box.h>

namespace {

struct Frame {
  std::vector<tempus::BoxPlace> places;
  std::vector<tempus::BufferBox> boxes;
};

// A 512 x height frame in 64 x 64 boxes (the last row cut to fit), in row order, whose
// intensities vary smoothly over the frame, every channel different.
Frame makeFrame(int height) {
  Frame out;
  for (int by = 0; by * 64 < height; ++by) {
    for (int bx = 0; bx < 8; ++bx) {
      const tempus::PixelRect r{bx * 64, by * 64, bx * 64 + 64, std::min(by * 64 + 64, height)};
      tempus::BufferBox b;
      b.allocate(r, 0);
      for (int y = r.y0; y < r.y1; ++y) {
        for (int x = r.x0; x < r.x1; ++x) {
          b.intensity[b.index(x, y)] = tempus::Vec3(x / 511.0, y / 511.0, ((x + y) % 512) / 511.0);
        }
      }
      out.places.push_back({by * 8 + bx, r});
      out.boxes.push_back(std::move(b));
    }
  }
  return out;
}

void frameThroughDevice(benchmark::State& state, tempus::BoxWriterOptions options) {
  const int height = options.layout == tempus::DeviceLayout::Maryland ? 480 : 512;
  const Frame f = makeFrame(height);
  grinnell::device::Device device(options.layout == tempus::DeviceLayout::Maryland
                                      ? grinnell::device::Config::maryland()
                                      : grinnell::device::Config::standard());
  grinnell::device::DeviceSink sink(device);
  tempus::BoxWriter writer(sink, options);
  grinnell::device::VideoFrame video;
  for (auto _ : state) {
    writer.startFrame(512, height);
    writer.writePrologue();
    for (std::size_t k = 0; k < f.boxes.size(); ++k) writer.writeBox(f.places[k], f.boxes[k]);
    device.video(video);
    benchmark::DoNotOptimize(video.rgb.data());
  }
  state.counters["words"] = double(writer.words());
  state.SetItemsProcessed(state.iterations() * 512 * height);
}

void BM_BoxWriterFrame512(benchmark::State& state) { frameThroughDevice(state, {}); }
BENCHMARK(BM_BoxWriterFrame512)->Unit(benchmark::kMillisecond);

void BM_BoxWriterFrame512Unpacker(benchmark::State& state) {
  tempus::BoxWriterOptions o;
  o.encoding = tempus::BoxEncoding::ByteUnpacker;
  frameThroughDevice(state, o);
}
BENCHMARK(BM_BoxWriterFrame512Unpacker)->Unit(benchmark::kMillisecond);

void BM_BoxWriterFrameMaryland(benchmark::State& state) {
  tempus::BoxWriterOptions o;
  o.layout = tempus::DeviceLayout::Maryland;
  frameThroughDevice(state, o);
}
BENCHMARK(BM_BoxWriterFrameMaryland)->Unit(benchmark::kMillisecond);

}  // namespace
