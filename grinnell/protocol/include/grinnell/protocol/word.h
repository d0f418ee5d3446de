#pragma once
// The GMR-27 command word and access to its bit fields.
//
// Sources: docs/reference/gmr27-sources.md, "Word format" (bits 15-12 are the opcode; operands are
// 12 bits, or 9 for coordinates). Bits are numbered as the sources number them: 15 is the most
// significant, 0 the least; field<11, 0>(w) is the 12-bit operand of WID, LSM, LDC, SPD, LPA, LPD.
#include <cstdint>

namespace grinnell::protocol {

using Word = std::uint16_t;

// Bits Hi..Lo of a word, shifted down to bit 0. Every decoder in the project reads fields through
// this one helper so that the code quotes the documented bit positions.
template <int Hi, int Lo>
constexpr unsigned field(Word w) {
  static_assert(0 <= Lo && Lo <= Hi && Hi <= 15, "bit positions are 15..0");
  return (unsigned(w) >> Lo) & ((1u << (Hi - Lo + 1)) - 1u);
}

// The mask of bits Hi..Lo in place.
template <int Hi, int Lo>
constexpr Word fieldMask() {
  static_assert(0 <= Lo && Lo <= Hi && Hi <= 15, "bit positions are 15..0");
  return Word(((1u << (Hi - Lo + 1)) - 1u) << Lo);
}

// `value` placed at bits Hi..Lo; bits of `value` beyond the field's width are dropped.
template <int Hi, int Lo>
constexpr Word place(unsigned value) {
  return Word((value << Lo) & fieldMask<Hi, Lo>());
}

// The sources' names for the two operand widths (UMD grdefs.c ALL9, ALL12).
inline constexpr unsigned ALL9 = 0777;
inline constexpr unsigned ALL12 = 07777;

}  // namespace grinnell::protocol
