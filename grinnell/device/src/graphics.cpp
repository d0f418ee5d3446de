// Graphics: WGD (8-pixel graphic bytes), WAC (7 x 9 characters), EGW (vectors and filled
// rectangles, also run by the W bit of a register load), ERS and ERL (erase).
//
// Models: the graphic pixel rule: a foreground pixel sets the selected subchannels to 1 (0 when R
// is set), a background pixel to 0 (1 when R is set); unselected subchannels are written 0 when Z
// is set and left alone otherwise; with A, background pixels of characters and graphic data are
// not written.
// Sources: docs/reference/gmr27-sources.md, "Write rules", "Write mode" (LWM bits), "Channels and
// subchannels" (LSM is the drawing colour), "Vectors and rectangles" (end point (Ea+Eb, La+Lb) mod
// 512; the inclusive box between start and end does not wrap; LUM after the write) and
// "Characters".
// Not emulated: drawing speed.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include <grinnell/device/device.h>
#include <grinnell/device/font.h>
#include <grinnell/protocol/disassembler.h>
#include <grinnell/protocol/mode_bits.h>

namespace grinnell::device {
namespace {

// The channel bits a foreground and a background pixel write under the current mode.
struct Pens {
  std::array<std::uint8_t, MAX_CHANNELS> fg{};
  std::array<std::uint8_t, MAX_CHANNELS> bg{};
};

Pens pensOf(const WritePlan& p, unsigned lwm) {
  const bool reverse = (lwm & protocol::lwm::R) != 0;
  const unsigned fgData = reverse ? 0u : 07777u;
  const unsigned bgData = reverse ? 07777u : 0u;
  Pens pens;
  for (int c = 0; c < p.count; ++c) {
    pens.fg[std::size_t(c)] = p.channels[std::size_t(c)].bitsOf(fgData, p.mask12);
    pens.bg[std::size_t(c)] = p.channels[std::size_t(c)].bitsOf(bgData, p.mask12);
  }
  return pens;
}

void plot(const WritePlan& p, const std::uint8_t* bits, unsigned x, unsigned y) {
  const std::size_t index = std::size_t(y & 0777u) * MEMORY_SIZE + (x & 0777u);
  for (int c = 0; c < p.count; ++c) p.channels[std::size_t(c)].write(index, bits[c]);
}

// Every pixel of the inclusive box x0..x1, y0..y1 (x0 <= x1, y0 <= y1). Where no old bit is kept
// each row is one memset (the whole box, when it spans every element of its lines).
void fill(const WritePlan& p, const std::uint8_t* bits, unsigned x0, unsigned y0, unsigned x1,
          unsigned y1) {
  const std::size_t n = std::size_t(x1 - x0) + 1;
  for (int c = 0; c < p.count; ++c) {
    const ChannelWrite& ch = p.channels[std::size_t(c)];
    const std::uint8_t keep = ch.keep, b = bits[c];
    if (keep == 0 && n == std::size_t(MEMORY_SIZE)) {
      std::memset(ch.plane + std::size_t(y0) * MEMORY_SIZE, b, std::size_t(y1 - y0 + 1) * n);
      continue;
    }
    for (unsigned y = y0; y <= y1; ++y) {
      std::uint8_t* row = ch.plane + std::size_t(y) * MEMORY_SIZE + x0;
      if (keep == 0) {
        std::memset(row, b, n);
      } else {
        for (std::size_t x = 0; x < n; ++x) row[x] = std::uint8_t((row[x] & keep) | b);
      }
    }
  }
}

}  // namespace

void Device::WGD(unsigned bits) {
  const WritePlan& p = graphicPlan();
  const Pens pens = pensOf(p, m_reg.LWM);
  const bool transparent = m_config.additiveTransparent && (m_reg.LWM & protocol::lwm::A) != 0;
  const unsigned sx = (m_reg.LWM & protocol::lwm::W) ? 2u : 1u;
  const unsigned sy = (m_reg.LWM & protocol::lwm::H) ? 2u : 1u;
  for (unsigned k = 0; k < 8; ++k) {
    // UNVERIFIED: "left to right 8 bits" read as bit 7 first (switch wgd-order).
    const bool on = ((bits >> (m_config.wgdMsbFirst ? 7u - k : k)) & 1u) != 0;
    if (!on && transparent) continue;
    for (unsigned dy = 0; dy < sy; ++dy) {
      for (unsigned dx = 0; dx < sx; ++dx) {
        plot(p, on ? pens.fg.data() : pens.bg.data(), m_reg.Ea + k * sx + dx, m_reg.La + dy);
      }
    }
  }
  // UNVERIFIED: whether WGD triggers the update (inferred only; switch wgd-update).
  if (m_config.wgdUpdates) update(m_reg.LUM);
}

void Device::WAC(unsigned code) {
  bool inSet = false;
  const unsigned cell = characterCell(code, inSet);
  if (!inSet || code > 0177u) {
    report(EventKind::CharacterOutsideSet,
           "character code " + protocol::octal(code) + " is outside the 64-character set 040-0137");
  }
  const WritePlan& p = graphicPlan();
  const Pens pens = pensOf(p, m_reg.LWM);
  // UNVERIFIED: A leaves the cell's background unwritten (switch additive).
  const bool transparent = m_config.additiveTransparent && (m_reg.LWM & protocol::lwm::A) != 0;
  const unsigned sx = (m_reg.LWM & protocol::lwm::W) ? 2u : 1u;
  const unsigned sy = (m_reg.LWM & protocol::lwm::H) ? 2u : 1u;
  const std::uint8_t* rows = glyphRows(cell);
  // The cell's lower-left corner is (Ea, La). UNVERIFIED: a cell (or a WGD pattern) that passes
  // the edge wraps modulo 512 like every address (gwstr keeps its text inside the screen).
  for (unsigned row = 0; row < unsigned(CELL_HEIGHT); ++row) {
    for (unsigned col = 0; col < unsigned(CELL_WIDTH); ++col) {
      const bool on = ((rows[row] >> (6u - col)) & 1u) != 0;
      if (!on && transparent) continue;
      for (unsigned dy = 0; dy < sy; ++dy) {
        for (unsigned dx = 0; dx < sx; ++dx) {
          plot(p, on ? pens.fg.data() : pens.bg.data(), m_reg.Ea + col * sx + dx,
               m_reg.La + row * sy + dy);
        }
      }
    }
  }
  update(m_reg.LUM);
}

void Device::EGW() {
  // UNVERIFIED: H and W do not enlarge vectors or rectangles (gxap doubles its own deltas).
  const unsigned x0 = m_reg.Ea, y0 = m_reg.La;
  const unsigned x1 = (m_reg.Ea + m_reg.Eb) & 0777u, y1 = (m_reg.La + m_reg.Lb) & 0777u;
  const WritePlan& p = graphicPlan();
  const Pens pens = pensOf(p, m_reg.LWM);
  if (m_reg.LWM & protocol::lwm::V) {
    drawVector(p, pens.fg.data(), x0, y0, x1, y1);
  } else {
    // The box between the two end points; it does not wrap round the screen's edge (it1.c's frame
    // chain, gmr27-sources.md, "Vectors and rectangles").
    fill(p, pens.fg.data(), std::min(x0, x1), std::min(y0, y1), std::max(x0, x1), std::max(y0, y1));
  }
  // Then the position moves as LUM says; with EBA and LBA it moves to the end point.
  update(m_reg.LUM);
}

void Device::drawVector(const WritePlan& p, const std::uint8_t* bits, unsigned x0, unsigned y0,
                        unsigned x1, unsigned y1) {
  // UNVERIFIED: the line algorithm is not documented; Bresenham's, both end points drawn, stepping
  // from the start (Ea, La) towards the end, the error compared as e2 > -dy and e2 < dx. Like the
  // rectangle the vector runs between the two end points and does not wrap round the edge (which
  // PGPLOT's DX = (x1 - x0) AND 0x1FF needs).
  int x = int(x0), y = int(y0);
  const int tx = int(x1), ty = int(y1);
  const int dx = std::abs(tx - x), dy = std::abs(ty - y);
  const int stepX = x < tx ? 1 : -1, stepY = y < ty ? 1 : -1;
  int err = dx - dy;
  while (true) {
    plot(p, bits, unsigned(x), unsigned(y));
    if (x == tx && y == ty) break;
    const int e2 = 2 * err;
    if (e2 > -dy) {
      err -= dy;
      x += stepX;
    }
    if (e2 < dx) {
      err += dx;
      y += stepY;
    }
  }
}

void Device::ERS() {
  // The background value (1s in the selected subchannels when R is set) everywhere in the enabled
  // channels (gmr27-sources.md, "Write rules"). UNVERIFIED: that ERS respects LSM and R.
  const WritePlan& p = graphicPlan();
  const Pens pens = pensOf(p, m_reg.LWM);
  fill(p, pens.bg.data(), 0, 0, MEMORY_SIZE - 1, MEMORY_SIZE - 1);
}

void Device::ERL() {
  const WritePlan& p = graphicPlan();
  const Pens pens = pensOf(p, m_reg.LWM);
  fill(p, pens.bg.data(), 0, m_reg.La, MEMORY_SIZE - 1, m_reg.La);
}

}  // namespace grinnell::device
