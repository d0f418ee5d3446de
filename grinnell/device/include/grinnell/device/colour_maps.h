#pragma once
// The video lookup table card (SPD 040): three 256-entry 8-bit colour maps chosen by LPA bits
// 11-10 (default), or one 4096-entry 12-bit table (Maryland).
//
// Models: LPA (map select and index), LPD (write, then index+1), RPD (read 0100000|value, then
// index+1), LPR register 0 bit 0 (bypass).
// Sources: docs/reference/gmr27-sources.md, "Lookup table" (UMD gwtab/grtab: SPD 120040, LPA|addr,
// n x LPD, LPR|1 bypasses, RPD reads `10dddd`; Utah SelectRedMap 0, SelectGreenMap 02000,
// SelectBlueMap 04000, SelectWriteAll 06000, 8-bit entries) and "Readback" (the table's readback
// format).
// Not emulated: the GMR-270's routing registers (LPR 4 "lookup table routing").
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <grinnell/device/config.h>
#include <grinnell/protocol/word.h>

namespace grinnell::device {

class ColourMaps {
 public:
  explicit ColourMaps(const Config& config);

  int mapCount() const { return m_mapCount; }
  int size() const { return m_size; }
  unsigned entryBits() const { return m_mapCount == 3 ? 8 : 12; }
  unsigned entry(int map, unsigned index) const {
    return m_entries[std::size_t(map) * std::size_t(m_size) + (index & unsigned(m_size - 1))];
  }
  bool bypass() const { return m_bypass; }
  unsigned select() const { return m_select; }  // 0-3: red, green, blue, all (default only)
  unsigned index() const { return m_index; }

  void reset();  // identity maps, no bypass, address 0

  // The card's commands. Each returns nullptr (LPD: an empty string), or what was wrong for the
  // device to report.
  const char* LPA(unsigned v);
  const char* LPR(unsigned reg, unsigned data);
  std::string LPD(unsigned v);
  protocol::Word readback();

 private:
  int m_mapCount;
  int m_size;
  std::vector<std::uint16_t> m_entries;
  unsigned m_select = 0;
  unsigned m_index = 0;
  bool m_bypass = false;
};

}  // namespace grinnell::device
