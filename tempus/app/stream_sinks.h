#pragma once
// Sinks that stream a frame too large for the device straight to files, box by box, so memory is
// bounded by the boxes in flight (the speed-and-scale issue's large images): the image coded by
// encode8, and the cell records as a tiled OpenEXR file.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <imageio/image_stream.h>
#include <tempus/box_sink.h>
#include <tempus/shading.h>

namespace tempus::app {

class StreamImageSink : public BoxSink {
 public:
  // Starts the scene's image in `out` (which must outlive the sink); false with `error` set.
  bool open(fileio::OutputFile& out, const Scene& scene, const imageio::Metadata& metadata,
            std::string& error);
  void deliver(const BoxPlace& place, const BufferBox& box) override;
  // Ends the image and the output's content (the caller commits it); false on any failure.
  bool finish(std::string& error);

 private:
  std::unique_ptr<imageio::ImageStream> m_stream;
  std::vector<std::uint8_t> m_bytes;
  std::string m_error;
};

class StreamRecordsSink : public BoxSink {
 public:
  bool open(fileio::OutputFile& out, const Scene& scene, const imageio::Metadata& metadata,
            std::string& error);
  void deliver(const BoxPlace& place, const BufferBox& box) override;
  bool finish(std::string& error);

 private:
  const Scene* m_scene = nullptr;
  std::unique_ptr<imageio::ImageStream> m_stream;
  std::vector<std::uint32_t> m_values;
  std::vector<LightReach> m_reach;
  std::size_t m_channels = 0;
  std::string m_error;
};

}  // namespace tempus::app
