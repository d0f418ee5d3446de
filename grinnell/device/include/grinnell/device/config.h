#pragma once
// The device configuration: which channels the refresh memory has, how the video path shows
// them, which card answers each SPD bit, and the documented switches for what the sources leave
// open (each an UNVERIFIED guess, listed in docs/conformance.md).
//
// Sources: docs/reference/gmr27-sources.md, "Pixel stores" (the Utah unit, the default here, and
// the Maryland unit: 12 bits 4:4:4, overlay), "Lookup table" (4096 entries, or three maps), "Video
// control" (480 lines shown), "Peripheral map" and "LSM and pixel writes".
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace grinnell::device {

inline constexpr int MEMORY_SIZE = 512;  // elements per line and lines ("Register loads")
inline constexpr int MAX_CHANNELS = 12;  // LDC bits 11-0

// What a channel holds, and so how the video path shows it.
enum class ChannelRole : std::uint8_t {
  Red,  // an 8-bit channel through the red colour map
  Green,
  Blue,
  ImageLow,   // bits 7-0 of a 12-bit image (Maryland LDC bit 0)
  ImageHigh,  // bits 11-8 of a 12-bit image (Maryland LDC bit 1)
  Overlay,    // a 1-bit white overlay
};

// One channel: `bits` of storage per pixel, taken from data bits shift+bits-1 .. shift of the
// 12-bit value a write carries (WID data, or the LSM colour of graphics).
struct ChannelSpec {
  ChannelRole role = ChannelRole::Red;
  int bits = 8;
  int shift = 0;
};

// The cards that can answer an SPD bit (gmr27-sources.md, "Peripheral map").
enum class Peripheral : std::uint8_t {
  None,
  Digitizer,     // TV camera digitizer: accepted, not emulated
  Cursors,       // four independent cursors
  VideoControl,  // grey or colour
  ColourMaps,    // the video lookup table(s)
  ZoomPan,       // zoom and pan card
  MemoryReadback,
  ByteUnpacker,
  Interrupts,  // ENTER button / trackball interrupt word
  SelfTest,
};

// How the video path turns channels into colour.
enum class VideoPath : std::uint8_t {
  ThreeMaps,  // three 8-bit channels through three 256-entry 8-bit maps (default)
  Packed444,  // one 12-bit image through a 4096-entry 12-bit table, blue 11-8 green 7-4 red 3-0
};

struct Config {
  std::string name;
  std::vector<ChannelSpec> channels;  // index = LDC bit number
  VideoPath video = VideoPath::ThreeMaps;
  int displayedLines = MEMORY_SIZE;  // lines 0 .. displayedLines-1 (from the scroll origin)
  std::array<Peripheral, MAX_CHANNELS> peripherals{};  // index = SPD bit number

  // --- Switches for what the sources leave open. Each is UNVERIFIED. ---
  // LSM masks the bits WID writes. Off by default in both configurations: UMD's driver manual
  // makes each program re-send LSM only where it matters, and the programs that write pixels
  // never send it (docs/reference/gmr27-sources.md, "LSM and pixel writes"); UMD's intro.n says
  // the masks apply to writes, so masking stays a switch.
  bool lsmMasksWid = false;
  // The A (additive) bit leaves the background pixels of characters and graphic data unwritten
  // (true), or has no effect (false).
  bool additiveTransparent = true;
  // With R and Z both set, unselected subchannels are written 0 (false) or 1 (true).
  bool reverseZeroWritesOnes = false;
  // WGD draws its bits 7..0 left to right (true) or 0..7 (false).
  bool wgdMsbFirst = true;
  // LUM applies after each WGD (as after WAC).
  bool wgdUpdates = true;
  // The overlay bit is set by any selected data bit (true) or by data bit 0 only (false).
  bool overlayAnyBit = true;
  // Memory readback with several channels enabled ORs their values (true) or reads the
  // lowest-numbered enabled channel (false).
  bool readbackOr = true;
  // The zoom/pan point is the centre of the zoomed view (true) or its lower-left corner (false).
  bool panCentre = true;
  // H and W double WID pixels (2x1, 1x2 or 2x2), as gxap's "double size I/O" suggests.
  bool doubleSizeWid = true;

  // The default configuration: the Utah unit's three 8-bit channels R, G, B (LDC bits 0, 1, 2), a
  // 1-bit white overlay at LDC bit 3, three 256-entry maps chosen by LPA bits 11-10, the zoom/pan
  // card at SPD 0200, all 512 lines shown.
  static Config standard();
  // The University of Maryland unit: 12-bit pixels (LDC bit 0 = bits 7-0, bit 1 = bits 11-8), the
  // overlay at LDC bit 2, a 4096 x 12-bit table, 480 lines shown, no zoom/pan card.
  static Config maryland();
  // "default" or "maryland", optionally followed by switches: "default:lsm-masks-wid=on,...".
  static std::optional<Config> parse(std::string_view spec, std::string& error);

  // Sets one switch by its documented name ("lsm-masks-wid", value "off"/"on", ...).
  bool set(std::string_view option, std::string_view value, std::string& error);
  // The name followed by every switch that differs from the preset, in parse()'s form.
  std::string spec() const;

  struct OptionInfo {
    std::string_view name;
    std::string_view values;  // e.g. "on|off"
    std::string_view description;
  };
  static const std::vector<OptionInfo>& options();
  // The current value of a switch, in set()'s form.
  std::optional<std::string> get(std::string_view option) const;

  // SPD bit of the first card of this kind, or -1.
  int peripheralBit(Peripheral p) const;
  // The bits of a 12-bit data value that some image channel (not the overlay) stores.
  unsigned imageDataMask() const;
};

}  // namespace grinnell::device
