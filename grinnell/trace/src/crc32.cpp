// CRC-32 of the trace's records: zlib's crc32(), which is the IEEE 802.3 polynomial, reflected.
// zlib takes its length as a uInt, so a longer buffer goes through in pieces.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>

#include <zlib.h>

#include <grinnell/trace/trace_format.h>

namespace grinnell::trace {

std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc) {
  const auto* p = static_cast<const Bytef*>(data);
  uLong c = crc;
  while (size > 0) {
    const std::size_t n = std::min<std::size_t>(size, std::numeric_limits<uInt>::max());
    c = ::crc32(c, p, static_cast<uInt>(n));
    p += n;
    size -= n;
  }
  return static_cast<std::uint32_t>(c);
}

}  // namespace grinnell::trace
