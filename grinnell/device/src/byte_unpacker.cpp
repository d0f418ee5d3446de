// The byte unpacker.
//
// Models: see byte_unpacker.h.
// Sources: docs/reference/gmr27-sources.md, "Byte unpacker" (`1 100 TT S Y DDD DDD DD`; it1.c shows
// S set = low byte first and ODDBYT dropping the last byte of the last word; Utah's UnpackImageData
// is TT 01).
// Not emulated: nothing else is known of the card.
#include <grinnell/device/byte_unpacker.h>

namespace grinnell::device {

void ByteUnpacker::LPR(unsigned reg, unsigned data) {
  // reg = bits 11-9 = T T S; data = bits 8-0 = Y and the count.
  // TT = 01 (bit 10 without bit 11) is image data too: grdefs.7 writes image pairs as "0x" and
  // Utah's loader sends UnpackImageData 03000.
  const unsigned tt = reg >> 1;
  m_kind = tt == 3 ? Kind::Alpha : tt == 2 ? Kind::Graphic : Kind::Image;
  m_lowFirst = (reg & 1u) != 0;
  m_oddByte = (data & 0400u) != 0;
  m_remaining = data & 0377u;
}

int ByteUnpacker::take(protocol::Word w, std::uint8_t out[2]) {
  const std::uint8_t lo = std::uint8_t(w & 0377u);
  const std::uint8_t hi = std::uint8_t(w >> 8);
  out[0] = m_lowFirst ? lo : hi;
  out[1] = m_lowFirst ? hi : lo;
  --m_remaining;
  return (m_remaining == 0 && m_oddByte) ? 1 : 2;
}

}  // namespace grinnell::device
