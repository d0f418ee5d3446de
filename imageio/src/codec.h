#pragma once
// The seam between imageio's front (linked into every program that may read or write an image)
// and the image module, the shared object that holds OpenImageIO (libtempus-imageio.so, built
// from imageio/oiio/). The front loads the module with dlopen the first time an image is read or
// written, so a program that reads and writes none never maps OpenImageIO and its 260 shared
// libraries (docs/architecture.md, "The image module"; docs/performance.md, "Start-up").
//
// Both sides are built together, by the same compiler, against the same libstdc++, so the seam is
// C++: one exported C function returns the module's Codec, and standard containers cross it. The
// module writes no file itself: it encodes into an Output, which the front makes from the
// program's fileio::OutputFile, so every image is still written the one way every output is.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "imageio/image_io.h"
#include "imageio/image_stream.h"

namespace imageio::codec {

// The file an encoder writes, as the module sees it: the calls of fileio::OutputFile it needs
// (fileio/output_file.h says what each does).
class Output {
 public:
  virtual const std::string& path() const = 0;
  virtual bool writeAt(const void* data, std::size_t size, std::uint64_t offset) = 0;
  virtual std::size_t readAt(void* data, std::size_t size, std::uint64_t offset) = 0;
  virtual std::uint64_t size() const = 0;
  virtual void fail(const std::string& why) = 0;
  virtual const std::string& error() const = 0;
  virtual bool complete(std::string& error) = 0;

 protected:
  ~Output() = default;
};

// What the module does: the functions of image_io.h and image_stream.h, each writing into an
// Output instead of an OutputFile.
class Codec {
 public:
  virtual bool writeImage(Output& out, const Image& image, std::string& error) const = 0;
  virtual std::optional<Image> readImage(const std::string& path, std::string& error) const = 0;
  virtual std::optional<Metadata> readMetadata(const std::string& path,
                                               std::string& error) const = 0;
  virtual bool writeGif(Output& out, const std::vector<Image>& frames, int delayCentiseconds,
                        std::string& error,
                        const std::function<bool(int, int)>& frameDone) const = 0;
  virtual bool writeExr(Output& out, const ChannelImage& image, std::string& error) const = 0;
  virtual std::optional<ChannelImage> readExr(const std::string& path,
                                              std::string& error) const = 0;
  // `out` must outlive the stream.
  virtual std::unique_ptr<ImageStream> openStream(Output& out, const StreamSpec& spec,
                                                  std::string& error) const = 0;

 protected:
  ~Codec() = default;
};

}  // namespace imageio::codec

// The module's one exported symbol. Its name carries the seam's version: a module built from
// another version of this header is refused at load time rather than called wrongly.
#define TEMPUS_IMAGEIO_ENTRY tempus_imageio_codec_1
#define TEMPUS_IMAGEIO_ENTRY_NAME "tempus_imageio_codec_1"
extern "C" const imageio::codec::Codec* TEMPUS_IMAGEIO_ENTRY();
