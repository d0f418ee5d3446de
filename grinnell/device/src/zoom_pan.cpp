// The zoom and pan card.
//
// Models: see zoom_pan.h.
// Sources: docs/reference/gmr27-sources.md, "Zoom and pan".
// Not emulated: blinking, Utah's cursor offset bug.
#include <grinnell/device/zoom_pan.h>

namespace grinnell::device {

void ZoomPan::reset() {
  m_control = 0;
  m_x = 0;
  m_y = 0;
  m_address = 0;
}

const char* ZoomPan::LPA(unsigned v) {
  m_address = v & 1u;
  return v > 1u ? "zoom/pan addresses are 0 (x) and 1 (y)" : nullptr;
}

const char* ZoomPan::LPR(unsigned reg, unsigned data) {
  if (reg != 0) return "the zoom/pan card has only register 0";
  m_control = data & 077u;
  return (data & ~077u) != 0 ? "zoom/pan register 0 uses bits 5-0" : nullptr;
}

const char* ZoomPan::LPD(unsigned v) {
  // UNVERIFIED: one point serves as both the pan point and the cross-hair position (the sources
  // do not say whether LPA 0/1 holds the pan centre, the cursor, or both).
  (m_address == 0 ? m_x : m_y) = v & 0777u;
  m_address ^= 1u;
  return (v & 07000u) != 0 ? "zoom/pan coordinates are 9 bits" : nullptr;
}

}  // namespace grinnell::device
