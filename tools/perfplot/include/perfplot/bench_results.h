#pragma once
// The runs in Google Benchmark's JSON output (`--benchmark_format=json`, or `--benchmark_out=FILE
// --benchmark_out_format=json`): the "benchmarks" array, one entry per repetition ("run_type":
// "iteration") and one per statistic over the repetitions ("run_type": "aggregate", with
// "aggregate_name" "mean", "median", "stddev", "cv"). Every numeric member of an entry is kept:
// real_time and cpu_time in the entry's time_unit, iterations, and the user counters.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "perfplot/json.h"

namespace perfplot {

struct BenchmarkRun {
  std::string name;           // "pointSources/1024/2/real_time_median"
  std::string runName;        // "pointSources/1024/2/real_time": "run_name", else the name
                              // without the "_<aggregate_name>" of an aggregate
  bool aggregate = false;     // "run_type": "aggregate"
  std::string aggregateName;  // "median", "mean", ... (aggregates only)
  std::string timeUnit;       // "ns", "us", "ms" or "s"; empty when absent
  bool failed = false;        // "error_occurred" or "skipped" is true
  std::string failure;        // its "error_message" or "skip_message"
  std::vector<std::pair<std::string, double>> numbers;  // every numeric member, in order
  int line = 0;                                         // where the entry starts in the file
  int column = 0;

  std::optional<double> number(std::string_view key) const;
};

// The entries of the document's "benchmarks" array. Fails (with the place) when the document is
// not an object with such an array, an entry is not an object or has no string "name", or a
// member that names something (run_name, run_type, aggregate_name, time_unit) has the wrong type
// or an unknown value.
bool readBenchmarks(const JsonValue& document, std::vector<BenchmarkRun>& runs, SourceError& error);

// Seconds per unit of a Google Benchmark time unit, or nothing for an unknown unit.
std::optional<double> secondsPerUnit(std::string_view unit);

}  // namespace perfplot
