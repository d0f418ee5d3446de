#pragma once
// The image module's streamed output (imageio/image_stream.h says what a stream does).
#include <memory>
#include <string>

#include "codec.h"
#include "imageio/image_stream.h"

namespace imageio::detail {

// Starts the image in `out`, in the format its path's extension names; `out` must outlive it.
std::unique_ptr<ImageStream> openStream(codec::Output& out, const StreamSpec& spec,
                                        std::string& error);

}  // namespace imageio::detail
