#include "contact_sheet.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include <tempus/box_writer.h>
#include <tempus/teaching/box_overlay.h>

#include "device_output.h"

namespace tempus::app {

imageio::Image shrink(const imageio::Image& image, int width, int height) {
  imageio::Image out;
  out.width = width;
  out.height = height;
  out.channels = image.channels;
  out.pixels.assign(std::size_t(width) * std::size_t(height) * std::size_t(image.channels), 0);
  const double sx = double(image.width) / width, sy = double(image.height) / height;
  const int c = image.channels;
  for (int y = 0; y < height; ++y) {
    const double y0 = y * sy, y1 = (y + 1) * sy;
    for (int x = 0; x < width; ++x) {
      const double x0 = x * sx, x1 = (x + 1) * sx;
      std::vector<double> sum(std::size_t(c), 0.0);
      double area = 0.0;
      for (int v = int(y0); v < int(std::ceil(y1)) && v < image.height; ++v) {
        const double fy = std::min(y1, v + 1.0) - std::max(y0, double(v));
        for (int u = int(x0); u < int(std::ceil(x1)) && u < image.width; ++u) {
          const double f = fy * (std::min(x1, u + 1.0) - std::max(x0, double(u)));
          const std::uint8_t* p = image.row(v) + std::size_t(u) * std::size_t(c);
          for (int k = 0; k < c; ++k) sum[std::size_t(k)] += f * p[k];
          area += f;
        }
      }
      std::uint8_t* q = out.row(y) + std::size_t(x) * std::size_t(c);
      for (int k = 0; k < c; ++k)
        q[k] = std::uint8_t(std::lround(area > 0.0 ? sum[std::size_t(k)] / area : 0.0));
    }
  }
  return out;
}

std::string figureLabel(const std::string& stem) {
  if (stem.size() > 3 && stem.compare(0, 3, "fig") == 0 &&
      std::all_of(stem.begin() + 3, stem.end(),
                  [](char ch) { return std::isdigit(static_cast<unsigned char>(ch)); })) {
    return "FIG " + std::to_string(std::stoi(stem.substr(3)));
  }
  std::string label = stem;
  for (char& ch : label) ch = char(std::toupper(static_cast<unsigned char>(ch)));
  return label;
}

imageio::Image composeContactSheet(const std::vector<SheetEntry>& entries,
                                   grinnell::protocol::WordSink& words,
                                   const grinnell::device::Device& device) {
  const int n = std::max<int>(1, int(entries.size()));
  const int cols = int(std::ceil(std::sqrt(double(n))));
  const int rows = (n + cols - 1) / cols;
  const int cellW = SHEET_SIDE / cols, cellH = SHEET_SIDE / rows;
  constexpr int MARGIN = 4, LABEL = 9 + 2;  // a 7 x 9 character cell and two pixels above it

  BoxWriter writer(words);
  writer.startFrame(SHEET_SIDE, SHEET_SIDE);
  writer.writePrologue();
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const imageio::Image& image = entries[k].image;
    const int cx = int(k % std::size_t(cols)) * cellW, cy = int(k / std::size_t(cols)) * cellH;
    // The thumbnail fits the cell above its label, keeping the figure's aspect.
    const double scale = std::min(double(cellW - 2 * MARGIN) / image.width,
                                  double(cellH - 2 * MARGIN - LABEL) / image.height);
    const int tw = std::max(1, int(std::lround(image.width * scale)));
    const int th = std::max(1, int(std::lround(image.height * scale)));
    const imageio::Image thumb = shrink(image, tw, th);
    const int tx = cx + (cellW - tw) / 2, ty = cy + MARGIN;
    BufferBox box;
    box.allocate(PixelRect{tx, ty, tx + tw, ty + th}, 0);
    for (int y = 0; y < th; ++y) {
      for (int x = 0; x < tw; ++x) {
        const std::uint8_t* p = thumb.row(y) + std::size_t(x) * std::size_t(thumb.channels);
        const std::uint8_t g = p[0];
        const std::uint8_t gc = thumb.channels >= 3 ? p[1] : g, bc = thumb.channels >= 3 ? p[2] : g;
        // encode8(code / 255) is the code again: the device gets the figure's own codes.
        box.intensity[box.index(tx + x, ty + y)] = Vec3(g / 255.0, gc / 255.0, bc / 255.0);
      }
    }
    writer.writeBox(BoxPlace{int(k), box.rect}, box);
    // The label, centred under the thumbnail, cut to the cell's width.
    std::string label = entries[k].label.substr(0, std::size_t(std::max(0, (cellW - 2) / 7)));
    const int lx = cx + (cellW - 7 * int(label.size())) / 2;
    const int labelTop = ty + th + 2;                  // image row of the cell's top
    const int line = SHEET_SIDE - 1 - (labelTop + 8);  // device line of the cell's bottom row
    words.write(textWords(label, lx, line, 07));
  }
  return videoWindow(device, SHEET_SIDE, SHEET_SIDE);
}

}  // namespace tempus::app
