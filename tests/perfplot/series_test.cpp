// Benchmark runs from Google Benchmark's JSON, and the series taken from them.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "perfplot/bench_results.h"
#include "perfplot/json.h"
#include "perfplot/series.h"

namespace {

using perfplot::BenchmarkRun;
using perfplot::SeriesRequest;
using perfplot::SeriesSet;
using perfplot::SeriesSpec;
using perfplot::SourceError;

// A document whose k-th entry (from 0) is on line k + 2, starting in column 1.
std::string document(const std::vector<std::string>& entries) {
  std::string text = "{\"benchmarks\": [\n";
  for (std::size_t k = 0; k < entries.size(); ++k)
    text += entries[k] + (k + 1 < entries.size() ? ",\n" : "\n");
  return text + "]}\n";
}

std::string iteration(const std::string& name, double realTime, const std::string& unit = "ms",
                      const std::string& extra = "") {
  return R"({"name": ")" + name + R"(", "run_name": ")" + name +
         R"(", "run_type": "iteration", "real_time": )" + std::to_string(realTime) +
         R"(, "cpu_time": 1.0, "time_unit": ")" + unit + "\"" + extra + "}";
}

std::string aggregate(const std::string& run, const std::string& stat, double realTime) {
  return R"({"name": ")" + run + "_" + stat + R"(", "run_name": ")" + run +
         R"(", "run_type": "aggregate", "aggregate_name": ")" + stat + R"(", "real_time": )" +
         std::to_string(realTime) + R"(, "cpu_time": 1.0, "time_unit": "ms"})";
}

std::vector<BenchmarkRun> runsOf(const std::string& text) {
  SourceError error;
  const std::optional<perfplot::JsonValue> doc = perfplot::parseJson(text, error);
  EXPECT_TRUE(doc.has_value()) << error.message;
  std::vector<BenchmarkRun> runs;
  if (doc) {
    EXPECT_TRUE(perfplot::readBenchmarks(*doc, runs, error)) << error.message;
  }
  return runs;
}

SeriesRequest request(std::vector<SeriesSpec> specs, std::string field = "real_time",
                      int xArg = 1) {
  SeriesRequest r;
  r.specs = std::move(specs);
  r.field = std::move(field);
  r.xArg = xArg;
  return r;
}

TEST(NameArgument, NumericComponentsAfterTheFamily) {
  EXPECT_EQ(perfplot::nameArgument("pointSources/1024/2/real_time", 1), 1024.0);
  EXPECT_EQ(perfplot::nameArgument("pointSources/1024/2/real_time", 2), 2.0);
  EXPECT_EQ(perfplot::nameArgument("pointSources/1024/2/real_time", 3), std::nullopt);
  EXPECT_EQ(perfplot::nameArgument("imageSize/8192/iterations:1/real_time", 1), 8192.0);
  EXPECT_EQ(perfplot::nameArgument("imageSize/8192/iterations:1/real_time", 2), std::nullopt);
  EXPECT_EQ(perfplot::nameArgument("f/n:64/m:3/threads:2/min_time:0.500", 2), 3.0);
  EXPECT_EQ(perfplot::nameArgument("f/n:64/m:3/threads:2/min_time:0.500", 3), std::nullopt);
  EXPECT_EQ(perfplot::nameArgument("f/1.5/real_time", 1), 1.5);
  EXPECT_EQ(perfplot::nameArgument("f/-4", 1), -4.0);
  EXPECT_EQ(perfplot::nameArgument("f/inf/nan", 1), std::nullopt);
  EXPECT_EQ(perfplot::nameArgument("1024", 1), std::nullopt);  // the family is not an argument
  EXPECT_EQ(perfplot::nameArgument("casters/100/real_time", 1), 100.0);
}

TEST(Median, MiddleOrMeanOfTheTwoMiddle) {
  EXPECT_EQ(perfplot::median({3, 1, 2}), 2.0);
  EXPECT_EQ(perfplot::median({4, 1, 3, 2}), 2.5);
  EXPECT_EQ(perfplot::median({7}), 7.0);
}

TEST(SeriesSpecs, LabelEqualsPattern) {
  SeriesSpec spec;
  std::string error;
  ASSERT_TRUE(perfplot::parseSeriesSpec("two threads=^p/[0-9]+/2/=x", spec, error));
  EXPECT_EQ(spec.label, "two threads");
  EXPECT_EQ(spec.pattern, "^p/[0-9]+/2/=x");
  for (const char* bad : {"=x", "x=", "x", ""}) {
    EXPECT_FALSE(perfplot::parseSeriesSpec(bad, spec, error)) << bad;
    EXPECT_EQ(error, std::string("--series takes LABEL=REGEX, not '") + bad + "'");
  }
}

TEST(ReadBenchmarks, KeepsNamesAggregatesUnitsAndEveryNumber) {
  const std::vector<BenchmarkRun> runs = runsOf(document(
      {iteration("a/1/real_time", 2.0, "us",
                 R"(, "box_kib": 16.5, "label": "x", "error_occurred": false)"),
       R"({"name": "a/1/real_time_median", "run_type": "aggregate", "aggregate_name": "median", "real_time": 3})",
       R"({"name": "b/2", "error_occurred": true, "error_message": "no scene"})"}));
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].name, "a/1/real_time");
  EXPECT_FALSE(runs[0].aggregate);
  EXPECT_EQ(runs[0].timeUnit, "us");
  EXPECT_EQ(runs[0].number("real_time"), 2.0);
  EXPECT_EQ(runs[0].number("box_kib"), 16.5);
  EXPECT_EQ(runs[0].number("label"), std::nullopt);
  EXPECT_FALSE(runs[0].failed);
  EXPECT_EQ(runs[0].line, 2);
  EXPECT_EQ(runs[0].column, 1);
  // Without run_name, an aggregate's run is its name less "_<aggregate_name>".
  EXPECT_TRUE(runs[1].aggregate);
  EXPECT_EQ(runs[1].runName, "a/1/real_time");
  EXPECT_EQ(runs[1].aggregateName, "median");
  EXPECT_TRUE(runs[2].failed);
  EXPECT_EQ(runs[2].failure, "no scene");
  EXPECT_EQ(runs[2].line, 4);
}

struct BadDocument {
  std::string text;
  int line;
  int column;
  std::string message;
};

TEST(ReadBenchmarks, RefusesWhatIsNotBenchmarkOutputWithThePlace) {
  const std::vector<BadDocument> cases = {
      {"[1, 2]", 1, 1,
       "expected an object with a \"benchmarks\" array (Google Benchmark's JSON output)"},
      {"{\"context\": {}}", 1, 1, "expected an object with a \"benchmarks\" array"},
      {"{\"benchmarks\": {}}", 1, 16, "\"benchmarks\" must be an array"},
      {document({"3"}), 2, 1, "each entry of \"benchmarks\" must be an object"},
      {document({"{\"real_time\": 1}"}), 2, 1, "the benchmark entry has no \"name\""},
      {document({"{\"name\": 7}"}), 2, 10, "\"name\" must be a string"},
      {document({"{\"name\": \"a\", \"time_unit\": \"xs\"}"}), 2, 28,
       "\"time_unit\" must be ns, us, ms or s, not \"xs\""},
      {document({"{\"name\": \"a\", \"run_type\": \"other\"}"}), 2, 27,
       "\"run_type\" must be \"iteration\" or \"aggregate\""},
      {document({"{\"name\": \"a\", \"run_name\": 1}"}), 2, 27, "\"run_name\" must be a string"},
  };
  for (const BadDocument& c : cases) {
    SourceError error;
    const std::optional<perfplot::JsonValue> doc = perfplot::parseJson(c.text, error);
    ASSERT_TRUE(doc.has_value()) << c.text;
    std::vector<BenchmarkRun> runs;
    EXPECT_FALSE(perfplot::readBenchmarks(*doc, runs, error)) << c.text;
    EXPECT_EQ(error.line, c.line) << c.text;
    EXPECT_EQ(error.column, c.column) << c.text;
    EXPECT_NE(error.message.find(c.message), std::string::npos) << error.message;
  }
}

TEST(ExtractSeries, MedianAggregateWhenPresentElseMedianOfRepetitions) {
  // Run a/1: repetitions 1, 2, 9 and a median aggregate of 2.5 (the file's, preferred). Run a/2:
  // repetitions 4, 8, 5, 6 and only a mean aggregate, so the median of the repetitions, 5.5.
  const std::vector<BenchmarkRun> runs =
      runsOf(document({iteration("a/1", 1), iteration("a/1", 2), iteration("a/1", 9),
                       aggregate("a/1", "mean", 4), aggregate("a/1", "median", 2.5),
                       aggregate("a/1", "stddev", 4.4), iteration("a/2", 4), iteration("a/2", 8),
                       iteration("a/2", 5), iteration("a/2", 6), aggregate("a/2", "mean", 5.75)}));
  SeriesSet set;
  SourceError error;
  ASSERT_TRUE(perfplot::extractSeries(runs, request({{"A", "^a/"}}), set, error)) << error.message;
  ASSERT_EQ(set.series.size(), 1u);
  EXPECT_EQ(set.series[0].label, "A");
  ASSERT_EQ(set.series[0].points.size(), 2u);
  EXPECT_EQ(set.series[0].points[0].x, 1.0);
  EXPECT_EQ(set.series[0].points[0].y, 2.5);
  EXPECT_EQ(set.series[0].points[1].x, 2.0);
  EXPECT_EQ(set.series[0].points[1].y, 5.5);
  EXPECT_EQ(set.unit, "ms");
}

TEST(ExtractSeries, PointsSortedByXAndTimesInTheFirstRunsUnit) {
  const std::vector<BenchmarkRun> runs =
      runsOf(document({iteration("p/64/1", 1500, "us"), iteration("p/4/1", 2, "ms"),
                       iteration("p/16/1", 0.5, "s")}));
  SeriesSet set;
  SourceError error;
  ASSERT_TRUE(perfplot::extractSeries(runs, request({{"P", "^p/[0-9]+/1$"}}), set, error))
      << error.message;
  EXPECT_EQ(set.unit, "us");
  const auto& pts = set.series[0].points;
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_EQ(pts[0].x, 4.0);
  EXPECT_DOUBLE_EQ(pts[0].y, 2000.0);
  EXPECT_EQ(pts[1].x, 16.0);
  EXPECT_DOUBLE_EQ(pts[1].y, 500000.0);
  EXPECT_EQ(pts[2].x, 64.0);
  EXPECT_DOUBLE_EQ(pts[2].y, 1500.0);
  EXPECT_EQ(pts[2].run, "p/64/1");
}

TEST(ExtractSeries, SecondArgumentAndCountersAsTheyAre) {
  const std::vector<BenchmarkRun> runs =
      runsOf(document({iteration("p/1024/1", 9, "ms", R"(, "box_kib": 40)"),
                       iteration("p/1024/2", 5, "ms", R"(, "box_kib": 80)")}));
  SeriesSet set;
  SourceError error;
  ASSERT_TRUE(
      perfplot::extractSeries(runs, request({{"n=1024", "^p/1024/"}}, "box_kib", 2), set, error));
  EXPECT_EQ(set.unit, "");
  ASSERT_EQ(set.series[0].points.size(), 2u);
  EXPECT_EQ(set.series[0].points[0].x, 1.0);
  EXPECT_EQ(set.series[0].points[0].y, 40.0);
  EXPECT_EQ(set.series[0].points[1].y, 80.0);
}

TEST(ExtractSeries, OneSeriesPerFamilyByDefaultLeavingOutWhatCannotBePlotted) {
  const std::vector<BenchmarkRun> runs = runsOf(document(
      {iteration("boxSize/16/real_time", 3), iteration("whole/real_time", 7),
       iteration("boxSize/32/real_time", 2),
       R"({"name": "casters/100/real_time", "run_type": "iteration", "error_occurred": true, "error_message": "no scene"})",
       iteration("casters/1/real_time", 1), iteration("casters/10/real_time", 4)}));
  SeriesSet set;
  SourceError error;
  ASSERT_TRUE(perfplot::extractSeries(runs, request({}), set, error)) << error.message;
  ASSERT_EQ(set.series.size(), 2u);
  EXPECT_EQ(set.series[0].label, "boxSize");
  EXPECT_EQ(set.series[0].points.size(), 2u);
  EXPECT_EQ(set.series[1].label, "casters");
  EXPECT_EQ(set.series[1].points.size(), 2u);
  EXPECT_EQ(set.notes,
            (std::vector<std::string>{
                "'whole/real_time' has no numeric argument 1 in its name (--x-arg); left out",
                "'casters/100/real_time' failed: no scene; left out"}));
}

struct BadRequest {
  SeriesRequest request;
  int line;
  std::string message;
};

TEST(ExtractSeries, ErrorsNameTheRunAndItsPlace) {
  const std::vector<BenchmarkRun> runs = runsOf(document(
      {iteration("a/1", 1), iteration("a/2", 2), iteration("b/x", 3), iteration("c/1/1", 1),
       iteration("c/1/2", 2), R"({"name": "d/1", "real_time": NaN})"}));
  const std::vector<BadRequest> cases = {
      {request({{"none", "^zzz"}}), 0,
       "--series 'none=^zzz' matches no benchmark run with a value to plot"},
      {request({{"bad", "("}}), 0, "--series 'bad=(': not a usable regular expression"},
      {request({{"A", "^a/"}}, "box_kib"), 2, "'a/1' has no numeric \"box_kib\""},
      {request({{"B", "^b/"}}), 4,
       "'b/x' has no numeric argument 1 in its name (--x-arg), and --series 'B=^b/' matches it"},
      {request({{"C", "^c/"}}), 0, "series 'C': 'c/1/1' and 'c/1/2' have the same x"},
      {request({{"D", "^d/"}}), 7, "'d/1' has a \"real_time\" that is not a finite number"},
  };
  for (const BadRequest& c : cases) {
    SeriesSet set;
    SourceError error;
    EXPECT_FALSE(perfplot::extractSeries(runs, c.request, set, error)) << c.message;
    EXPECT_EQ(error.line, c.line) << error.message;
    EXPECT_NE(error.message.find(c.message), std::string::npos) << error.message;
  }
}

}  // namespace
