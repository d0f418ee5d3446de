// The image module's streamed output (image_stream.h): boxes to OpenImageIO's tiles or bands of
// scanlines, through the program's OutputFile.
#include "oiio_stream.h"

#include <cstring>
#include <map>

#include <OpenImageIO/imageio.h>

#include "output_proxy.h"

namespace imageio {

using detail::OutputProxy;
using OIIO::ImageOutput;
using OIIO::ImageSpec;
using OIIO::TypeDesc;

namespace {

TypeDesc typeOf(StreamSpec::Format f) {
  switch (f) {
    case StreamSpec::Format::Uint8: return TypeDesc::UINT8;
    case StreamSpec::Format::Float: return TypeDesc::FLOAT;
    case StreamSpec::Format::Uint32: return TypeDesc::UINT32;
  }
  return TypeDesc::UINT8;
}

std::size_t sizeOf(StreamSpec::Format f) { return f == StreamSpec::Format::Uint8 ? 1 : 4; }

class OiioStream : public ImageStream {
 public:
  OiioStream(codec::Output& file, std::unique_ptr<OutputProxy> proxy, const StreamSpec& spec,
             std::unique_ptr<ImageOutput> out, bool tiled)
      : m_file(file),
        m_proxy(std::move(proxy)),
        m_spec(spec),
        m_out(std::move(out)),
        m_tiled(tiled) {
    for (auto f : spec.formats) m_pixelBytes += sizeOf(f);
    m_bandHeight = spec.boxSize;
  }
  // An unfinished stream's output is failed, so its owner never commits it.
  ~OiioStream() override {
    if (m_out) {
      m_file.fail("the image was not finished");
      m_out->close();
    }
  }

  bool tiled() const override { return m_tiled; }

  bool write(int x0, int y0, int w, int h, const void* data, std::string& error) override {
    if (!m_out) return fail("the file is closed", error);
    if (x0 < 0 || y0 < 0 || w <= 0 || h <= 0 || x0 + w > m_spec.width || y0 + h > m_spec.height) {
      return fail("a box lies outside the image", error);
    }
    m_received += std::size_t(w) * std::size_t(h);
    if (m_tiled) {
      // Each box is one tile. A box cut by the image's right or bottom edge goes out as a whole
      // tile, padded, since a partial region at the edge is not written reliably by every format.
      const int t = m_spec.boxSize;
      if (x0 % t != 0 || y0 % t != 0) return fail("a box is not on the tile grid", error);
      const void* tile = data;
      if (w != t || h != t) {
        m_tile.assign(std::size_t(t) * std::size_t(t) * m_pixelBytes, 0);
        const std::size_t rowBytes = std::size_t(w) * m_pixelBytes;
        for (int r = 0; r < h; ++r) {
          std::memcpy(m_tile.data() + std::size_t(r) * std::size_t(t) * m_pixelBytes,
                      static_cast<const unsigned char*>(data) + std::size_t(r) * rowBytes,
                      rowBytes);
        }
        tile = m_tile.data();
      }
      // Native data with explicit strides: the automatic stride of the UNKNOWN type is zero.
      const OIIO::stride_t xstride = OIIO::stride_t(m_pixelBytes);
      if (!m_out->write_tile(x0, y0, 0, TypeDesc::UNKNOWN, tile, xstride, xstride * t)) {
        return fail(m_out->geterror(), error);
      }
      return true;
    }
    // Scanline formats: gather the band, then write every complete band in order.
    const int bandY = (y0 / m_bandHeight) * m_bandHeight;
    Band& band = m_bands[bandY];
    const int bandRows = std::min(m_bandHeight, m_spec.height - bandY);
    if (band.pixels.empty())
      band.pixels.assign(std::size_t(bandRows) * std::size_t(m_spec.width) * m_pixelBytes, 0);
    const std::size_t rowBytes = std::size_t(w) * m_pixelBytes;
    for (int r = 0; r < h; ++r) {
      std::memcpy(band.pixels.data() +
                      (std::size_t(y0 - bandY + r) * std::size_t(m_spec.width) + std::size_t(x0)) *
                          m_pixelBytes,
                  static_cast<const unsigned char*>(data) + std::size_t(r) * rowBytes, rowBytes);
    }
    band.filled += std::size_t(w) * std::size_t(h);
    while (!m_bands.empty() && m_bands.begin()->first == m_nextBand) {
      Band& next = m_bands.begin()->second;
      const int rows = std::min(m_bandHeight, m_spec.height - m_nextBand);
      if (next.filled < std::size_t(rows) * std::size_t(m_spec.width)) break;
      if (!m_out->write_scanlines(m_nextBand, m_nextBand + rows, 0, TypeDesc::UNKNOWN,
                                  next.pixels.data())) {
        return fail(m_out->geterror(), error);
      }
      m_bands.erase(m_bands.begin());
      m_nextBand += rows;
    }
    return true;
  }

  bool finish(std::string& error) override {
    if (!m_out) return fail("the file is closed", error);
    const bool complete =
        m_received == std::size_t(m_spec.width) * std::size_t(m_spec.height) && m_bands.empty();
    if (!complete) m_file.fail("not every pixel arrived");
    const bool ok = detail::finishEncoder(*m_out, complete, m_file, error);
    m_out.reset();
    return ok;
  }

 private:
  struct Band {
    std::vector<unsigned char> pixels;
    std::size_t filled = 0;
  };
  bool fail(const std::string& why, std::string& error) {
    m_file.fail(why);
    error = m_file.error();
    return false;
  }

  codec::Output& m_file;
  std::unique_ptr<OutputProxy> m_proxy;
  StreamSpec m_spec;
  std::unique_ptr<ImageOutput> m_out;
  bool m_tiled = false;
  std::size_t m_pixelBytes = 0;
  int m_bandHeight = 64;
  int m_nextBand = 0;
  std::size_t m_received = 0;
  std::map<int, Band> m_bands;
  std::vector<unsigned char> m_tile;
};

}  // namespace

namespace detail {

std::unique_ptr<ImageStream> openStream(codec::Output& file, const StreamSpec& spec,
                                        std::string& error) {
  if (spec.channels.empty() || spec.channels.size() != spec.formats.size() || spec.width <= 0 ||
      spec.height <= 0 || spec.boxSize <= 0) {
    file.fail("bad image description");
    error = file.error();
    return nullptr;
  }
  auto proxy = std::make_unique<OutputProxy>(file);
  auto out = detail::openEncoder(file, *proxy, error);
  if (!out) return nullptr;
  ImageSpec s(spec.width, spec.height, int(spec.channels.size()), typeOf(spec.formats[0]));
  s.channelnames = spec.channels;
  bool uniform = true;
  for (auto f : spec.formats) uniform &= f == spec.formats[0];
  if (!uniform) {
    s.channelformats.clear();
    for (auto f : spec.formats) s.channelformats.push_back(typeOf(f));
  }
  s.alpha_channel = -1;
  s.z_channel = -1;
  // Tiles where the format has them and the box size is one it can use (TIFF needs multiples of
  // 16); a band of rows otherwise.
  const bool tiled = out->supports("tiles") && spec.boxSize % 16 == 0;
  if (tiled) {
    s.tile_width = spec.boxSize;
    s.tile_height = spec.boxSize;
    s.tile_depth = 1;
  }
  const std::string format = out->format_name();
  if (format == "openexr") s.attribute("compression", "zip");
  // Deflate at level 1 rather than libtiff's 6: the same pixels, a file about 9% larger, and
  // about a quarter of the compressor's time, which the delivering thread spends alone.
  if (format == "tiff") s.attribute("compression", "zip:1");
  detail::applyMetadata(s, spec.metadata, out->format_name());
  if (!out->open(file.path(), s)) {
    file.fail(out->geterror());
    error = file.error();
    return nullptr;
  }
  return std::make_unique<OiioStream>(file, std::move(proxy), spec, std::move(out), tiled);
}

}  // namespace detail

}  // namespace imageio
