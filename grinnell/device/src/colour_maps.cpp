// The video lookup table card.
//
// Models: see colour_maps.h.
// Sources: docs/reference/gmr27-sources.md, "Lookup table" and "Readback".
// Not emulated: GMR-270 routing and the table's own timing.
#include <grinnell/device/colour_maps.h>

#include <grinnell/protocol/disassembler.h>

namespace grinnell::device {

ColourMaps::ColourMaps(const Config& config)
    : m_mapCount(config.video == VideoPath::ThreeMaps ? 3 : 1),
      m_size(config.video == VideoPath::ThreeMaps ? 256 : 4096),
      m_entries(std::size_t(m_mapCount) * std::size_t(m_size)) {
  reset();
}

void ColourMaps::reset() {
  // UNVERIFIED: the power-on contents are not documented; the self-test "loads the lookup table"
  // (gtest.6), and identity is what every host loads first (gtbld s, and the renderer's default).
  for (int m = 0; m < m_mapCount; ++m) {
    for (int i = 0; i < m_size; ++i)
      m_entries[std::size_t(m) * std::size_t(m_size) + std::size_t(i)] = std::uint16_t(i);
  }
  m_select = 0;
  m_index = 0;
  m_bypass = false;
}

const char* ColourMaps::LPA(unsigned v) {
  if (m_mapCount == 1) {
    m_index = v & 07777u;
    return nullptr;
  }
  // Utah: bits 11-10 choose the map, the rest is the index.
  m_select = (v >> 10) & 3u;
  m_index = v & 0377u;
  return (v & 01400u) != 0 ? "LPA bits 9-8 address beyond a 256-entry colour map" : nullptr;
}

const char* ColourMaps::LPR(unsigned reg, unsigned data) {
  if (reg != 0) return "the colour maps have only register 0 (bypass)";
  // UMD gwtab: LPR|1 bypasses the table.
  m_bypass = (data & 1u) != 0;
  return (data & ~1u) != 0 ? "colour-map register 0 uses only bit 0 (bypass)" : nullptr;
}

std::string ColourMaps::LPD(unsigned v) {
  const unsigned width = m_mapCount == 3 ? 0377u : 07777u;
  const std::size_t size = std::size_t(m_size);
  const unsigned index = m_index;
  if (m_mapCount == 3 && m_select == 3) {
    for (std::size_t m = 0; m < 3; ++m) m_entries[m * size + index] = std::uint16_t(v & width);
  } else {
    m_entries[std::size_t(m_select) * size + index] = std::uint16_t(v & width);
  }
  // UNVERIFIED: the index wraps within the selected map (the card keeps the map select apart).
  m_index = (m_index + 1u) & unsigned(m_size - 1);
  if ((v & ~width & 07777u) == 0) return {};
  static constexpr const char* MAP_NAMES[4] = {"the red map", "the green map", "the blue map",
                                               "all three maps"};
  return "LPD data " + protocol::octal(v) + " is wider than the " + std::to_string(entryBits()) +
         "-bit colour-map entries: entry " + std::to_string(index) + " of " + MAP_NAMES[m_select] +
         " keeps " + protocol::octal(v & width);
}

protocol::Word ColourMaps::readback() {
  // UNVERIFIED: with "write all" selected, readback reads the red map.
  const unsigned map = m_select == 3 ? 0 : m_select;
  const unsigned value = m_entries[std::size_t(map) * std::size_t(m_size) + m_index];
  m_index = (m_index + 1u) & unsigned(m_size - 1);
  return protocol::Word(0100000u | value);  // grtab masks the `10dddd` word with 07777
}

}  // namespace grinnell::device
