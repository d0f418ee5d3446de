// The chart as GMR-27 words (see chart_words.h).
//
// Models: palette loading, erase, vectors, rectangles and characters of the default unit.
// Sources: docs/reference/gmr27-sources.md, "Write mode", "Update mode", "The W bit", "Channels and
// subchannels", "Vectors and rectangles", "Characters", "Pixel stores", "Lookup table" and "Write
// rules".
// Not emulated: nothing of 1984 (FIDELITY: a chart tool of this project, drawn as a host would).
#include "perfplot/chart_words.h"

#include <cstddef>
#include <string>
#include <utility>

#include <grinnell/protocol/encode.h>
#include <grinnell/protocol/mode_bits.h>

#include "perfplot/chart_palette.h"

namespace perfplot {

namespace enc = grinnell::protocol::encode;
namespace lum = grinnell::protocol::lum;
namespace lwm = grinnell::protocol::lwm;
namespace lut = grinnell::protocol::lut;
namespace spd = grinnell::protocol::spd;
using grinnell::protocol::Word;

namespace {

constexpr unsigned IMAGE_CHANNELS = 07;  // LDC: red 01, green 02, blue 04
constexpr unsigned OVERLAY = 010;        // LDC: the default unit's white overlay

// A 9-bit register operand: negative deltas as two's complement, as the sources send them.
unsigned nine(int v) { return unsigned(v) & 0777u; }

class Words {
 public:
  void add(Word w) { m_words.push_back(w); }

  // PGPLOT's line: LEA x0, LLA y0, LEB dx, LLB dy with GWRITE (under LUM 0 the position stays).
  void segment(int x0, int y0, int x1, int y1) {
    add(enc::LEA(nine(x0)));
    add(enc::LLA(nine(y0)));
    add(enc::LEB(nine(x1 - x0)));
    add(enc::LLB(nine(y1 - y0), true));
  }

  // A filled rectangle: EGW without V, the box between the two corners.
  void rectangle(int x0, int y0, int x1, int y1) {
    add(enc::LWM(lwm::Z));
    segment(x0, y0, x1, y1);
    add(enc::LWM(lwm::V | lwm::Z));
  }

  // Marker shapes by series: a filled square, a hollow square, a plus, a cross (for readers
  // who cannot tell the colours apart).
  void marker(int shape, int x, int y) {
    switch (shape % 4) {
      case 0: rectangle(x - 2, y - 2, x + 2, y + 2); break;
      case 1:
        segment(x - 3, y - 3, x + 3, y - 3);
        segment(x + 3, y - 3, x + 3, y + 3);
        segment(x + 3, y + 3, x - 3, y + 3);
        segment(x - 3, y + 3, x - 3, y - 3);
        break;
      case 2:
        segment(x - 3, y, x + 3, y);
        segment(x, y - 3, x, y + 3);
        break;
      default:
        segment(x - 3, y - 3, x + 3, y + 3);
        segment(x - 3, y + 3, x + 3, y - 3);
        break;
    }
  }

  std::vector<Word> take() { return std::move(m_words); }

 private:
  std::vector<Word> m_words;
};

// The video path: the palette in the three maps (LPA bits 11-10 choose the map, each LPD writes
// an entry and steps the address), colour mode with the overlay shown, the cursors hidden, zoom
// off, the scroll origin home, then the whole memory of every channel erased.
void setUp(Words& w) {
  w.add(enc::SPD(spd::LOOKUP));
  w.add(enc::LPR(0, 0));  // the maps in the path (not bypassed)
  const unsigned maps[3] = {lut::RED, lut::GREEN, lut::BLUE};
  for (unsigned c = 0; c < 3; ++c) {
    w.add(enc::LPA(maps[c]));
    for (unsigned i = 0; i < 256; ++i) {
      const Rgb colour = paletteColour(i);
      w.add(enc::LPD(c == 0 ? colour.r : c == 1 ? colour.g : colour.b));
    }
  }
  w.add(enc::SPD(spd::VCNTRL));
  w.add(enc::LPR(0, 0));  // colour, not grey
  w.add(enc::LPR(1, 1));  // the overlay shown
  w.add(enc::SPD(spd::CURSOR));
  w.add(enc::LPR(0, 0));  // no cursor visible
  w.add(enc::SPD(spd::ZOOM));
  w.add(enc::LPR(0, 0));  // zoom off
  w.add(enc::SPD(0));
  w.add(enc::SLU(lum::SHOME));
  w.add(enc::LDC(IMAGE_CHANNELS | OVERLAY));
  w.add(enc::LSM(07777));
  w.add(enc::LWM(0));
  w.add(enc::LUM(0));
  w.add(enc::ERS());
}

void grid(Words& w, const ChartLayout& l) {
  w.add(enc::LDC(IMAGE_CHANNELS));
  w.add(enc::LSM(GRID_INDEX));
  w.add(enc::LWM(lwm::V | lwm::Z));
  for (int x : l.xTicks) {
    if (x > l.frame.x0 && x < l.frame.x1) w.segment(x, l.frame.y0 + 1, x, l.frame.y1 - 1);
  }
  for (int y : l.yTicks) {
    if (y > l.frame.y0 && y < l.frame.y1) w.segment(l.frame.x0 + 1, y, l.frame.x1 - 1, y);
  }
}

void seriesLines(Words& w, const ChartLayout& l, const std::vector<Series>& series) {
  for (std::size_t k = 0; k < series.size(); ++k) {
    const std::vector<SeriesPoint>& points = series[k].points;
    w.add(enc::LSM(seriesIndex(int(k))));
    if (points.size() > 1) {
      // One chained polyline: each vector starts where the last ended (LUM EBA|LBA).
      w.add(enc::LUM(lum::EBA | lum::LBA));
      int x = l.xPixel(points[0].x), y = l.yPixel(points[0].y);
      w.add(enc::LEA(nine(x)));
      w.add(enc::LLA(nine(y)));
      for (std::size_t i = 1; i < points.size(); ++i) {
        const int nx = l.xPixel(points[i].x), ny = l.yPixel(points[i].y);
        w.add(enc::LEB(nine(nx - x)));
        w.add(enc::LLB(nine(ny - y), true));
        x = nx;
        y = ny;
      }
      w.add(enc::LUM(0));
    }
    for (const SeriesPoint& p : points) w.marker(int(k), l.xPixel(p.x), l.yPixel(p.y));
  }
  for (const LegendItem& item : l.legend) {
    w.add(enc::LSM(seriesIndex(item.series)));
    w.segment(item.x0, item.y, item.x1, item.y);
    w.marker(item.series, (item.x0 + item.x1) / 2, item.y);
  }
}

void axes(Words& w, const ChartLayout& l) {
  w.add(enc::LDC(OVERLAY));
  w.add(enc::LSM(07777));
  w.add(enc::LWM(lwm::V));
  // The frame as four chained vectors (it1.c's border).
  const int fw = l.frame.x1 - l.frame.x0, fh = l.frame.y1 - l.frame.y0;
  w.add(enc::LUM(lum::EBA | lum::LBA));
  w.add(enc::LEA(nine(l.frame.x0)));
  w.add(enc::LLA(nine(l.frame.y0)));
  const int legs[4][2] = {{fw, 0}, {0, fh}, {-fw, 0}, {0, -fh}};
  for (const auto& leg : legs) {
    w.add(enc::LEB(nine(leg[0])));
    w.add(enc::LLB(nine(leg[1]), true));
  }
  w.add(enc::LUM(0));
  for (int x : l.xTicks) w.segment(x, l.frame.y0 - 4, x, l.frame.y0 - 1);
  for (int y : l.yTicks) w.segment(l.frame.x0 - 4, y, l.frame.x0 - 1, y);
}

void texts(Words& w, const ChartLayout& l) {
  // LDC and LSM still select the overlay with every subchannel.
  w.add(enc::LUM(lum::EBA));
  for (int scale : {1, 2}) {
    bool set = false;
    for (const TextItem& t : l.texts) {
      if (t.scale != scale || t.text.empty()) continue;
      if (!set) {
        w.add(enc::LWM(scale == 2 ? lwm::A | lwm::H | lwm::W : lwm::A));
        w.add(enc::LEB(unsigned(TEXT_CELL_WIDTH * scale)));
        set = true;
      }
      w.add(enc::LEA(nine(t.x)));
      w.add(enc::LLA(nine(t.y)));
      for (char c : t.text) w.add(enc::WAC(unsigned(static_cast<unsigned char>(c)) & 0177u));
    }
  }
  w.add(enc::LUM(0));
}

}  // namespace

std::vector<Word> chartWords(const ChartLayout& layout, const std::vector<Series>& series) {
  Words w;
  setUp(w);
  grid(w, layout);
  w.add(enc::LWM(lwm::V | lwm::Z));
  seriesLines(w, layout, series);
  axes(w, layout);
  texts(w, layout);
  return w.take();
}

}  // namespace perfplot
