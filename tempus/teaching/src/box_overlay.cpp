// Box outlines, numbers and segments on the overlay plane as GMR-27 words (see box_overlay.h).
//
// Models: vectors by the GWRITE bit, chained outlines, WAC characters, into the overlay channel.
// Sources: docs/reference/gmr27-sources.md, "Write mode", "Update mode", "The W bit", "Channels and
// subchannels", "Vectors and rectangles", "Characters" and "Pixel stores".
// Not emulated: nothing of 1984 (FIDELITY: overlay drawings are for teaching).
#include "tempus/teaching/box_overlay.h"

#include <algorithm>
#include <cstddef>

#include <grinnell/protocol/encode.h>
#include <grinnell/protocol/mode_bits.h>

namespace tempus {

namespace enc = grinnell::protocol::encode;
namespace lum = grinnell::protocol::lum;
namespace lwm = grinnell::protocol::lwm;
using grinnell::protocol::Word;

namespace {

// A 9-bit register operand: negative values as two's complement, as the sources send them.
unsigned nine(int v) { return unsigned(v) & 0777u; }

// The channel, the drawing colour (every subchannel: a 1-bit overlay is set by any selected bit)
// and the write mode: Z on, so every drawn pixel is written 1 and every character background 0.
void setUp(std::vector<Word>& w, unsigned channels, unsigned mode, unsigned update) {
  w.push_back(enc::LDC(channels));
  w.push_back(enc::LSM(07777));
  w.push_back(enc::LWM(mode));
  w.push_back(enc::LUM(update));
}

std::string digits(int index) { return std::to_string(index < 0 ? 0 : index); }

// The characters, each cell advanced by LEB 7 (LUM EBA after each WAC, gmr27-sources.md,
// "Characters").
void appendText(std::vector<Word>& w, const std::string& text, int x, int y) {
  w.push_back(enc::LWM(lwm::Z));
  w.push_back(enc::LUM(lum::EBA));
  w.push_back(enc::LEB(7));
  w.push_back(enc::LEA(nine(x)));
  w.push_back(enc::LLA(nine(y)));
  for (char c : text) w.push_back(enc::WAC(unsigned(static_cast<unsigned char>(c)) & 0177u));
}

}  // namespace

unsigned overlayChannel(DeviceLayout layout) {
  return layout == DeviceLayout::Default ? 010u : 04u;
}

bool boxNumberFits(int index, int w, int h) {
  // 2 pixels of margin left, 1 right; 2 above, 1 below the 9-pixel cell.
  return w >= 3 + 7 * int(digits(index).size()) && h >= 12;
}

std::vector<Word> boxOutlineWords(const BoxPlace& place, int imageHeight, DeviceLayout layout) {
  const PixelRect& r = place.rect;
  const int w = r.x1 - r.x0, h = r.y1 - r.y0;
  const int bottom = imageHeight - r.y1, top = imageHeight - 1 - r.y0;  // device lines
  std::vector<Word> words;
  // Four vectors chained by LUM EBA|LBA: each starts where the last ended (it1.c's border).
  setUp(words, overlayChannel(layout), lwm::V | lwm::Z, lum::EBA | lum::LBA);
  words.push_back(enc::LEA(nine(r.x0)));
  words.push_back(enc::LLA(nine(bottom)));
  const int legs[4][2] = {{w - 1, 0}, {0, h - 1}, {-(w - 1), 0}, {0, -(h - 1)}};
  for (const auto& leg : legs) {
    words.push_back(enc::LEB(nine(leg[0])));
    words.push_back(enc::LLB(nine(leg[1]), true));  // GWRITE: the vector is drawn now
  }
  if (boxNumberFits(place.index, w, h)) appendText(words, digits(place.index), r.x0 + 2, top - 10);
  return words;
}

std::vector<Word> segmentWords(const std::vector<DeviceSegment>& segments, DeviceLayout layout) {
  std::vector<Word> words;
  if (segments.empty()) return words;
  setUp(words, overlayChannel(layout), lwm::V | lwm::Z, 0);
  for (const DeviceSegment& s : segments) {
    // PGPLOT's line: LEA x0, LEB dx, LLA y0, LLB dy with GWRITE (gmr27-sources.md, "The W bit").
    words.push_back(enc::LEA(nine(s.x0)));
    words.push_back(enc::LLA(nine(s.y0)));
    words.push_back(enc::LEB(nine(s.x1 - s.x0)));
    words.push_back(enc::LLB(nine(s.y1 - s.y0), true));
  }
  return words;
}

std::vector<Word> textWords(const std::string& text, int x, int y, unsigned channels) {
  std::vector<Word> words;
  words.push_back(enc::LDC(channels));
  words.push_back(enc::LSM(07777));
  appendText(words, text, x, y);
  return words;
}

namespace {

// A w x h rectangle of `value` written pixel by pixel into `channels` (the box writer's pattern:
// LUM EBA after each WID, SLU LBA|EC at each row's end), from line `bottom` up.
void fillWords(std::vector<Word>& w, unsigned channels, int x, int bottom, int width, int height,
               unsigned value) {
  if (width <= 0 || height <= 0) return;
  w.push_back(enc::LDC(channels));
  w.push_back(enc::LSM(07777));
  w.push_back(enc::LWM(lwm::Z));
  w.push_back(enc::LUM(lum::EBA));
  w.push_back(enc::LEB(1));
  w.push_back(enc::LLB(1));
  w.push_back(enc::LEC(nine(x)));
  w.push_back(enc::LEA(nine(x)));
  w.push_back(enc::LLA(nine(bottom)));
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) w.push_back(enc::WID(value));
    w.push_back(enc::SLU(lum::LBA | lum::EC));
  }
}

constexpr int LEGEND_X = 2, LEGEND_PITCH = 11;

}  // namespace

PixelRect legendRect(const std::vector<LegendEntry>& entries, int imageWidth, int imageHeight) {
  std::size_t longest = 0;
  for (const LegendEntry& e : entries) longest = std::max(longest, e.label.size());
  PixelRect r;
  r.x0 = LEGEND_X;
  r.y0 = 2;
  r.x1 = std::min(imageWidth, LEGEND_X + 16 + 7 * int(longest) + 3);
  r.y1 = std::min(imageHeight, 2 + LEGEND_PITCH * int(entries.size()) + 3);
  if (r.x1 < r.x0) r.x1 = r.x0;
  if (r.y1 < r.y0) r.y1 = r.y0;
  return r;
}

std::vector<Word> legendWords(const std::vector<LegendEntry>& entries, int imageWidth,
                              int imageHeight, DeviceLayout layout) {
  std::vector<Word> words;
  if (entries.empty()) return words;
  const unsigned image = layout == DeviceLayout::Default ? 07u : 03u;
  const PixelRect r = legendRect(entries, imageWidth, imageHeight);
  // The backing: image rows r.y0 .. r.y1 - 1 are device lines H - r.y1 .. H - 1 - r.y0.
  fillWords(words, image, r.x0, imageHeight - r.y1, r.x1 - r.x0, r.y1 - r.y0, entries.back().index);
  // The overlay cleared over the same rectangle, so no box outline or number drawn before
  // crosses the labels or the swatches.
  fillWords(words, overlayChannel(layout), r.x0, imageHeight - r.y1, r.x1 - r.x0, r.y1 - r.y0, 0);
  const int top = imageHeight - 3;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const int bottom = top - 10 - LEGEND_PITCH * int(k);
    if (bottom < 0) break;
    fillWords(words, image, LEGEND_X + 3, bottom, 9, 9, entries[k].index);
  }
  setUp(words, overlayChannel(layout), lwm::Z, lum::EBA);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const int bottom = top - 10 - LEGEND_PITCH * int(k);
    if (bottom < 0) break;
    appendText(words, entries[k].label, LEGEND_X + 16, bottom);
  }
  return words;
}

}  // namespace tempus
