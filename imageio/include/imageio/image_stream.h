#pragma once
// Streaming image output for frames too large to hold whole: the image arrives box by box and goes
// to the file as it comes. Formats that store tiles (TIFF, OpenEXR) take each box as a tile, in any
// order; the others (PNG, ...) take complete bands of rows, written in order as they fill, so
// memory stays bounded by the boxes in flight and the band being filled when boxes come row by row.
// The bytes go to a fileio::OutputFile as they are encoded (so memory stays bounded); finish()
// ends its content and the caller commits it, alone or with the run's other outputs.
#include <memory>
#include <string>
#include <vector>

#include <fileio/output_file.h>

#include "imageio/image_io.h"

namespace imageio {

struct StreamSpec {
  enum class Format { Uint8, Float, Uint32 };
  int width = 0;
  int height = 0;
  std::vector<std::string> channels;  // names, e.g. R G B, or the records' channel names
  std::vector<Format> formats;        // one per channel
  int boxSize = 64;                   // the tile size, and the height of a band
  Metadata metadata;                  // the file's header (image_io.h)
};

class ImageStream {
 public:
  // Starts the image in `out`, in the format its path's extension names. `out` must outlive the
  // stream.
  static std::unique_ptr<ImageStream> open(fileio::OutputFile& out, const StreamSpec& spec,
                                           std::string& error);
  virtual ~ImageStream() = default;
  // One box: w x h pixels at (x0, y0) (y from the top), each pixel its channels' native values
  // interleaved in channel order.
  virtual bool write(int x0, int y0, int w, int h, const void* data, std::string& error) = 0;
  // Ends the image and the output's content; false (and the output failed, so never committed)
  // when anything failed or some pixels never arrived.
  virtual bool finish(std::string& error) = 0;
  // Whether the file stores tiles (boxes go straight to it in any order).
  virtual bool tiled() const = 0;
};

}  // namespace imageio
