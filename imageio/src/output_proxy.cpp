#include "output_proxy.h"

namespace imageio::detail {

std::size_t OutputProxy::write(const void* data, std::size_t size) {
  const std::size_t n = pwrite(data, size, m_pos);
  m_pos += int64_t(n);
  return n;
}

std::size_t OutputProxy::pwrite(const void* data, std::size_t size, int64_t offset) {
  return m_out.writeAt(data, size, std::uint64_t(offset)) ? size : 0;
}

std::size_t OutputProxy::read(void* data, std::size_t size) {
  const std::size_t n = pread(data, size, m_pos);
  m_pos += int64_t(n);
  return n;
}

std::size_t OutputProxy::pread(void* data, std::size_t size, int64_t offset) {
  return m_out.readAt(data, size, std::uint64_t(offset));
}

std::unique_ptr<OIIO::ImageOutput> openEncoder(fileio::OutputFile& out, OutputProxy& proxy, std::string& error) {
  auto encoder = OIIO::ImageOutput::create(out.path());
  std::string why;
  if (!encoder) {
    why = "no image format for its extension (" + OIIO::geterror() + ")";
  } else if (!encoder->supports("ioproxy") || !encoder->set_ioproxy(&proxy)) {
    // A few rare formats (SGI, FITS, ICO, HEIF, ...) write only to a named file of their own.
    why = std::string("OpenImageIO's ") + encoder->format_name() +
          " writer cannot write through the project's file writer; choose PNG, TIFF, OpenEXR, JPEG, PPM, BMP, "
          "TGA, WebP or GIF";
    encoder.reset();
  }
  if (!encoder) {
    out.fail(why);
    error = out.error();
  }
  return encoder;
}

bool finishEncoder(OIIO::ImageOutput& encoder, bool ok, fileio::OutputFile& out, std::string& error) {
  ok = encoder.close() && ok;
  if (!ok) {
    const std::string why = encoder.geterror();
    out.fail(why.empty() ? "the image encoder failed" : why);
  }
  return out.complete(error);
}

}  // namespace imageio::detail
