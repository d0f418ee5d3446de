#pragma once
// The refresh memory: 512 x 512 pixels per channel, one byte plane per channel, index
// line * 512 + element, line 0 at the bottom.
//
// Models: the pixel store and the masked pixel write shared by WID, graphics and erase.
// Sources: docs/reference/gmr27-sources.md, "Channels and subchannels" (LDC enables channels, LSM
// selects subchannels), "Register loads" (origin lower left), "Pixel stores", "Write rules" and
// "LSM and pixel writes".
// Not emulated: memory timing, refresh, the 13th-bit wiring of the Maryland overlay.
//
// Each write carries a 12-bit data value D and a 12-bit subchannel mask M. A channel stores
// `bits` bits taken from D at `shift`; the overlay (with the overlay-bit switch "any") stores
// whether any selected bit of D is set. With Z set, the channel's unselected bits are written 0
// (or 1 with R and the reverse-zero switch); with Z clear they keep their value.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <grinnell/device/config.h>

namespace grinnell::device {

// One enabled channel, prepared for a run of writes with the same mask and mode.
struct ChannelWrite {
  std::uint8_t* plane = nullptr;
  std::uint8_t keep = 0;   // bits of the old pixel that survive
  std::uint8_t mask = 0;   // selected bits, in the channel's own positions
  std::uint8_t fill = 0;   // unselected bits forced to 1 (R with Z and reverse-zero=ones)
  std::uint8_t shift = 0;  // data bit of channel bit 0
  bool any = false;        // the overlay: one bit, set when (D & M) != 0

  // The channel bits a data value writes (before `keep`).
  std::uint8_t bitsOf(unsigned data12, unsigned mask12) const {
    const unsigned v = any ? unsigned((data12 & mask12) != 0) : (data12 >> shift);
    return std::uint8_t((v & mask) | fill);
  }
  void write(std::size_t index, std::uint8_t bits) const {
    plane[index] = std::uint8_t((plane[index] & keep) | bits);
  }
};

struct WritePlan {
  int count = 0;
  unsigned mask12 = 0;  // the subchannel mask used by this plan
  std::array<ChannelWrite, MAX_CHANNELS> channels{};
};

// A write plan kept between commands. It points into one device's planes, so a copy of a device
// must not inherit it: a copied cache is empty and is rebuilt on first use.
struct PlanCache {
  WritePlan plan;
  bool valid = false;
  PlanCache() = default;
  PlanCache(const PlanCache&) {}
  PlanCache& operator=(const PlanCache&) {
    valid = false;
    return *this;
  }
};

class RefreshMemory {
 public:
  static constexpr std::size_t PLANE_SIZE = std::size_t(MEMORY_SIZE) * MEMORY_SIZE;

  explicit RefreshMemory(const Config& config);

  int channelCount() const { return int(m_specs.size()); }
  const ChannelSpec& spec(int ch) const { return m_specs[std::size_t(ch)]; }
  std::span<const std::uint8_t> plane(int ch) const {
    return {m_data.data() + std::size_t(ch) * PLANE_SIZE, PLANE_SIZE};
  }
  unsigned pixel(int ch, unsigned element, unsigned line) const {
    return plane(ch)[std::size_t(line & 0777) * MEMORY_SIZE + (element & 0777)];
  }
  // The value a readback word shows for one channel: its bits back in data positions.
  unsigned dataValue(int ch, std::size_t index) const;
  std::uint8_t* planeData(int ch) { return m_data.data() + std::size_t(ch) * PLANE_SIZE; }

  // The write plan for the channels enabled in `ldc`, writing subchannels `mask12` with the
  // write mode `lwm` (Z and R bits).
  WritePlan plan(unsigned ldc, unsigned mask12, unsigned lwm, bool reverseZeroWritesOnes);

  void clear();

 private:
  std::vector<ChannelSpec> m_specs;
  std::vector<std::uint8_t> m_data;
  bool m_overlayAnyBit = true;
};

}  // namespace grinnell::device
