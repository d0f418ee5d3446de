// The image module: OpenImageIO behind the seam of ../src/codec.h. Only the module's sources
// (this file, oiio_stream.cpp and output_proxy.cpp) see OpenImageIO: its headers bundle their own
// fmt, and loading it maps about 260 shared libraries, so the programs load this module only when
// they read or write an image (docs/architecture.md, "The image module").
#include <cstring>
#include <memory>

#include <OpenImageIO/imageio.h>

#include "codec.h"
#include "oiio_stream.h"
#include "output_proxy.h"

namespace imageio {
namespace {

using detail::OutputProxy;
using OIIO::ImageInput;
using OIIO::ImageOutput;
using OIIO::ImageSpec;
using OIIO::TypeDesc;

bool encodeImage(codec::Output& out, const Image& image, std::string& error) {
  OutputProxy proxy(out);
  auto encoder = detail::openEncoder(out, proxy, error);
  if (!encoder) return false;
  ImageSpec spec(image.width, image.height, image.channels, TypeDesc::UINT8);
  detail::applyMetadata(spec, image.metadata, encoder->format_name());
  const bool ok =
      encoder->open(out.path(), spec) && encoder->write_image(TypeDesc::UINT8, image.pixels.data());
  return detail::finishEncoder(*encoder, ok, out, error);
}

std::optional<Image> decodeImage(const std::string& path, std::string& error) {
  auto in = ImageInput::open(path);
  if (!in) {
    error = "cannot read '" + path + "': " + OIIO::geterror();
    return std::nullopt;
  }
  const ImageSpec& spec = in->spec();
  Image image;
  image.width = spec.width;
  image.height = spec.height;
  image.channels = spec.nchannels;
  image.pixels.resize(std::size_t(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, TypeDesc::UINT8, image.pixels.data())) {
    error = "cannot read '" + path + "': " + in->geterror();
    return std::nullopt;
  }
  in->close();
  return image;
}

std::optional<Metadata> decodeMetadata(const std::string& path, std::string& error) {
  auto in = ImageInput::open(path);
  if (!in) {
    error = "cannot read '" + path + "': " + OIIO::geterror();
    return std::nullopt;
  }
  Metadata m;
  const ImageSpec& spec = in->spec();
  for (const OIIO::ParamValue& p : spec.extra_attribs) {
    if (p.name() == "oiio:ColorSpace") {
      m.colourSpace = p.get_string();
    } else if (p.type() == TypeDesc::STRING) {
      m.text.emplace_back(p.name().string(), p.get_string());
    } else if (p.type() == OIIO::TypeMatrix44) {
      std::array<float, 16> values{};
      std::memcpy(values.data(), p.data(), sizeof values);
      m.matrices.emplace_back(p.name().string(), values);
    }
  }
  in->close();
  return m;
}

bool encodeGif(codec::Output& out, const std::vector<Image>& frames, int delayCentiseconds,
               std::string& error, const std::function<bool(int, int)>& frameDone) {
  if (frames.empty()) {
    out.fail("no frames");
    error = out.error();
    return false;
  }
  OutputProxy proxy(out);
  auto encoder = detail::openEncoder(out, proxy, error);
  if (!encoder) return false;
  bool ok = true;
  for (std::size_t i = 0; i < frames.size() && ok; ++i) {
    const Image& f = frames[i];
    ImageSpec spec(f.width, f.height, f.channels, TypeDesc::UINT8);
    const int fps[2] = {100, delayCentiseconds > 0 ? delayCentiseconds : 1};
    spec.attribute("FramesPerSecond", TypeDesc::TypeRational, fps);
    spec.attribute("oiio:LoopCount", 0);
    ok = encoder->open(out.path(), spec,
                       i == 0 ? ImageOutput::Create : ImageOutput::AppendSubimage) &&
         encoder->write_image(TypeDesc::UINT8, f.pixels.data());
    if (ok && frameDone && !frameDone(int(i) + 1, int(frames.size()))) {
      encoder->close();
      out.fail("stopped");
      error = "stopped";
      return false;
    }
  }
  return detail::finishEncoder(*encoder, ok, out, error);
}

bool encodeExr(codec::Output& out, const ChannelImage& image, std::string& error) {
  OutputProxy proxy(out);
  auto encoder = detail::openEncoder(out, proxy, error);
  if (!encoder) return false;
  const int n = int(image.channels.size());
  ImageSpec spec(image.width, image.height, n, TypeDesc::FLOAT);
  spec.channelnames.clear();
  spec.channelformats.clear();
  for (const Channel& c : image.channels) {
    spec.channelnames.push_back(c.name);
    spec.channelformats.push_back(c.type == Channel::Type::Float ? TypeDesc::FLOAT
                                                                 : TypeDesc::UINT32);
  }
  spec.alpha_channel = -1;
  spec.z_channel = -1;
  spec.attribute("compression", "zip");
  detail::applyMetadata(spec, image.metadata, encoder->format_name());
  // Both channel types are 4 bytes: interleave them into one native buffer.
  const std::size_t pixels = std::size_t(image.width) * image.height;
  std::vector<std::uint32_t> buffer(pixels * std::size_t(n));
  for (int c = 0; c < n; ++c) {
    const Channel& ch = image.channels[std::size_t(c)];
    for (std::size_t i = 0; i < pixels; ++i) {
      std::uint32_t bits = 0;
      if (ch.type == Channel::Type::Float) {
        std::memcpy(&bits, &ch.floats[i], 4);
      } else {
        bits = ch.uints[i];
      }
      buffer[i * std::size_t(n) + std::size_t(c)] = bits;
    }
  }
  const bool ok =
      encoder->open(out.path(), spec) && encoder->write_image(TypeDesc::UNKNOWN, buffer.data());
  return detail::finishEncoder(*encoder, ok, out, error);
}

std::optional<ChannelImage> decodeExr(const std::string& path, std::string& error) {
  auto in = ImageInput::open(path);
  if (!in) {
    error = "cannot read '" + path + "': " + OIIO::geterror();
    return std::nullopt;
  }
  const ImageSpec& spec = in->spec();
  ChannelImage image;
  image.width = spec.width;
  image.height = spec.height;
  const std::size_t pixels = std::size_t(spec.width) * spec.height;
  for (int c = 0; c < spec.nchannels; ++c) {
    Channel ch;
    ch.name = spec.channelnames[std::size_t(c)];
    const TypeDesc t = spec.channelformat(c);
    if (t == TypeDesc::UINT32 || t == TypeDesc::INT32) {
      ch.type = Channel::Type::Uint;
      ch.uints.resize(pixels);
      if (!in->read_image(0, 0, c, c + 1, TypeDesc::UINT32, ch.uints.data())) {
        error = "cannot read '" + path + "': " + in->geterror();
        return std::nullopt;
      }
    } else {
      ch.type = Channel::Type::Float;
      ch.floats.resize(pixels);
      if (!in->read_image(0, 0, c, c + 1, TypeDesc::FLOAT, ch.floats.data())) {
        error = "cannot read '" + path + "': " + in->geterror();
        return std::nullopt;
      }
    }
    image.channels.push_back(std::move(ch));
  }
  for (const OIIO::ParamValue& p : spec.extra_attribs) {
    if (p.type() == TypeDesc::STRING)
      image.metadata.text.emplace_back(p.name().string(), p.get_string());
  }
  in->close();
  return image;
}

class OiioCodec final : public codec::Codec {
 public:
  bool writeImage(codec::Output& out, const Image& image, std::string& error) const override {
    return encodeImage(out, image, error);
  }
  std::optional<Image> readImage(const std::string& path, std::string& error) const override {
    return decodeImage(path, error);
  }
  std::optional<Metadata> readMetadata(const std::string& path, std::string& error) const override {
    return decodeMetadata(path, error);
  }
  bool writeGif(codec::Output& out, const std::vector<Image>& frames, int delayCentiseconds,
                std::string& error, const std::function<bool(int, int)>& frameDone) const override {
    return encodeGif(out, frames, delayCentiseconds, error, frameDone);
  }
  bool writeExr(codec::Output& out, const ChannelImage& image, std::string& error) const override {
    return encodeExr(out, image, error);
  }
  std::optional<ChannelImage> readExr(const std::string& path, std::string& error) const override {
    return decodeExr(path, error);
  }
  std::unique_ptr<ImageStream> openStream(codec::Output& out, const StreamSpec& spec,
                                          std::string& error) const override {
    return detail::openStream(out, spec, error);
  }
};

}  // namespace
}  // namespace imageio

extern "C" __attribute__((visibility("default"))) const imageio::codec::Codec*
TEMPUS_IMAGEIO_ENTRY() {
  static const imageio::OiioCodec codec;
  return &codec;
}
