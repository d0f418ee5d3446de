// libFuzzer target: perfplot's JSON reader and what follows it. Any bytes either parse, or give
// one error whose line and column lie inside the text and that says what was expected. A
// document that parses goes on through the benchmark runs, the default series, the layout and
// the chart's words on the device, which must report no event.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include <grinnell/device/device.h>

#include "perfplot/bench_results.h"
#include "perfplot/chart_layout.h"
#include "perfplot/chart_words.h"
#include "perfplot/json.h"
#include "perfplot/series.h"

namespace {

void require(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  int lines = 1;
  for (char c : text) lines += c == '\n';
  perfplot::SourceError error;
  const std::optional<perfplot::JsonValue> doc = perfplot::parseJson(text, error);
  if (!doc) {
    require(error.line >= 1 && error.line <= lines && error.column >= 1 && !error.message.empty());
    require(perfplot::formatError("f.json", error)
                .rfind("f.json:" + std::to_string(error.line) + ":", 0) == 0);
    return 0;
  }
  std::vector<perfplot::BenchmarkRun> runs;
  if (!perfplot::readBenchmarks(*doc, runs, error)) {
    require(error.line >= 1 && error.line <= lines && !error.message.empty());
    return 0;
  }
  perfplot::SeriesSet set;
  if (!perfplot::extractSeries(runs, perfplot::SeriesRequest{}, set, error)) {
    require(!error.message.empty());
    return 0;
  }
  for (const perfplot::Series& s : set.series) {
    require(!s.points.empty());
    for (std::size_t i = 1; i < s.points.size(); ++i) require(s.points[i - 1].x < s.points[i].x);
  }
  for (perfplot::AxisScale scale : {perfplot::AxisScale::Linear, perfplot::AxisScale::Log}) {
    perfplot::ChartOptions options;
    options.title = "fuzz";
    options.xScale = scale;
    options.yScale = scale;
    perfplot::ChartLayout layout;
    std::string why;
    if (!perfplot::layoutChart(options, set.series, layout, why)) {
      require(!why.empty());
      continue;
    }
    grinnell::device::Device device;
    device.execute(perfplot::chartWords(layout, set.series));
    require(device.counters().totalEvents() == 0);
  }
  return 0;
}
