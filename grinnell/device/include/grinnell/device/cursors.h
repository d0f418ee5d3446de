#pragma once
// The independent cursor card (SPD 04): four cursors, each with a position, visibility and
// colour, the ENTER flag, and the trackball that moves cursor 1.
//
// Models: LPA = 2 * cursor + (0 element, 1 line); LPD relative 9-bit move, or absolute with bit
// 11 (ABSMOV), then address+1; LPR register 0 = visible bits, register 4 = white bits; RPD reads
// `0 00F 0CL AAA AAA AAA` and reading a line word resets F.
// Sources: docs/reference/gmr27-sources.md, "Independent cursors" (ULISP `130000, 154037 x2, 154077
// x2, 140017, 144017`, gwcur) and "Readback" (cursor readback).
// Not emulated: the TRACK switch and the trackball hardware (the host moves cursor 1 through
// Device::trackball), and cursors 2 and 3 in readback bits 10-9 beyond the two the library used.
#include <array>
#include <cstddef>

#include <grinnell/protocol/word.h>

namespace grinnell::device {

struct Cursor {
  unsigned x = 0;  // element
  unsigned y = 0;  // line
  bool visible = false;
  bool white = true;
};

class Cursors {
 public:
  static constexpr int COUNT = 4;

  const Cursor& cursor(int i) const { return m_cursors[std::size_t(i)]; }
  bool enterFlag() const { return m_enter; }
  unsigned address() const { return m_address; }

  void reset();
  void pressEnter() { m_enter = true; }
  void trackball(int dx, int dy);

  const char* LPA(unsigned v);
  const char* LPR(unsigned reg, unsigned data);
  const char* LPD(unsigned v);
  protocol::Word readback();

 private:
  std::array<Cursor, COUNT> m_cursors{};
  unsigned m_address = 0;
  bool m_enter = false;
};

}  // namespace grinnell::device
