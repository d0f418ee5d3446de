#pragma once
// The program's wiring between the box writer and the device: a word sink that feeds several
// sinks at once (the device and a trace), the device configuration for a layout, and the image
// the file gets: the W x H window of the video output whose bottom-left is device (0, 0)
// (docs/renderer.md, "Screen conventions": Device).
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include <grinnell/device/config.h>
#include <grinnell/device/device.h>
#include <grinnell/protocol/word_sink.h>
#include <imageio/image_io.h>
#include <tempus/box_writer.h>

namespace tempus::app {

// Every word and mark goes to each sink in turn. A host read is answered by the first sink (the
// device); the others only record it.
class WordTee : public grinnell::protocol::WordSink {
 public:
  explicit WordTee(std::vector<grinnell::protocol::WordSink*> sinks) : m_sinks(std::move(sinks)) {}
  using grinnell::protocol::WordSink::write;
  void write(std::span<const grinnell::protocol::Word> words) override;
  void mark(const grinnell::protocol::BoxMark& box) override;
  std::size_t read(std::span<grinnell::protocol::Word> out) override;

 private:
  std::vector<grinnell::protocol::WordSink*> m_sinks;
};

grinnell::device::Config deviceConfig(DeviceLayout layout);

// The width x height window of the video output whose bottom-left is device (0, 0), row 0 at the
// top (the window must fit the displayed frame: boxWriterRefusal() says so).
imageio::Image videoWindow(const grinnell::device::Device& device, int width, int height);

}  // namespace tempus::app
