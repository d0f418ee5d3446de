// WID, write image data: one pixel per word into every enabled channel, then the LUM update.
// The run form is the device's hot path: a stream of WID words (a box row, a whole image) goes
// straight into the byte planes with the mode state hoisted out of the loop.
//
// Models: WID into the enabled channels with Z as for graphics and LSM not masking (a switch), H
// and W doubling the pixel, LUM after each WID, and the image-loading patterns as the hot path.
// Sources: docs/reference/gmr27-sources.md, "Image loading" (UMD gwrow and grwcom, ULISP `make`),
// "LSM and pixel writes", "Write rules", "Write mode", "Update mode" and "Box words".
// Not emulated: nothing beyond the above.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include <grinnell/device/device.h>
#include <grinnell/protocol/disassembler.h>
#include <grinnell/protocol/mode_bits.h>

namespace grinnell::device {

using protocol::Opcode;

void Device::WID(unsigned data) {
  const WritePlan& p = widPlan();
  if ((data & m_widOutside) != 0) {
    report(EventKind::WidDataRange, "WID data " + protocol::octal(data) +
                                        " has bits no image channel stores (they are dropped)");
  }
  // UNVERIFIED: double-size WID writes a 2x1, 1x2 or 2x2 block (switch double-size-wid). R and
  // A do not change WID data (the sources use them with graphics only).
  const bool dh = m_config.doubleSizeWid && (m_reg.LWM & protocol::lwm::H) != 0;
  const bool dw = m_config.doubleSizeWid && (m_reg.LWM & protocol::lwm::W) != 0;
  for (unsigned dy = 0; dy <= unsigned(dh); ++dy) {
    for (unsigned dx = 0; dx <= unsigned(dw); ++dx) {
      const std::size_t index =
          std::size_t((m_reg.La + dy) & 0777u) * MEMORY_SIZE + ((m_reg.Ea + dx) & 0777u);
      for (int c = 0; c < p.count; ++c) {
        const ChannelWrite& ch = p.channels[std::size_t(c)];
        ch.write(index, ch.bitsOf(data, p.mask12));
      }
    }
  }
  update(m_reg.LUM);
}

namespace {

typedef std::uint16_t U16x16 __attribute__((vector_size(16 * sizeof(std::uint16_t))));
typedef std::uint8_t U8x16 __attribute__((vector_size(16)));

// One channel's part of a contiguous run: n pixels from dst[0] on. Sixteen pixels at a time in
// vector lanes (the GCC/Clang extension, so the page's wasm32 build compiles the same source),
// each lane the same integer operations as the one-pixel loop that finishes the run.
void writeRow(const ChannelWrite& ch, unsigned mask12, std::uint8_t* dst, const protocol::Word* w,
              std::size_t n) {
  const std::uint8_t mask = ch.mask, keep = ch.keep, fill = ch.fill;
  const unsigned shift = ch.shift;
  if (ch.any) {
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint8_t on = std::uint8_t((w[k] & mask12) != 0);
      dst[k] = std::uint8_t((dst[k] & keep) | (on & mask) | fill);
    }
    return;
  }
  std::size_t k = 0;
  for (; k + 16 <= n; k += 16) {
    U16x16 v;
    std::memcpy(&v, w + k, sizeof v);
    U8x16 bits = __builtin_convertvector((v >> shift) & mask, U8x16) | fill;  // mask < 256
    if (keep != 0) {
      U8x16 old;
      std::memcpy(&old, dst + k, sizeof old);
      bits |= old & keep;
    }
    std::memcpy(dst + k, &bits, sizeof bits);
  }
  for (; k < n; ++k) dst[k] = std::uint8_t((dst[k] & keep) | ((w[k] >> shift) & mask) | fill);
}

}  // namespace

void Device::widRun(const Word* w, std::size_t n) {
  if (n == 0) return;
  if (!m_internal) m_counters.executed[std::size_t(Opcode::WID)] += n;
  m_counters.words += n;
  m_wordOffset = m_counters.words - 1;
  m_word = w[n - 1];
  m_source = Source::None;

  const WritePlan& p = widPlan();
  Registers& r = m_reg;
  const bool doubled =
      m_config.doubleSizeWid && (r.LWM & (protocol::lwm::H | protocol::lwm::W)) != 0;
  if (doubled) {
    for (std::size_t k = 0; k < n; ++k) WID(w[k] & 07777u);
    return;
  }
  const unsigned ee = r.LUM & 3u, ll = (r.LUM >> 2) & 3u, ss = (r.LUM >> 4) & 3u;
  if (ee == 2 && r.Eb == 1 && ll == 0 && ss == 0) {
    // Left to right along one line (LUM EBA, Eb = 1): whole pieces up to the line's end, where
    // Ea wraps to element 0 of the same line.
    std::size_t i = 0;
    while (i < n) {
      const std::size_t chunk = std::min<std::size_t>(n - i, MEMORY_SIZE - r.Ea);
      const std::size_t row = std::size_t(r.La) * MEMORY_SIZE + r.Ea;
      for (int c = 0; c < p.count; ++c) {
        const ChannelWrite& ch = p.channels[std::size_t(c)];
        writeRow(ch, p.mask12, ch.plane + row, w + i, chunk);
      }
      r.Ea = unsigned(r.Ea + chunk) & 0777u;
      i += chunk;
    }
    return;
  }
  for (std::size_t k = 0; k < n; ++k) {  // any other update mode, one pixel at a time
    const std::size_t index = std::size_t(r.La) * MEMORY_SIZE + r.Ea;
    for (int c = 0; c < p.count; ++c) {
      const ChannelWrite& ch = p.channels[std::size_t(c)];
      ch.write(index, ch.bitsOf(w[k], p.mask12));
    }
    update(r.LUM);
  }
}

}  // namespace grinnell::device
