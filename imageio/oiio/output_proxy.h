#pragma once
// OpenImageIO writing through fileio: every byte an encoder writes goes through this IOProxy to
// the program's OutputFile (as the seam's codec::Output, ../src/codec.h) and is checked there, so
// an image output is written the way every output is (fileio/output_file.h), a FIFO or
// /dev/stdout can take an image, and a large image streams to its temporary without being held
// in memory. Only the image module's sources, the files that see OpenImageIO, include this.
#include <cstddef>
#include <memory>
#include <string>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "codec.h"
#include "imageio/image_io.h"

namespace imageio::detail {

class OutputProxy final : public OIIO::Filesystem::IOProxy {
 public:
  explicit OutputProxy(codec::Output& out) : IOProxy(out.path(), Write), m_out(out) {}
  const char* proxytype() const override { return "fileio"; }
  std::size_t write(const void* data, std::size_t size) override;
  std::size_t pwrite(const void* data, std::size_t size, int64_t offset) override;
  std::size_t read(void* data, std::size_t size) override;
  std::size_t pread(void* data, std::size_t size, int64_t offset) override;
  std::size_t size() const override { return std::size_t(m_out.size()); }

 private:
  codec::Output& m_out;
};

// The encoder for the format `out`'s name gives, writing through `proxy`; nothing, with `error`
// set and `out` failed, for an unknown extension or a format OpenImageIO cannot write through a
// proxy.
std::unique_ptr<OIIO::ImageOutput> openEncoder(codec::Output& out, OutputProxy& proxy,
                                               std::string& error);

// Puts `metadata` into `spec` for the encoder of `format` (its format_name()), and clears what
// would make two writes of the same image differ.
void applyMetadata(OIIO::ImageSpec& spec, const Metadata& metadata, const std::string& format);

// Closes the encoder and ends `out`'s content: false (and `out` failed) when the encoder or any
// write failed. `ok` says whether the encoding so far succeeded.
bool finishEncoder(OIIO::ImageOutput& encoder, bool ok, codec::Output& out, std::string& error);

}  // namespace imageio::detail
