// The chart's layout in device coordinates (see chart_layout.h).
#include "perfplot/chart_layout.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "perfplot/chart_palette.h"

namespace perfplot {

namespace {

constexpr int MARGIN = 6;      // around the window's edge
constexpr int TICK = 4;        // tick marks, outside the frame
constexpr int LABEL_GAP = 3;   // between a tick and its label
constexpr int PAD = 6;         // between the frame and the plotting area
constexpr int ROW = 13;        // a legend row
constexpr int SAMPLE = 22;     // a legend entry's sample line
constexpr int ENTRY_GAP = 14;  // between legend entries
constexpr int MIN_PLOT = 40;   // the least plotting area either way

int textWidth(const std::string& text, int scale = 1) {
  return int(text.size()) * TEXT_CELL_WIDTH * scale;
}

// `text` cut to at most `width` pixels of cells, noting the cut.
std::string fitted(std::string text, int width, const char* what, std::vector<std::string>& notes) {
  const std::size_t most = std::size_t(std::max(0, width / TEXT_CELL_WIDTH));
  if (text.size() > most) {
    notes.push_back(std::string(what) + " cut to " + std::to_string(most) +
                    " characters to fit: '" + text.substr(0, most) + "'");
    text.resize(most);
  }
  return text;
}

int place(const Axis& axis, double v, int from, int to) {
  return from + int(std::lround(axis.fraction(v) * double(to - from)));
}

std::vector<double> valuesOf(const std::vector<Series>& series, bool x) {
  std::vector<double> out;
  for (const Series& s : series) {
    for (const SeriesPoint& p : s.points) out.push_back(x ? p.x : p.y);
  }
  return out;
}

bool checkPositive(const std::vector<Series>& series, bool x, std::string& error) {
  for (const Series& s : series) {
    for (const SeriesPoint& p : s.points) {
      const double v = x ? p.x : p.y;
      if (v > 0.0) continue;
      error = std::string(x ? "--log-x" : "--log-y") + ": series '" + s.label + "' has " +
              (x ? "x" : "y") + " = " + std::to_string(v) + " ('" + p.run +
              "'); a logarithmic axis needs positive values";
      return false;
    }
  }
  return true;
}

}  // namespace

int ChartLayout::xPixel(double v) const { return place(x, v, plot.x0, plot.x1); }
int ChartLayout::yPixel(double v) const { return place(y, v, plot.y0, plot.y1); }

std::string deviceText(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 'a' && c <= 'z') {
      out += char(c - 'a' + 'A');
    } else if (c >= 040 && c <= 0137) {
      out += char(c);
    } else if (c == '{' || c == '}' || c == '|' || c == '~' || c == '`') {
      out += c == '{' ? '(' : c == '}' ? ')' : c == '|' ? '!' : c == '~' ? '-' : '\'';
    } else if (c < 0x80 || c >= 0xC0) {
      out += '?';  // a control character, DEL, or the first byte of a UTF-8 character
    }
  }
  return out;
}

namespace {

// From the top: the title (double size when it fits), the y axis label. The top line left for
// the frame.
int placeTitles(const ChartOptions& options, int usable, ChartLayout& layout) {
  const int w = layout.width;
  int top = layout.height - 1 - MARGIN;
  if (std::string title = deviceText(options.title); !title.empty()) {
    const int scale = textWidth(title, 2) <= usable ? 2 : 1;
    title = fitted(title, usable / scale, "the title", layout.notes);
    const int y = top - TEXT_CELL_HEIGHT * scale + 1;
    layout.texts.push_back(TextItem{title, (w - textWidth(title, scale)) / 2, y, scale});
    top = y - 6;
  }
  if (std::string label = deviceText(options.yLabel); !label.empty()) {
    label = fitted(label, usable, "the y axis label", layout.notes);
    const int y = top - TEXT_CELL_HEIGHT + 1;
    layout.texts.push_back(TextItem{label, MARGIN, y, 1});
    top = y - 5;
  }
  return top;
}

// From the bottom: the legend's rows, as many as its entries need. Their count.
int placeLegend(const std::vector<Series>& series, int usable, ChartLayout& layout) {
  std::vector<std::vector<int>> rows(1);
  std::vector<std::string> names;
  int rowWidth = 0;
  for (std::size_t k = 0; k < series.size(); ++k) {
    std::string name =
        fitted(deviceText(series[k].label), usable - SAMPLE - 4, "a legend label", layout.notes);
    const int width = SAMPLE + 4 + textWidth(name);
    if (!rows.back().empty() && rowWidth + ENTRY_GAP + width > usable) {
      rows.emplace_back();
      rowWidth = 0;
    }
    rowWidth += (rows.back().empty() ? 0 : ENTRY_GAP) + width;
    rows.back().push_back(int(k));
    names.push_back(name);
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const int y = MARGIN + int(rows.size() - 1 - r) * ROW;
    int x = MARGIN;
    for (int k : rows[r]) {
      layout.legend.push_back(LegendItem{k, x, x + SAMPLE - 1, y + TEXT_CELL_HEIGHT / 2});
      layout.texts.push_back(TextItem{names[std::size_t(k)], x + SAMPLE + 4, y, 1});
      x += SAMPLE + 4 + textWidth(names[std::size_t(k)]) + ENTRY_GAP;
    }
  }
  return int(rows.size());
}

// The y axis: the most ticks that keep their labels 3 lines apart.
void fitYTicks(const std::vector<double>& ys, const ChartOptions& options, ChartLayout& layout) {
  for (int n = std::min(11, (layout.plot.y1 - layout.plot.y0) / 12 + 1); n >= 2; --n) {
    layout.y = makeAxis(ys, options.yScale, n, options.yScale == AxisScale::Linear);
    layout.yTicks.clear();
    bool fits = true;
    for (const Tick& t : layout.y.ticks) {
      const int line = layout.yPixel(t.value);
      if (!layout.yTicks.empty() && line - layout.yTicks.back() < TEXT_CELL_HEIGHT + 3)
        fits = false;
      layout.yTicks.push_back(line);
    }
    if (fits) break;
  }
}

// The x axis: the most ticks whose labels, centred and kept inside the window, are a cell apart.
// Each label's left edge.
std::vector<int> fitXTicks(const std::vector<double>& xs, const ChartOptions& options,
                           ChartLayout& layout) {
  const int w = layout.width;
  std::vector<int> labelX;
  for (int n = std::min(12, (layout.plot.x1 - layout.plot.x0) / 20 + 1); n >= 2; --n) {
    layout.x = makeAxis(xs, options.xScale, n, false);
    layout.xTicks.clear();
    labelX.clear();
    bool fits = true;
    int lastRight = -TEXT_CELL_WIDTH;
    for (const Tick& t : layout.x.ticks) {
      const int element = layout.xPixel(t.value), width = textWidth(t.label);
      const int left = std::clamp(element - width / 2, MARGIN, w - MARGIN - width);
      if (left < lastRight + TEXT_CELL_WIDTH) fits = false;
      lastRight = left + width;
      layout.xTicks.push_back(element);
      labelX.push_back(left);
    }
    if (fits) break;
  }
  return labelX;
}

// The y axis's tick labels, right-aligned to the left of the frame.
void placeYTickLabels(ChartLayout& layout) {
  for (std::size_t k = 0; k < layout.y.ticks.size(); ++k) {
    const std::string& label = layout.y.ticks[k].label;
    layout.texts.push_back(TextItem{label, layout.frame.x0 - TICK - LABEL_GAP - textWidth(label),
                                    layout.yTicks[k] - TEXT_CELL_HEIGHT / 2, 1});
  }
}

// The x axis's tick labels at `labelX` on line `tickLabelY`, and its label (when there is one)
// centred under the plot on line `xLabelY`, kept inside the window.
void placeXLabels(const std::vector<int>& labelX, int tickLabelY, const std::string& xLabel,
                  int xLabelY, ChartLayout& layout) {
  const int w = layout.width;
  for (std::size_t k = 0; k < layout.x.ticks.size(); ++k) {
    layout.texts.push_back(TextItem{layout.x.ticks[k].label, labelX[k], tickLabelY, 1});
  }
  if (!xLabel.empty()) {
    const int centre = (layout.plot.x0 + layout.plot.x1) / 2;
    const int left =
        std::clamp(centre - textWidth(xLabel) / 2, MARGIN, w - MARGIN - textWidth(xLabel));
    layout.texts.push_back(TextItem{xLabel, left, xLabelY, 1});
  }
}

}  // namespace

bool layoutChart(const ChartOptions& options, const std::vector<Series>& series,
                 ChartLayout& layout, std::string& error) {
  const int w = options.width, h = options.height;
  if (w < MIN_CHART_SIZE || h < MIN_CHART_SIZE || w > MAX_CHART_SIZE || h > MAX_CHART_SIZE) {
    error =
        "the chart must be 128 to 512 pixels each way (the device's memory is 512 x 512), not " +
        std::to_string(w) + "x" + std::to_string(h);
    return false;
  }
  if (series.empty()) {
    error = "there is nothing to plot";
    return false;
  }
  if (int(series.size()) > MAX_SERIES) {
    error = std::to_string(series.size()) + " series, but at most " + std::to_string(MAX_SERIES) +
            " can be told apart; choose them with --series";
    return false;
  }
  if (options.xScale == AxisScale::Log && !checkPositive(series, true, error)) return false;
  if (options.yScale == AxisScale::Log && !checkPositive(series, false, error)) return false;

  layout = ChartLayout{};
  layout.width = w;
  layout.height = h;
  const int usable = w - 2 * MARGIN;

  layout.frame.y1 = placeTitles(options, usable, layout);

  const int legendRows = placeLegend(series, usable, layout);
  int bottom = MARGIN + legendRows * ROW + 3;
  std::string xLabel = fitted(deviceText(options.xLabel), usable, "the x axis label", layout.notes);
  const int xLabelY = bottom;
  if (!xLabel.empty()) bottom += TEXT_CELL_HEIGHT + 4;
  const int tickLabelY = bottom;
  layout.frame.y0 = bottom + TEXT_CELL_HEIGHT + LABEL_GAP + TICK;
  layout.plot.y0 = layout.frame.y0 + PAD;
  layout.plot.y1 = layout.frame.y1 - PAD;
  if (layout.plot.y1 - layout.plot.y0 < MIN_PLOT) {
    error = "a " + std::to_string(w) + "x" + std::to_string(h) +
            " chart leaves no room to plot beside its text (a larger --size, or less text)";
    return false;
  }

  fitYTicks(valuesOf(series, false), options, layout);
  int labelWidth = 0;
  for (const Tick& t : layout.y.ticks) labelWidth = std::max(labelWidth, textWidth(t.label));
  layout.frame.x0 = MARGIN + labelWidth + LABEL_GAP + TICK;
  layout.frame.x1 = w - 1 - MARGIN - 8;
  layout.plot.x0 = layout.frame.x0 + PAD;
  layout.plot.x1 = layout.frame.x1 - PAD;
  if (layout.plot.x1 - layout.plot.x0 < MIN_PLOT) {
    error = "a " + std::to_string(w) + "x" + std::to_string(h) +
            " chart leaves no room to plot beside its text (a larger --size, or less text)";
    return false;
  }
  placeYTickLabels(layout);

  const std::vector<int> labelX = fitXTicks(valuesOf(series, true), options, layout);
  placeXLabels(labelX, tickLabelY, xLabel, xLabelY, layout);
  return true;
}

}  // namespace perfplot
