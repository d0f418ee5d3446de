#pragma once
// What the box writer's tests share: boxes whose intensities are exact codes, scenes from
// tests/programs/scenes rendered in memory, and the device's picture as the file would get it.
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <grinnell/device/device.h>
#include <grinnell/device/device_sink.h>
#include <grinnell/protocol/word_sink.h>
#include <surfsup/reader.h>
#include <tempus/box_writer.h>
#include <tempus/buffer_box.h>
#include <tempus/frame_geometry.h>
#include <tempus/frame_sinks.h>
#include <tempus/renderer.h>
#include <tempus/scene.h>

namespace tempus::testing {

// The 8-bit code of channel c (0 red, 1 green, 2 blue) of pixel (x, y) in a synthetic box: every
// value 0-255 occurs, and neighbouring pixels and channels differ.
inline unsigned codeAt(int x, int y, int c) { return unsigned(x * 5 + y * 11 + c * 67 + 3) % 256u; }

// A box over `r` whose intensity channel c at (x, y) is codeAt(x, y, c) / 255, which encode8
// turns back into exactly that code.
inline BufferBox syntheticBox(const PixelRect& r) {
  BufferBox b;
  b.allocate(r, 0);
  for (int y = r.y0; y < r.y1; ++y) {
    for (int x = r.x0; x < r.x1; ++x) {
      b.intensity[b.index(x, y)] =
          Vec3(codeAt(x, y, 0) / 255.0, codeAt(x, y, 1) / 255.0, codeAt(x, y, 2) / 255.0);
    }
  }
  return b;
}

inline std::string scenePath(const std::string& name) {
  return std::string(TEMPUS_SOURCE_DIR) + "/tests/programs/scenes/" + name;
}

inline Scene loadTestScene(const std::string& name, const SceneOverrides& overrides = {}) {
  surfsup::SymbolTable table;
  surfsup::Diagnostics diagnostics;
  const bool read = surfsup::load(scenePath(name), table, diagnostics);
  EXPECT_TRUE(read && !diagnostics.hasErrors()) << diagnostics.str();
  std::optional<Scene> scene = buildScene(table, overrides, diagnostics);
  EXPECT_TRUE(scene.has_value()) << diagnostics.str();
  return scene ? *scene : Scene{};
}

// The W x H window of the video output whose bottom-left is device (0, 0), row 0 at the top: what
// `tempus render` writes to the file.
inline std::vector<std::uint8_t> videoWindow(const grinnell::device::Device& device, int width,
                                             int height) {
  const grinnell::device::VideoFrame f = device.video();
  std::vector<std::uint8_t> out;
  for (int row = f.height - height; row < f.height; ++row) {
    out.insert(out.end(), f.pixel(0, row), f.pixel(0, row) + 3 * std::size_t(width));
  }
  return out;
}

inline grinnell::device::Config configFor(DeviceLayout layout) {
  return layout == DeviceLayout::Maryland ? grinnell::device::Config::maryland()
                                          : grinnell::device::Config::standard();
}

// One render of a scene, both through the device (the box writer's words, also kept in a word
// buffer) and through the direct path (ImageSink).
struct DeviceRender {
  std::vector<std::uint8_t> video;   // the device's picture, W x H, row 0 at the top
  std::vector<std::uint8_t> direct;  // ImageSink's picture
  grinnell::protocol::WordBuffer words;
  grinnell::device::Counters counters;
  int width = 0, height = 0;
  std::vector<BoxPlace> order;
};

inline DeviceRender renderThroughDevice(const Scene& scene, const BoxWriterOptions& options,
                                        int threads = 1, BoxOrder order = BoxOrder::RowMajor) {
  DeviceRender r;
  r.width = scene.width;
  r.height = scene.height;
  grinnell::device::Device device(configFor(options.layout));
  device.setStrict(true);
  grinnell::device::DeviceSink deviceSink(device);

  // The device and the word buffer both receive every word and mark.
  class Both : public grinnell::protocol::WordSink {
   public:
    Both(grinnell::protocol::WordSink& a, grinnell::protocol::WordSink& b) : m_a(a), m_b(b) {}
    using grinnell::protocol::WordSink::write;
    void write(std::span<const grinnell::protocol::Word> w) override {
      m_a.write(w);
      m_b.write(w);
    }
    void mark(const grinnell::protocol::BoxMark& m) override {
      m_a.mark(m);
      m_b.mark(m);
    }

   private:
    grinnell::protocol::WordSink& m_a;
    grinnell::protocol::WordSink& m_b;
  } both(deviceSink, r.words);

  BoxWriter writer(both, options);
  ImageSink image;
  TeeSink tee({&writer, &image});
  RenderOptions ro;
  ro.threads = threads;
  ro.order = order;
  renderFrame(scene, prepareFrame(scene), tee, ro);
  EXPECT_TRUE(writer.ok()) << writer.error();
  EXPECT_FALSE(device.halted()) << (device.halted() ? device.haltEvent()->str() : "");
  r.video = videoWindow(device, scene.width, scene.height);
  r.direct = image.rgb();
  r.counters = device.counters();
  r.order = boxOrder(scene, order);
  return r;
}

}  // namespace tempus::testing
