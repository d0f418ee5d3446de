// The independent cursor card.
//
// Models: see cursors.h.
// Sources: docs/reference/gmr27-sources.md, "Independent cursors" and "Readback".
// Not emulated: the TRACK switch; the interrupt is raised by Device::pressEnter.
#include <grinnell/device/cursors.h>

namespace grinnell::device {

void Cursors::reset() {
  // UNVERIFIED: power-on cursors hidden, white, at (0, 0).
  m_cursors = {};
  m_address = 0;
  m_enter = false;
}

void Cursors::trackball(int dx, int dy) {
  Cursor& c = m_cursors[1];  // "The trackball moves cursor 1."
  c.x = unsigned(int(c.x) + dx) & 0777u;
  c.y = unsigned(int(c.y) + dy) & 0777u;
}

const char* Cursors::LPA(unsigned v) {
  m_address = v & 7u;
  return v > 7u ? "cursor addresses are 0-7 (2 x cursor + line)" : nullptr;
}

const char* Cursors::LPR(unsigned reg, unsigned data) {
  if (reg == 0) {
    for (int i = 0; i < COUNT; ++i) m_cursors[std::size_t(i)].visible = (data >> i) & 1u;
  } else if (reg == 4) {  // CWHITE
    for (int i = 0; i < COUNT; ++i) m_cursors[std::size_t(i)].white = (data >> i) & 1u;
  } else {
    return "the cursor card has registers 0 (visible) and 4 (white) only";
  }
  return (data & ~017u) != 0 ? "cursor registers use bits 3-0 (one per cursor)" : nullptr;
}

const char* Cursors::LPD(unsigned v) {
  Cursor& c = m_cursors[m_address >> 1];
  unsigned& coord = (m_address & 1u) ? c.y : c.x;
  // ABSMOV (bit 11) moves absolutely; otherwise the 9-bit value is added modulo 512.
  coord = (v & 04000u) ? (v & 0777u) : ((coord + v) & 0777u);
  m_address = (m_address + 1u) & 7u;
  return (v & 03000u) != 0 ? "cursor LPD bits 10-9 are unused" : nullptr;
}

protocol::Word Cursors::readback() {
  const Cursor& c = m_cursors[m_address >> 1];
  const bool line = (m_address & 1u) != 0;
  // `0 00F 0CL AAA AAA AAA`. UNVERIFIED: cursors 2 and 3 show their number modulo 2 in bit 10.
  const unsigned word = (m_enter ? 010000u : 0u) | ((m_address & 3u) << 9) | (line ? c.y : c.x);
  if (line) m_enter = false;  // "Reading line resets flag."
  m_address = (m_address + 1u) & 7u;
  return protocol::Word(word);
}

}  // namespace grinnell::device
