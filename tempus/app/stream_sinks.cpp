#include "stream_sinks.h"

#include <tempus/encode8.h>
#include <tempus/frame_sinks.h>

namespace tempus::app {

bool StreamImageSink::open(fileio::OutputFile& out, const Scene& scene,
                           const imageio::Metadata& metadata, std::string& error) {
  imageio::StreamSpec spec;
  spec.width = scene.width;
  spec.height = scene.height;
  spec.channels = {"R", "G", "B"};
  spec.formats.assign(3, imageio::StreamSpec::Format::Uint8);
  spec.boxSize = scene.boxSize;
  spec.metadata = metadata;
  m_stream = imageio::ImageStream::open(out, spec, error);
  return m_stream != nullptr;
}

void StreamImageSink::deliver(const BoxPlace& place, const BufferBox& box) {
  if (!m_error.empty()) return;
  const PixelRect& r = place.rect;
  m_bytes.resize(std::size_t(r.x1 - r.x0) * std::size_t(r.y1 - r.y0) * 3);
  // A row's intensities are its pixels' channels side by side, as the bytes are.
  const std::size_t row = std::size_t(r.x1 - r.x0) * 3;
  static_assert(sizeof(Vec3) == 3 * sizeof(double));
  for (int y = r.y0; y < r.y1; ++y) {
    const double* I = &box.intensity[box.index(r.x0, y)].r;
    encode8Row(I, m_bytes.data() + std::size_t(y - r.y0) * row, row);
  }
  m_stream->write(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0, m_bytes.data(), m_error);
}

bool StreamImageSink::finish(std::string& error) {
  if (!m_error.empty()) {
    error = m_error;
    m_stream.reset();  // fails the output, so it is never committed
    return false;
  }
  return m_stream->finish(error);
}

bool StreamRecordsSink::open(fileio::OutputFile& out, const Scene& scene,
                             const imageio::Metadata& metadata, std::string& error) {
  m_scene = &scene;
  imageio::StreamSpec spec;
  spec.width = scene.width;
  spec.height = scene.height;
  spec.boxSize = scene.boxSize;
  spec.metadata = metadata;
  for (const auto& [name, isUint] : recordChannels(scene)) {
    spec.channels.push_back(name);
    spec.formats.push_back(isUint ? imageio::StreamSpec::Format::Uint32
                                  : imageio::StreamSpec::Format::Float);
  }
  m_channels = spec.channels.size();
  m_stream = imageio::ImageStream::open(out, spec, error);
  return m_stream != nullptr;
}

void StreamRecordsSink::deliver(const BoxPlace& place, const BufferBox& box) {
  if (!m_error.empty()) return;
  const PixelRect& r = place.rect;
  m_values.resize(std::size_t(r.x1 - r.x0) * std::size_t(r.y1 - r.y0) * m_channels);
  std::size_t k = 0;
  for (int y = r.y0; y < r.y1; ++y) {
    for (int x = r.x0; x < r.x1; ++x, k += m_channels) {
      cellRecordValues(*m_scene, box, box.index(x, y), m_reach, m_values.data() + k);
    }
  }
  m_stream->write(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0, m_values.data(), m_error);
}

bool StreamRecordsSink::finish(std::string& error) {
  if (!m_error.empty()) {
    error = m_error;
    m_stream.reset();
    return false;
  }
  return m_stream->finish(error);
}

}  // namespace tempus::app
