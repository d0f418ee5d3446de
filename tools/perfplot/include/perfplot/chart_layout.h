#pragma once
// Where everything of a line chart goes on the device: the frame and the plotting area inside
// it, both axes with their ticks, the title, the axis labels, the tick labels and the legend, all
// in device coordinates (element, line; line 0 at the bottom) of a W x H window whose
// lower-left corner is device (0, 0).
//
// Text is in the GMR-27's 7 x 9 character cells (the title at double size when it fits), so the
// layout counts characters: the y axis gets as many ticks as have 12 lines between them, the x
// axis as many as have labels a cell apart. From the top: the title, the y axis label (written
// level above the axis, since the device writes only upright characters), the frame; below it
// the tick labels, the x axis label and the legend in rows.
#include <string>
#include <string_view>
#include <vector>

#include "perfplot/axis.h"
#include "perfplot/series.h"

namespace perfplot {

inline constexpr int TEXT_CELL_WIDTH = 7;  // the device's character cell, advanced by LEB 7
inline constexpr int TEXT_CELL_HEIGHT = 9;
inline constexpr int MIN_CHART_SIZE = 128;
inline constexpr int MAX_CHART_SIZE = 512;  // the device's refresh memory

struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // inclusive corners, x0 <= x1, y0 <= y1
};

struct TextItem {
  std::string text;  // in the device's character set (deviceText)
  int x = 0;         // the lower-left corner of the first cell
  int y = 0;
  int scale = 1;  // 2: double width and height (LWM H and W)
};

struct LegendItem {
  int series = 0;
  int x0 = 0, x1 = 0, y = 0;  // the sample line; its marker sits at the middle
};

struct ChartOptions {
  std::string title;
  std::string xLabel;
  std::string yLabel;
  AxisScale xScale = AxisScale::Linear;
  AxisScale yScale = AxisScale::Linear;
  int width = 512;
  int height = 384;
};

struct ChartLayout {
  int width = 0;
  int height = 0;
  PixelBox frame;  // the axes' box
  PixelBox plot;   // where the axes' ends fall: the frame less a margin, so markers stay inside
  Axis x;
  Axis y;
  std::vector<int> xTicks;  // the element of each x tick
  std::vector<int> yTicks;  // the line of each y tick
  std::vector<TextItem> texts;
  std::vector<LegendItem> legend;
  std::vector<std::string> notes;  // text cut to fit

  int xPixel(double v) const;
  int yPixel(double v) const;
};

// The text as the device can write it: lower case raised to upper case, characters outside the
// 64-character set (040-0137) replaced ('{' '(' , '}' ')', '|' '!', '~' '-', '`' '\'', anything
// else '?', one per UTF-8 character).
std::string deviceText(std::string_view text);

// Fails when the size is outside 128-512 either way, there are no series or more than
// MAX_SERIES, a log axis meets a value that is not positive, or the text leaves no room to plot.
bool layoutChart(const ChartOptions& options, const std::vector<Series>& series,
                 ChartLayout& layout, std::string& error);

}  // namespace perfplot
