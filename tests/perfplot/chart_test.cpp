// The chart's layout and its words, executed on the emulated device: the palette in the colour
// maps, each series' points in its colour, the frame and ticks white, the title in the device's
// own glyphs, no device events.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <grinnell/device/device.h>
#include <grinnell/device/font.h>
#include <grinnell/protocol/encode.h>

#include "perfplot/chart_layout.h"
#include "perfplot/chart_palette.h"
#include "perfplot/chart_words.h"

namespace {

using perfplot::ChartLayout;
using perfplot::ChartOptions;
using perfplot::Rgb;
using perfplot::Series;

constexpr Rgb WHITE{255, 255, 255};
constexpr Rgb BLACK{0, 0, 0};

std::vector<Series> twoSeries() {
  return {Series{"square", {{1, 1, "a/1"}, {2, 4, "a/2"}, {4, 16, "a/4"}}},
          Series{"hollow", {{1, 2, "b/1"}, {2, 3, "b/2"}, {4, 5, "b/4"}}}};
}

ChartOptions options(int w = 320, int h = 240) {
  ChartOptions o;
  o.title = "Ab";
  o.xLabel = "points";
  o.yLabel = "ms";
  o.xScale = perfplot::AxisScale::Log;
  o.width = w;
  o.height = h;
  return o;
}

// The device's picture at device (x, y) (line 0 at the bottom of the 512-line frame).
Rgb at(const grinnell::device::VideoFrame& frame, int x, int y) {
  const std::uint8_t* p = frame.pixel(x, frame.height - 1 - y);
  return Rgb{p[0], p[1], p[2]};
}

struct Drawn {
  ChartLayout layout;
  grinnell::device::VideoFrame frame;
  std::uint64_t events = 0;
};

Drawn draw(const ChartOptions& o, const std::vector<Series>& series) {
  Drawn d;
  std::string error;
  EXPECT_TRUE(perfplot::layoutChart(o, series, d.layout, error)) << error;
  grinnell::device::Device device;
  device.execute(perfplot::chartWords(d.layout, series));
  d.frame = device.video();
  d.events = device.counters().totalEvents();
  return d;
}

TEST(DeviceText, UpperCaseInTheDevicesSet) {
  EXPECT_EQ(perfplot::deviceText("Real time (ms) {x}|~`"), "REAL TIME (MS) (X)!-'");
  EXPECT_EQ(perfplot::deviceText("caf\xC3\xA9\t1"), "CAF??1");
  EXPECT_EQ(perfplot::deviceText("a_b^[c]@\\"), "A_B^[C]@\\");
}

TEST(ChartLayout, RefusesWhatCannotBeDrawn) {
  ChartLayout layout;
  std::string error;
  EXPECT_FALSE(perfplot::layoutChart(options(100, 240), twoSeries(), layout, error));
  EXPECT_EQ(error,
            "the chart must be 128 to 512 pixels each way (the device's memory is 512 x 512), not "
            "100x240");
  EXPECT_FALSE(perfplot::layoutChart(options(513, 240), twoSeries(), layout, error));
  // 128 x 128 with a title, two axis labels and a legend in two rows leaves 9 lines to plot.
  EXPECT_FALSE(perfplot::layoutChart(options(128, 128), twoSeries(), layout, error));
  EXPECT_EQ(
      error,
      "a 128x128 chart leaves no room to plot beside its text (a larger --size, or less text)");
  ChartOptions bare = options(128, 128);
  bare.title = bare.xLabel = bare.yLabel = "";
  EXPECT_TRUE(perfplot::layoutChart(bare, twoSeries(), layout, error)) << error;
  std::vector<Series> nine(9, Series{"s", {{1, 1, "r"}}});
  EXPECT_FALSE(perfplot::layoutChart(options(), nine, layout, error));
  EXPECT_EQ(error, "9 series, but at most 8 can be told apart; choose them with --series");
  ChartOptions logY = options();
  logY.yScale = perfplot::AxisScale::Log;
  std::vector<Series> withZero = {Series{"z", {{1, 0, "z/1"}, {2, 1, "z/2"}}}};
  EXPECT_FALSE(perfplot::layoutChart(logY, withZero, layout, error));
  EXPECT_NE(error.find("--log-y: series 'z' has y = 0"), std::string::npos) << error;
  EXPECT_NE(error.find("a logarithmic axis needs positive values"), std::string::npos) << error;
}

TEST(ChartLayout, TicksAtTheirValuesLabelsApartAndEverythingInside) {
  const ChartOptions o = options(512, 384);
  ChartLayout l;
  std::string error;
  ASSERT_TRUE(perfplot::layoutChart(o, twoSeries(), l, error)) << error;
  // Log x over powers of two: exactly 1 .. 4; linear y from 0 (16 is the largest value).
  EXPECT_EQ(l.x.lo, 1.0);
  EXPECT_EQ(l.x.hi, 4.0);
  EXPECT_EQ(l.y.lo, 0.0);
  EXPECT_GE(l.y.hi, 16.0);
  EXPECT_EQ(l.xPixel(1), l.plot.x0);
  EXPECT_EQ(l.xPixel(4), l.plot.x1);
  EXPECT_EQ(l.xPixel(2), (l.plot.x0 + l.plot.x1 + 1) / 2);
  EXPECT_EQ(l.yPixel(0), l.plot.y0);
  ASSERT_EQ(l.xTicks.size(), l.x.ticks.size());
  for (std::size_t k = 0; k < l.x.ticks.size(); ++k)
    EXPECT_EQ(l.xTicks[k], l.xPixel(l.x.ticks[k].value));
  for (std::size_t k = 1; k < l.yTicks.size(); ++k) EXPECT_GE(l.yTicks[k] - l.yTicks[k - 1], 12);
  EXPECT_LT(l.frame.x0, l.plot.x0);
  EXPECT_GT(l.frame.x1, l.plot.x1);
  for (const perfplot::TextItem& t : l.texts) {
    EXPECT_GE(t.x, 0) << t.text;
    EXPECT_LE(t.x + int(t.text.size()) * 7 * t.scale, o.width) << t.text;
    EXPECT_GE(t.y, 0) << t.text;
    EXPECT_LE(t.y + 9 * t.scale, o.height) << t.text;
  }
  ASSERT_EQ(l.legend.size(), 2u);
  EXPECT_TRUE(l.notes.empty());
}

TEST(ChartWords, EachSeriesInItsColourOnTheDevice) {
  const std::vector<Series> series = twoSeries();
  const Drawn d = draw(options(), series);
  EXPECT_EQ(d.events, 0u);
  const ChartLayout& l = d.layout;
  for (std::size_t k = 0; k < series.size(); ++k) {
    const Rgb colour = perfplot::SERIES_COLOURS[k];
    for (const perfplot::SeriesPoint& p : series[k].points) {
      const int x = l.xPixel(p.x), y = l.yPixel(p.y);
      // The point itself: the polyline's vertex (and the filled square's centre).
      EXPECT_EQ(at(d.frame, x, y), colour) << series[k].label << " x " << p.x;
      if (k == 0) {
        EXPECT_EQ(at(d.frame, x + 2, y + 2), colour);  // the filled square's corner
      }
      if (k == 1) {
        EXPECT_EQ(at(d.frame, x + 3, y + 1), colour);  // the hollow square's right side
        EXPECT_NE(at(d.frame, x + 2, y + 1), colour);  // and its inside (off the line)
      }
    }
    const perfplot::LegendItem& item = l.legend[k];
    EXPECT_EQ(at(d.frame, item.x0, item.y), colour);
    EXPECT_EQ(at(d.frame, item.x1, item.y), colour);
  }
}

TEST(ChartWords, FrameTicksAndGridOnTheDevice) {
  const Drawn d = draw(options(), twoSeries());
  const ChartLayout& l = d.layout;
  EXPECT_EQ(at(d.frame, l.frame.x0, l.frame.y0), WHITE);
  EXPECT_EQ(at(d.frame, l.frame.x1, l.frame.y1), WHITE);
  EXPECT_EQ(at(d.frame, (l.frame.x0 + l.frame.x1) / 2, l.frame.y1), WHITE);
  for (int x : l.xTicks) {
    EXPECT_EQ(at(d.frame, x, l.frame.y0 - 4), WHITE);
    EXPECT_EQ(at(d.frame, x, l.frame.y0 - 5), BLACK);
  }
  for (int y : l.yTicks) EXPECT_EQ(at(d.frame, l.frame.x0 - 4, y), WHITE);
  // A grid line just under the frame's top, where no series reaches, and nothing beside it.
  EXPECT_EQ(at(d.frame, l.xTicks[1], l.frame.y1 - 2), perfplot::GRID_COLOUR);
  EXPECT_EQ(at(d.frame, l.xTicks[1] + 1, l.frame.y1 - 2), BLACK);
  // Outside the chart's window the memory is erased.
  EXPECT_EQ(at(d.frame, 400, 300), BLACK);
}

TEST(ChartWords, TheTitleInTheDevicesGlyphsAtDoubleSize) {
  const Drawn d = draw(options(), twoSeries());
  const perfplot::TextItem& title = d.layout.texts.front();
  ASSERT_EQ(title.text, "AB");
  ASSERT_EQ(title.scale, 2);
  for (int c = 0; c < 2; ++c) {
    bool inSet = false;
    const unsigned cell =
        grinnell::device::characterCell(unsigned(title.text[std::size_t(c)]), inSet);
    ASSERT_TRUE(inSet);
    for (int row = 0; row < 9; ++row) {
      for (int col = 0; col < 7; ++col) {
        const Rgb want = grinnell::device::glyphPixel(cell, col, row) ? WHITE : BLACK;
        for (int dy = 0; dy < 2; ++dy) {
          for (int dx = 0; dx < 2; ++dx) {
            EXPECT_EQ(at(d.frame, title.x + 14 * c + 2 * col + dx, title.y + 2 * row + dy), want)
                << title.text[std::size_t(c)] << " col " << col << " row " << row;
          }
        }
      }
    }
  }
}

TEST(ChartWords, BeginWithThePaletteAndAreTheSameEveryTime) {
  namespace enc = grinnell::protocol::encode;
  const std::vector<Series> series = twoSeries();
  ChartLayout l;
  std::string error;
  ASSERT_TRUE(perfplot::layoutChart(options(), series, l, error));
  const std::vector<grinnell::protocol::Word> words = perfplot::chartWords(l, series);
  EXPECT_EQ(words, perfplot::chartWords(l, series));
  ASSERT_GT(words.size(), 3u + 3u * 257u);
  EXPECT_EQ(words[0], enc::SPD(040));
  EXPECT_EQ(words[1], enc::LPR(0, 0));
  EXPECT_EQ(words[2], enc::LPA(0));        // the red map from entry 0
  EXPECT_EQ(words[4], enc::LPD(255));      // entry 1: series 1's red
  EXPECT_EQ(words[259], enc::LPA(02000));  // the green map
  grinnell::device::Device device;
  device.execute(words);
  for (unsigned i = 0; i < 256; ++i) {
    const Rgb want = perfplot::paletteColour(i);
    EXPECT_EQ(device.colourMaps().entry(0, i), want.r) << i;
    EXPECT_EQ(device.colourMaps().entry(1, i), want.g) << i;
    EXPECT_EQ(device.colourMaps().entry(2, i), want.b) << i;
  }
}

}  // namespace
