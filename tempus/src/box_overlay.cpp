// Box outlines, numbers and segments on the overlay plane as GMR-27 words (see box_overlay.h).
//
// Models: vectors by the GWRITE bit, chained outlines, WAC characters, into the overlay channel.
// Sources: docs/reference/gmr27-sources.md, "Write mode", "Update mode", "The W bit", "Channels and
// subchannels", "Vectors and rectangles", "Characters" and "Pixel stores".
// Not emulated: nothing of 1984 (FIDELITY: overlay drawings are for teaching).
#include "tempus/box_overlay.h"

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

unsigned overlayChannel(DeviceLayout layout) { return layout == DeviceLayout::Default ? 010u : 04u; }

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

}  // namespace tempus
