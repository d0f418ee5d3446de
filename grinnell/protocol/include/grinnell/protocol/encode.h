#pragma once
// Encoders named by mnemonic: each returns the one word that commands it. Operands are cut to their
// field's width, so a negative 9-bit value passed as unsigned (e.g. LEB(-1u)) gives its two's
// complement 0777, as the sources send it (gmr27-sources.md, "Register loads").
//
// Sources: docs/reference/gmr27-sources.md, "Word format" (base words) and "The W bit" (002000).
#include <grinnell/protocol/word.h>

namespace grinnell::protocol::encode {

constexpr Word WID(unsigned data12) { return Word(0000000 | place<11, 0>(data12)); }
constexpr Word LSM(unsigned mask) { return Word(0010000 | place<11, 0>(mask)); }
constexpr Word WGD(unsigned bits) { return Word(0020000 | place<7, 0>(bits)); }
constexpr Word WAC(unsigned ch) { return Word(0022000 | place<6, 0>(ch)); }
constexpr Word LWM(unsigned bits) { return Word(0024000 | place<7, 0>(bits)); }
constexpr Word LUM(unsigned bits) { return Word(0026000 | place<5, 0>(bits)); }
constexpr Word ERS() { return Word(0030000); }
constexpr Word ERL() { return Word(0032000); }
constexpr Word SLU(unsigned bits) { return Word(0034000 | place<6, 0>(bits)); }
constexpr Word EGW() { return Word(0036000); }

namespace detail {
constexpr Word registerLoad(Word base, unsigned v9, bool w) {
  return Word(base | (w ? 0002000 : 0) | place<8, 0>(v9));
}
}  // namespace detail

constexpr Word LER(unsigned v9, bool w = false) { return detail::registerLoad(0040000, v9, w); }
constexpr Word LEA(unsigned v9, bool w = false) { return detail::registerLoad(0044000, v9, w); }
constexpr Word LEB(unsigned v9, bool w = false) { return detail::registerLoad(0050000, v9, w); }
constexpr Word LEC(unsigned v9, bool w = false) { return detail::registerLoad(0054000, v9, w); }
constexpr Word LLR(unsigned v9, bool w = false) { return detail::registerLoad(0060000, v9, w); }
constexpr Word LLA(unsigned v9, bool w = false) { return detail::registerLoad(0064000, v9, w); }
constexpr Word LLB(unsigned v9, bool w = false) { return detail::registerLoad(0070000, v9, w); }
constexpr Word LLC(unsigned v9, bool w = false) { return detail::registerLoad(0074000, v9, w); }

constexpr Word LDC(unsigned mask) { return Word(0100000 | place<11, 0>(mask)); }
constexpr Word NOP() { return Word(0110000); }
constexpr Word SPD(unsigned mask) { return Word(0120000 | place<11, 0>(mask)); }
constexpr Word LPA(unsigned v) { return Word(0130000 | place<11, 0>(v)); }
constexpr Word LPR(unsigned reg, unsigned data9) {
  return Word(0140000 | place<11, 9>(reg) | place<8, 0>(data9));
}
constexpr Word LPD(unsigned v) { return Word(0150000 | place<11, 0>(v)); }
constexpr Word RPD() { return Word(0160000); }
constexpr Word NON() { return Word(0170000); }

}  // namespace grinnell::protocol::encode
