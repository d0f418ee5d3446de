#pragma once
// The byte unpacker (SPD 01000): after an LPR naming a kind and a count N, the next N words are
// data, two bytes each, executed one byte at a time as WID (image), WGD (graphic data) or WAC
// (characters).
//
// Models: LPR operand `TT S Y DDD DDD DD`: TT 0x image, 10 graphic, 11 alphanumeric; S = low byte
// first; Y = ignore the last byte of the last word; N = 0-255 words.
// Sources: docs/reference/gmr27-sources.md, "Byte unpacker" (it1.c's byte orders and ODDBYT; Utah's
// 510-byte limit; PGPLOT's 256 x NON "cancel byte mode") and "Box words" (the byte-unpacker box
// form).
// Not emulated: the DR11-B word-count checks of the host drivers.
#include <cstdint>

#include <grinnell/protocol/word.h>

namespace grinnell::device {

class ByteUnpacker {
 public:
  enum class Kind : std::uint8_t { Image, Graphic, Alpha };

  bool active() const { return m_remaining != 0; }
  unsigned remaining() const { return m_remaining; }
  Kind kind() const { return m_kind; }
  bool lowFirst() const { return m_lowFirst; }
  bool oddByte() const { return m_oddByte; }

  void reset() { *this = ByteUnpacker{}; }
  void LPR(unsigned reg, unsigned data);
  // Consumes one data word; returns the number of bytes to execute (1 or 2) in `out`, in order.
  int take(protocol::Word w, std::uint8_t out[2]);

 private:
  unsigned m_remaining = 0;
  Kind m_kind = Kind::Image;
  bool m_lowFirst = true;
  bool m_oddByte = false;
};

}  // namespace grinnell::device
