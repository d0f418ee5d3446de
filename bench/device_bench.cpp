// Benchmarks of the GMR-27 device: WID streams (words per second), one 64 x 64 box in the box
// writer's form (docs/box-writer.md), a whole 512 x 512 frame of such boxes, and the video output.
// Medians are in docs/gmr27.md (run with --benchmark_repetitions=5
// --benchmark_report_aggregates_only=true).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include <grinnell/device/device.h>
#include <grinnell/protocol/encode.h>
#include <grinnell/protocol/mode_bits.h>

namespace {

using grinnell::device::Config;
using grinnell::device::Device;
using grinnell::device::VideoFrame;
using grinnell::protocol::Word;
namespace enc = grinnell::protocol::encode;
namespace lum = grinnell::protocol::lum;
namespace lwm = grinnell::protocol::lwm;

// One colour channel of a box, as docs/box-writer.md writes it ("The words of one box").
void box(std::vector<Word>& w, unsigned channel, unsigned x0, unsigned y0, unsigned size) {
  w.insert(w.end(), {enc::LDC(channel), enc::LSM(07777), enc::LWM(lwm::Z), enc::LUM(lum::EBA),
                     enc::LEB(1), enc::LLB(1), enc::LEC(x0), enc::LEA(x0), enc::LLA(y0)});
  for (unsigned r = 0; r < size; ++r) {
    for (unsigned c = 0; c < size; ++c)
      w.push_back(enc::WID((x0 + c + 3 * (y0 + r) + channel) & 0377));
    w.push_back(enc::SLU(lum::LBA | lum::EC));
  }
}

std::vector<Word> frameWords() {
  std::vector<Word> w;
  for (unsigned by = 0; by < 512; by += 64) {
    for (unsigned bx = 0; bx < 512; bx += 64) {
      for (unsigned ch : {1u, 2u, 4u}) box(w, ch, bx, by, 64);
    }
  }
  return w;
}

// A long WID stream along one line (LUM EBA, Eb 1): the fast path's best case.
void BM_WidStream(benchmark::State& state) {
  std::vector<Word> w{enc::LDC(1), enc::LSM(07777), enc::LWM(lwm::Z), enc::LUM(lum::EBA),
                      enc::LEB(1), enc::LEA(0),     enc::LLA(0)};
  for (int i = 0; i < 1 << 20; ++i) w.push_back(enc::WID(unsigned(i) & 0377));
  Device d;
  for (auto _ : state) {
    d.execute(w);
    benchmark::DoNotOptimize(d.memory().plane(0).data());
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(w.size()));
}
BENCHMARK(BM_WidStream)->Unit(benchmark::kMillisecond);

// ULISP's full-screen loop: 512 WID words and an SLU per line, 512 lines, three channels at once.
void BM_WidFullScreenRows(benchmark::State& state) {
  std::vector<Word> w{enc::LDC(7),        enc::LSM(07777), enc::LWM(lwm::Z),
                      enc::LUM(lum::EBA), enc::LEB(1),     enc::LLB(1),
                      enc::LEC(0),        enc::LEA(0),     enc::LLA(0)};
  for (unsigned y = 0; y < 512; ++y) {
    for (unsigned x = 0; x < 512; ++x) w.push_back(enc::WID((x ^ y) & 0377));
    w.push_back(enc::SLU(lum::LBA | lum::EC));
  }
  Device d;
  for (auto _ : state) {
    d.execute(w);
    benchmark::DoNotOptimize(d.memory().plane(0).data());
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(w.size()));
}
BENCHMARK(BM_WidFullScreenRows)->Unit(benchmark::kMillisecond);

// One 64 x 64 box in the box writer's form: 12,507 words.
void BM_Box64(benchmark::State& state) {
  std::vector<Word> w;
  for (unsigned ch : {1u, 2u, 4u}) box(w, ch, 192, 256, 64);
  Device d;
  for (auto _ : state) {
    d.execute(w);
    benchmark::DoNotOptimize(d.memory().plane(0).data());
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(w.size()));
}
BENCHMARK(BM_Box64)->Unit(benchmark::kMicrosecond);

// A whole 512 x 512 frame: 64 boxes, 800,448 words.
void BM_Frame512(benchmark::State& state) {
  const std::vector<Word> w = frameWords();
  Device d;
  for (auto _ : state) {
    d.execute(w);
    benchmark::DoNotOptimize(d.memory().plane(0).data());
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(w.size()));
}
BENCHMARK(BM_Frame512)->Unit(benchmark::kMillisecond);

// The video output of a full frame, reusing the frame's storage (a live view's per-box cost).
void BM_VideoOutput(benchmark::State& state) {
  Device d(state.range(0) ? Config::maryland() : Config::standard());
  d.execute(frameWords());
  VideoFrame f;
  for (auto _ : state) {
    d.video(f);
    benchmark::DoNotOptimize(f.rgb.data());
  }
}
BENCHMARK(BM_VideoOutput)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The frame's words and then its video output, as one TEMPUS frame costs on the device side.
void BM_FrameAndVideo(benchmark::State& state) {
  const std::vector<Word> w = frameWords();
  Device d;
  VideoFrame f;
  for (auto _ : state) {
    d.execute(w);
    d.video(f);
    benchmark::DoNotOptimize(f.rgb.data());
  }
}
BENCHMARK(BM_FrameAndVideo)->Unit(benchmark::kMillisecond);

}  // namespace
