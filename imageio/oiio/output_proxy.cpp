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

std::unique_ptr<OIIO::ImageOutput> openEncoder(codec::Output& out, OutputProxy& proxy,
                                               std::string& error) {
  auto encoder = OIIO::ImageOutput::create(out.path());
  std::string why;
  if (!encoder) {
    why = "no image format for its extension (" + OIIO::geterror() + ")";
  } else if (!encoder->supports("ioproxy") || !encoder->set_ioproxy(&proxy)) {
    // A few rare formats (SGI, FITS, ICO, HEIF, ...) write only to a named file of their own.
    why = std::string("OpenImageIO's ") + encoder->format_name() +
          " writer cannot write through the project's file writer; choose PNG, TIFF, OpenEXR, "
          "JPEG, PPM, BMP, "
          "TGA, WebP or GIF";
    encoder.reset();
  }
  if (!encoder) {
    out.fail(why);
    error = out.error();
  }
  return encoder;
}

void applyMetadata(OIIO::ImageSpec& spec, const Metadata& metadata, const std::string& format) {
  // OpenImageIO gives an OpenEXR file the time it was written unless a DateTime is given; an
  // empty one is written as nothing (no time stamp), so two runs give the same bytes. Other
  // formats get no DateTime unless asked (and TIFF must not get an empty one).
  if (format == "openexr") {
    spec.attribute("DateTime", "");
  } else {
    spec.erase_attribute("DateTime");
  }
  // OpenImageIO 2.4 writes a TIFF it cannot read back ("missing required ImageLength") when the
  // spec names sRGB; a TIFF keeps the text only, which says the same in words.
  if (!metadata.colourSpace.empty() && format != "tiff")
    spec.attribute("oiio:ColorSpace", metadata.colourSpace);
  for (const auto& [name, value] : metadata.text) spec.attribute(name, value);
  for (const auto& [name, m] : metadata.matrices)
    spec.attribute(name, OIIO::TypeMatrix44, m.data());
}

bool finishEncoder(OIIO::ImageOutput& encoder, bool ok, codec::Output& out, std::string& error) {
  ok = encoder.close() && ok;
  if (!ok) {
    const std::string why = encoder.geterror();
    out.fail(why.empty() ? "the image encoder failed" : why);
  }
  return out.complete(error);
}

}  // namespace imageio::detail
