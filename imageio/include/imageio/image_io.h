#pragma once
// The one image-I/O module: every image file the project reads or writes goes through here. The
// work is done by OpenImageIO in the image module (libtempus-imageio.so), which these functions
// load the first time they are called: a program that reads and writes no image never maps
// OpenImageIO, and libraries, unit tests and benchmarks never load it. When the module cannot be
// loaded each function fails like any other I/O failure, its error saying why.
//
// Every file is written through fileio (fileio/output_file.h): OpenImageIO encodes into an
// OutputFile, every byte checked, and the file appears only when it is committed, so a failure
// never leaves a partial file behind. The functions that take an OutputFile end its content but
// do not commit it: a run with several outputs commits them together (fileio/commit_group.h).
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fileio/output_file.h>

namespace imageio {

// What a file says about what it holds, in its header. Nothing here is a time stamp, so the same
// content gives the same bytes.
struct Metadata {
  // "sRGB" for display codes meant for a monitor (a PNG gets the sRGB chunk with the gAMA and cHRM
  // the PNG specification pairs with it; another format the name OpenImageIO gives it), "linear"
  // for scene values, or empty for values that are no colour (records).
  std::string colourSpace;
  std::vector<std::pair<std::string, std::string>> text;  // PNG tEXt chunks, EXR string attributes
  // 4x4 matrices, row-major, as OpenEXR's m44f attributes (formats without matrices drop them).
  std::vector<std::pair<std::string, std::array<float, 16>>> matrices;
};

// 8-bit pixels, interleaved channels, row 0 at the top (as image files store them).
struct Image {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<std::uint8_t> pixels;  // width * height * channels
  Metadata metadata;                 // written with the image (readImage leaves it empty)

  std::uint8_t* row(int y) { return pixels.data() + std::size_t(y) * width * channels; }
  const std::uint8_t* row(int y) const { return pixels.data() + std::size_t(y) * width * channels; }
};

// Writes an image into `out` in the format its path's extension names (PNG, TIFF, JPEG, PPM, ...).
// Returns false and sets `error` ("cannot write 'x.png': ...") on failure.
bool writeImage(fileio::OutputFile& out, const Image& image, std::string& error);
// The same into a file of its own, created and committed here; on failure no file is left.
bool writeImage(const std::string& path, const Image& image, std::string& error);

// Reads any format OpenImageIO reads, converted to 8 bits per channel.
std::optional<Image> readImage(const std::string& path, std::string& error);

// What an image file's header says: its colour space, string attributes (PNG text chunks) and
// 4x4 float matrices. Nothing, with `error` set, when it cannot be read.
std::optional<Metadata> readMetadata(const std::string& path, std::string& error);

// An animated GIF, one frame per image (all the same size), each shown `delayCentiseconds`.
// `frameDone(done, total)`, when given, is called after each frame; false stops the encoding
// (the output fails, `error` is "stopped").
bool writeGif(fileio::OutputFile& out, const std::vector<Image>& frames, int delayCentiseconds,
              std::string& error, const std::function<bool(int, int)>& frameDone = {});

// One channel of a multichannel OpenEXR file: FLOAT or UINT, width * height values, row 0 first.
struct Channel {
  enum class Type { Float, Uint };
  std::string name;
  Type type = Type::Float;
  std::vector<float> floats;
  std::vector<std::uint32_t> uints;
};

struct ChannelImage {
  int width = 0;
  int height = 0;
  std::vector<Channel> channels;
  Metadata metadata;  // written with the channels (readExr fills only `text`)
  const Channel* find(const std::string& name) const;
};

// Writes the channels, in the order given, to an OpenEXR file (OpenEXR may store them sorted;
// read them back by name).
bool writeExr(fileio::OutputFile& out, const ChannelImage& image, std::string& error);
std::optional<ChannelImage> readExr(const std::string& path, std::string& error);

}  // namespace imageio
