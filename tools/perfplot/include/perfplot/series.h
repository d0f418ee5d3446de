#pragma once
// The plotted series, taken from benchmark runs: each series is the runs whose name a pattern
// matches, x from a numeric argument in the name, y one numeric field.
//
// A run is one benchmark instance over its repetitions ("pointSources/1024/2/real_time"). Its y
// is the field of its median aggregate when the file has one, else the median of the field over
// its repetitions (the iteration entries); failed or skipped runs are left out with a note.
// real_time and cpu_time are converted to one time unit, that of the first run plotted.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "perfplot/bench_results.h"
#include "perfplot/json.h"

namespace perfplot {

struct SeriesSpec {
  std::string label;    // shown in the legend
  std::string pattern;  // an ECMAScript regular expression searched for in the run name
};

// "LABEL=REGEX" (split at the first '='; both parts non-empty).
bool parseSeriesSpec(std::string_view text, SeriesSpec& spec, std::string& error);

// The n-th numeric argument (from 1) of a run name: the components after the first '/' that are
// numbers ("1024") or named numbers ("n:1024"), not counting Google Benchmark's own settings
// (iterations:, repeats:, threads:, min_time:, min_warmup_time:) or real_time and the like.
// "imageSize/8192/iterations:1/real_time" has one, 8192.
std::optional<double> nameArgument(std::string_view runName, int n);

// The median of a non-empty list: the middle value, or the mean of the two middle values.
double median(std::vector<double> values);

struct SeriesPoint {
  double x = 0.0;
  double y = 0.0;
  std::string run;  // the run name the point comes from
};

struct Series {
  std::string label;
  std::vector<SeriesPoint> points;  // in increasing x, no two with the same x
};

struct SeriesRequest {
  // No specs: one series per benchmark family (the name before the first '/'), in file order;
  // runs without the x argument are then left out with a note rather than being an error.
  std::vector<SeriesSpec> specs;
  int xArg = 1;                     // which numeric argument is x
  std::string field = "real_time";  // real_time, cpu_time or any numeric member (a counter)
  // More series than this (0: any number) is an error as soon as the one too many is found, so
  // that a file of thousands of families is refused without matching them all.
  int maxSeries = 0;
};

struct SeriesSet {
  std::vector<Series> series;
  std::string unit;                // the time unit of real_time or cpu_time; empty otherwise
  std::vector<std::string> notes;  // what was left out, and why
};

// Fails with the place of the run concerned (or none) when a pattern is not a regular expression
// or matches no run, a matched run has no x argument or no such field or a non-finite value,
// or two runs of one series have the same x.
bool extractSeries(const std::vector<BenchmarkRun>& runs, const SeriesRequest& request,
                   SeriesSet& out, SourceError& error);

}  // namespace perfplot
