// imageio's front: each call loads the image module on first use (codec_loader.h) and hands it the
// program's OutputFile. No OpenImageIO here: a program that reads and writes no image never maps it.
#include "imageio/image_io.h"

#include "codec_loader.h"

namespace imageio {

using detail::codecFor;
using detail::FileOutput;
using detail::loadCodec;

namespace {

// loadCodec() for reading `path`: `error` is "cannot read 'path': why" when it cannot be loaded.
const codec::Codec* codecToRead(const std::string& path, std::string& error) {
  std::string why;
  const codec::Codec* codec = loadCodec(why);
  if (!codec) error = "cannot read '" + path + "': " + why;
  return codec;
}

}  // namespace

bool writeImage(fileio::OutputFile& out, const Image& image, std::string& error) {
  const codec::Codec* codec = codecFor(out, error);
  if (!codec) return false;
  FileOutput output(out);
  return codec->writeImage(output, image, error);
}

bool writeImage(const std::string& path, const Image& image, std::string& error) {
  auto out = fileio::OutputFile::create(path, error);
  return out && writeImage(*out, image, error) && out->commit(error);
}

std::optional<Image> readImage(const std::string& path, std::string& error) {
  const codec::Codec* codec = codecToRead(path, error);
  if (!codec) return std::nullopt;
  return codec->readImage(path, error);
}

std::optional<Metadata> readMetadata(const std::string& path, std::string& error) {
  const codec::Codec* codec = codecToRead(path, error);
  if (!codec) return std::nullopt;
  return codec->readMetadata(path, error);
}

bool writeGif(fileio::OutputFile& out, const std::vector<Image>& frames, int delayCentiseconds,
              std::string& error, const std::function<bool(int, int)>& frameDone) {
  const codec::Codec* codec = codecFor(out, error);
  if (!codec) return false;
  FileOutput output(out);
  return codec->writeGif(output, frames, delayCentiseconds, error, frameDone);
}

const Channel* ChannelImage::find(const std::string& name) const {
  for (const Channel& c : channels) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

bool writeExr(fileio::OutputFile& out, const ChannelImage& image, std::string& error) {
  const codec::Codec* codec = codecFor(out, error);
  if (!codec) return false;
  FileOutput output(out);
  return codec->writeExr(output, image, error);
}

std::optional<ChannelImage> readExr(const std::string& path, std::string& error) {
  const codec::Codec* codec = codecToRead(path, error);
  if (!codec) return std::nullopt;
  return codec->readExr(path, error);
}

}  // namespace imageio
