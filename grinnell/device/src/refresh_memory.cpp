// The refresh memory and its masked write.
//
// Models: byte planes per channel; the masked write of graphics and WID.
// Sources: docs/reference/gmr27-sources.md, "Write rules" (Z: "Write zero bits as zeroes" vs "No
// write for zero bits"; with Z the unselected subchannels are zero written), "Channels and
// subchannels" (LSM selects bit planes) and "Pixel stores" (the overlay).
// Not emulated: nothing beyond the model above.
#include <grinnell/device/refresh_memory.h>

#include <algorithm>

#include <grinnell/protocol/mode_bits.h>

namespace grinnell::device {

RefreshMemory::RefreshMemory(const Config& config)
    : m_specs(config.channels),
      m_data(config.channels.size() * PLANE_SIZE, 0),
      m_overlayAnyBit(config.overlayAnyBit) {}

unsigned RefreshMemory::dataValue(int ch, std::size_t index) const {
  const ChannelSpec& s = m_specs[std::size_t(ch)];
  return unsigned(m_data[std::size_t(ch) * PLANE_SIZE + index]) << s.shift;
}

WritePlan RefreshMemory::plan(unsigned ldc, unsigned mask12, unsigned lwm,
                              bool reverseZeroWritesOnes) {
  WritePlan p;
  p.mask12 = mask12 & 07777u;
  const bool z = (lwm & protocol::lwm::Z) != 0;
  const bool ones = z && reverseZeroWritesOnes && (lwm & protocol::lwm::R) != 0;
  for (int ch = 0; ch < channelCount(); ++ch) {
    if ((ldc & (1u << ch)) == 0) continue;
    const ChannelSpec& s = m_specs[std::size_t(ch)];
    ChannelWrite& w = p.channels[std::size_t(p.count++)];
    const unsigned width = (1u << s.bits) - 1u;
    // UNVERIFIED: which data bit feeds the overlay (no source says; switch overlay-bit).
    w.any = s.role == ChannelRole::Overlay && m_overlayAnyBit;
    w.shift = std::uint8_t(w.any ? 0 : s.shift);
    const unsigned m = w.any ? unsigned(p.mask12 != 0) : (p.mask12 >> s.shift) & width;
    w.mask = std::uint8_t(m);
    w.keep = std::uint8_t(z ? 0u : (~m & width));
    // UNVERIFIED: R with Z together (no source shows it; switch reverse-zero).
    w.fill = std::uint8_t(ones ? (~m & width) : 0u);
    w.plane = planeData(ch);
  }
  return p;
}

void RefreshMemory::clear() { std::fill(m_data.begin(), m_data.end(), std::uint8_t(0)); }

}  // namespace grinnell::device
