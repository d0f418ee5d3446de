// render_raw SCENE OUT [--outlines]: reads a SurfsUp scene, renders it box by box through the box
// writer into the emulated GMR-27 (with --outlines, each box's outline and number drawn on the
// overlay after it, as tempus render --outlines draws them), and writes the device's video output
// for the image as raw RGB bytes (rows from the top, three bytes a pixel). Uses only the
// installed Tempus package.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fileio/output_file.h>
#include <grinnell/device/device.h>
#include <grinnell/device/device_sink.h>
#include <grinnell/protocol/word_sink.h>
#include <surfsup/diagnostics.h>
#include <surfsup/reader.h>
#include <surfsup/symbol_table.h>
#include <tempus/box_sink.h>
#include <tempus/box_writer.h>
#include <tempus/frame_geometry.h>
#include <tempus/renderer.h>
#include <tempus/scene.h>
#include <tempus/teaching/box_overlay.h>

namespace {

// The box writer, then the box's outline and number on the overlay.
class OutlinedBoxes : public tempus::BoxSink {
 public:
  OutlinedBoxes(tempus::BoxWriter& writer, grinnell::protocol::WordSink& words)
      : m_writer(writer), m_words(words) {}
  void beginFrame(const tempus::Scene& scene, const std::vector<tempus::BoxPlace>& order) override {
    m_height = scene.height;
    m_writer.beginFrame(scene, order);
  }
  void deliver(const tempus::BoxPlace& place, const tempus::BufferBox& box) override {
    m_writer.deliver(place, box);
    m_words.write(tempus::boxOutlineWords(place, m_height, tempus::DeviceLayout::Default));
  }
  void endFrame() override { m_writer.endFrame(); }

 private:
  tempus::BoxWriter& m_writer;
  grinnell::protocol::WordSink& m_words;
  int m_height = 0;
};

}  // namespace

int main(int argc, char** argv) {
  const bool outlines = argc == 4 && std::string(argv[3]) == "--outlines";
  if (argc != 3 && !outlines) {
    std::cerr << "usage: render_raw SCENE OUT [--outlines]\n";
    return 2;
  }
  surfsup::SymbolTable table;
  surfsup::Diagnostics diagnostics;
  std::optional<tempus::Scene> scene;
  if (surfsup::load(argv[1], table, diagnostics) && !diagnostics.hasErrors()) {
    scene = tempus::buildScene(table, tempus::SceneOverrides{}, diagnostics);
  }
  std::cerr << diagnostics.str();
  if (!scene) return 2;

  grinnell::device::Device device;
  grinnell::device::DeviceSink words(device);
  tempus::BoxWriter writer(words);
  const tempus::FrameGeometry geometry = tempus::prepareFrame(*scene);
  tempus::RenderOptions options;
  options.threads = 2;
  OutlinedBoxes outlined(writer, words);
  if (outlines) {
    tempus::renderFrame(*scene, geometry, outlined, options);
  } else {
    tempus::renderFrame(*scene, geometry, writer, options);
  }
  if (!writer.ok()) {
    std::cerr << "render_raw: the box writer stopped: " << writer.error() << "\n";
    return 1;
  }
  const std::vector<std::uint8_t> rgb = device.video().window(scene->width, scene->height);

  std::string error;
  std::unique_ptr<fileio::OutputFile> out = fileio::OutputFile::create(argv[2], error);
  if (!out || !out->write(rgb.data(), rgb.size()) || !out->commit(error)) {
    std::cerr << "render_raw: " << (error.empty() && out ? out->error() : error) << "\n";
    return 1;
  }
  std::printf("%dx%d\n", scene->width, scene->height);
  return 0;
}
