#pragma once
// The zoom and pan card (default configuration, SPD 0200): a zoom factor of x1, x2, x4 or x8,
// a pan point, wrap-around, and a white cross-hair cursor at the pan point.
//
// Models: LPR register 0 = ZCURSON 040, ZCBLINK 020, ZOOMON 010, ZWRAP 04, factor bits 1-0;
// LPA 0, LPD x, LPD y sets the point (address 0 = x, 1 = y, then +1).
// Sources: docs/reference/gmr27-sources.md, "Zoom and pan" (Utah fb.h bits; PGPLOT 0xC020, LPA 0,
// LPD x, LPD y).
// Not emulated: cursor blinking (no clock; the cursor shows steadily), Utah's "zoom cursor is 4
// pixels above mark" bug.

namespace grinnell::device {

class ZoomPan {
 public:
  unsigned control() const { return m_control; }
  unsigned factor() const { return 1u << (m_control & 3u); }  // 1, 2, 4, 8
  bool enabled() const { return (m_control & 010u) != 0; }
  bool wrap() const { return (m_control & 004u) != 0; }
  bool cursorOn() const { return (m_control & 040u) != 0; }
  unsigned x() const { return m_x; }
  unsigned y() const { return m_y; }
  unsigned address() const { return m_address; }

  void reset();

  const char* LPA(unsigned v);
  const char* LPR(unsigned reg, unsigned data);
  const char* LPD(unsigned v);

 private:
  unsigned m_control = 0;
  unsigned m_x = 0;
  unsigned m_y = 0;
  unsigned m_address = 0;
};

}  // namespace grinnell::device
