#pragma once
// A false-colour view of the modified depth buffer, the Grinnell way: each cell becomes a
// colour-map index and the colour maps hold the palette (pseudo-colour). The box writer sends the
// indices as WID data to every image channel at once and loads the palette in its prologue; the
// views themselves (teaching_views.h) never see a word.
#include <cstdint>
#include <string>
#include <vector>

#include "tempus/buffer_box.h"
#include "tempus/raster.h"

namespace tempus {

// One palette entry as 8-bit codes.
struct PaletteColour {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const PaletteColour&) const = default;
};

// One line of a view's legend: what the colour of `index` means ("UMBRA (DL 10)").
struct LegendEntry {
  unsigned index = 0;
  std::string label;  // in the device's character set (capitals)
  bool operator==(const LegendEntry&) const = default;
};

class IndexCoder {
 public:
  virtual ~IndexCoder() = default;
  // What the colours mean, in index order, the background last (a long ramp: evenly spaced steps).
  virtual std::vector<LegendEntry> legend() const { return {}; }
  // Entry i is the colour of index i; at most as many entries as the device's map has (256 in
  // the default configuration, 4096 in the Maryland one). Entries past the end show black.
  virtual const std::vector<PaletteColour>& palette() const = 0;
  // The index of every cell of `rect` (which lies inside box.rect), row by row from its top.
  virtual void indices(const BufferBox& box, const PixelRect& rect,
                       std::vector<unsigned>& out) const = 0;
};

}  // namespace tempus
