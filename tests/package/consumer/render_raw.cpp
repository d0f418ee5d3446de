// render_raw SCENE OUT: reads a SurfsUp scene, renders it box by box through the box writer into
// the emulated GMR-27, and writes the device's video output for the image as raw RGB bytes (rows
// from the top, three bytes a pixel). Uses only the installed Tempus package.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include <fileio/output_file.h>
#include <grinnell/device/device.h>
#include <grinnell/device/device_sink.h>
#include <surfsup/diagnostics.h>
#include <surfsup/reader.h>
#include <surfsup/symbol_table.h>
#include <tempus/box_writer.h>
#include <tempus/frame_geometry.h>
#include <tempus/renderer.h>
#include <tempus/scene.h>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: render_raw SCENE OUT\n";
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
  tempus::renderFrame(*scene, geometry, writer, options);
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
