#pragma once
// The video output: what the monitor shows, as an 8-bit RGB image.
//
// Models: the refresh memory read from the scroll origin, through the zoom/pan card, the colour
// maps (or the 4096-entry table), the video control's colour or grey mode, the white overlay
// (when the video control shows it), then the write cursor, the independent cursors and the zoom
// cross-hair.
// Sources: docs/reference/gmr27-sources.md, "Lookup table" and "Video control" (memory -> lookup
// table -> video control -> overlay and cursors), "Independent cursors" and "Zoom and pan".
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace grinnell::device {

// Row 0 is the TOP displayed line (device line height-1 from the scroll origin), as image files
// store rows; pixel (col, row) is rgb[3 * (row * width + col) + 0..2].
struct VideoFrame {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;

  const std::uint8_t* pixel(int col, int row) const {
    return rgb.data() + 3 * (std::size_t(row) * std::size_t(width) + std::size_t(col));
  }

  // The picture of a width x height image written with line 0 at the bottom: the left `width`
  // columns of the bottom `height` displayed lines, as packed RGB rows from the top (row 0 is
  // frame row height() - h). Both sides are clamped to the frame's.
  std::vector<std::uint8_t> window(int w, int h) const {
    w = w < width ? w : width;
    h = h < height ? h : height;
    std::vector<std::uint8_t> out(std::size_t(w) * std::size_t(h) * 3);
    for (int row = 0; row < h; ++row) {
      const std::uint8_t* src = pixel(0, height - h + row);
      std::copy(src, src + std::size_t(w) * 3, out.data() + std::size_t(row) * std::size_t(w) * 3);
    }
    return out;
  }
};

}  // namespace grinnell::device
