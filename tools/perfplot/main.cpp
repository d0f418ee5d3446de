// perfplot: line charts of Google Benchmark results, drawn on the emulated Grinnell GMR-27.
//
//   perfplot RESULTS.json -o FILE [--title TEXT] [--series LABEL=REGEX]... [--x-arg N]
//            [--y FIELD] [--log-x] [--log-y] [--xlabel TEXT] [--ylabel TEXT] [--size WxH]
//            [--trace FILE]
//
// The chart is GMR-27 command words (perfplot/chart_words.h) executed by a grinnell::device
// Device in its default configuration; the file is the device's video output, the W x H window
// at its lower left, written through imageio.
//
// Exit codes: 0 success; 1 a file could not be read or written; 2 bad input (usage, JSON errors
// as file:line:col: error:, runs or series that cannot be plotted).
#include <algorithm>
#include <cstddef>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>  // CLI11's one documented header; iwyu names its parts
#include <cli/exit_codes.h>
#include <cmdline/usage_error.h>
#include <cli/numbers.h>
#include <fileio/commit_group.h>
#include <fileio/input_file.h>
#include <fileio/same_file.h>
#include <fileio/standard_output.h>
#include <tempus_version/version.h>
#include <grinnell/device/device.h>
#include <grinnell/trace/trace_writer.h>
#include <imageio/image_io.h>

#include "perfplot/bench_results.h"
#include "perfplot/chart_layout.h"
#include "perfplot/chart_palette.h"
#include "perfplot/chart_words.h"
#include "perfplot/json.h"
#include "perfplot/series.h"

namespace {

using cli::EXIT_BAD_INPUT;
using cli::EXIT_OK;
constexpr int EXIT_RUNTIME = cli::EXIT_ENVIRONMENT;

struct Args {
  std::string input;
  std::string output;
  std::string title;
  std::vector<std::string> series;
  int xArg = 1;
  std::string y = "real_time";
  bool logX = false;
  bool logY = false;
  std::string xLabel;
  std::string yLabel;
  std::string size = "512x384";
  std::string trace;
};

int fail(int code, const std::string& message) {
  std::cerr << "perfplot: error: " << message << "\n";
  return code;
}

// The most perfplot reads of one results file: Google Benchmark's output is far smaller.
constexpr std::size_t MAX_RESULTS_BYTES = 64u * 1024u * 1024u;

bool parseSize(const std::string& text, int& width, int& height) {
  const std::size_t x = text.find('x');
  if (x == std::string::npos || x == 0 || x + 1 == text.size() || x > 3 || text.size() - x - 1 > 3)
    return false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (i != x && (text[i] < '0' || text[i] > '9')) return false;
  }
  width = std::stoi(text.substr(0, x));
  height = std::stoi(text.substr(x + 1));
  return true;
}

// True, with the error printed, when -o or --trace is the results file itself, or each other.
bool refuseSameFile(const Args& args) {
  std::vector<fileio::NamedFile> outputs{{args.output, "-o"}};
  if (!args.trace.empty()) outputs.push_back({args.trace, "--trace"});
  std::vector<fileio::NamedFile> inputs;
  if (args.input != "-") inputs.push_back({args.input, "the results"});
  const std::optional<std::string> same = fileio::findSameFile(outputs, inputs);
  if (same) fail(EXIT_BAD_INPUT, *same + "; nothing was written");
  return same.has_value();
}

// The chart's image and, with --trace, its words, committed together (fileio): both or neither.
int writeChart(const Args& args, const grinnell::device::Device& device, int width, int height,
               const std::vector<grinnell::protocol::Word>& words) {
  std::string error;
  fileio::CommitGroup group;
  std::unique_ptr<fileio::OutputFile> traceFile;
  if (!args.trace.empty()) {
    traceFile = fileio::OutputFile::create(args.trace, error);
    if (!traceFile) return fail(EXIT_RUNTIME, error);
    grinnell::trace::TraceHeader header;
    header.width = width;
    header.height = height;
    grinnell::trace::TraceWriter writer(*traceFile, header);
    writer.write(words);
    if (!writer.finish(error)) return fail(EXIT_RUNTIME, error);
    group.add(*traceFile);
  }
  const grinnell::device::VideoFrame frame = device.video();
  imageio::Image image;
  image.width = width;
  image.height = height;
  image.channels = 3;
  image.pixels = frame.window(width, height);  // image row 0 is the window's top line
  std::unique_ptr<fileio::OutputFile> imageFile = fileio::OutputFile::create(args.output, error);
  if (!imageFile || !imageio::writeImage(*imageFile, image, error))
    return fail(EXIT_RUNTIME, error);
  group.add(*imageFile);
  return group.commit(error) ? EXIT_OK : fail(EXIT_RUNTIME, error);
}

std::string defaultYLabel(const std::string& field, const std::string& unit) {
  std::string label = field;
  for (char& c : label) {
    if (c == '_') c = ' ';
  }
  return unit.empty() ? label : label + " (" + unit + ")";
}

// The series asked for by --x-arg, --y and each --series. EXIT_OK, or the exit code of the error
// it has printed.
int seriesRequest(const Args& args, perfplot::SeriesRequest& request) {
  request.xArg = args.xArg;
  request.field = args.y;
  request.maxSeries = perfplot::MAX_SERIES;
  if (int(args.series.size()) > perfplot::MAX_SERIES) {
    return fail(EXIT_BAD_INPUT, std::to_string(args.series.size()) + " --series, but at most " +
                                    std::to_string(perfplot::MAX_SERIES) + " can be told apart");
  }
  for (const std::string& text : args.series) {
    perfplot::SeriesSpec spec;
    std::string error;
    if (!perfplot::parseSeriesSpec(text, spec, error)) return fail(EXIT_BAD_INPUT, error);
    request.specs.push_back(spec);
  }
  return EXIT_OK;
}

// The chart's title, axis labels (by default the argument's number and the measure's name and
// unit), scales and size.
perfplot::ChartOptions chartOptions(const Args& args, const std::string& unit, int width,
                                    int height) {
  perfplot::ChartOptions options;
  options.title = args.title;
  options.xLabel = args.xLabel.empty() ? "argument " + std::to_string(args.xArg) : args.xLabel;
  options.yLabel = args.yLabel.empty() ? defaultYLabel(args.y, unit) : args.yLabel;
  options.xScale = args.logX ? perfplot::AxisScale::Log : perfplot::AxisScale::Linear;
  options.yScale = args.logY ? perfplot::AxisScale::Log : perfplot::AxisScale::Linear;
  options.width = width;
  options.height = height;
  return options;
}

int run(const Args& args) {
  int width = 0, height = 0;
  if (!parseSize(args.size, width, height))
    return fail(EXIT_BAD_INPUT, "--size takes WxH, like 512x384, not '" + args.size + "'");
  if (std::min(width, height) < perfplot::MIN_CHART_SIZE ||
      std::max(width, height) > perfplot::MAX_CHART_SIZE) {
    return fail(EXIT_BAD_INPUT, "--size " + args.size +
                                    ": the chart must be 128 to 512 pixels each way (the "
                                    "device's memory is 512 x 512)");
  }
  perfplot::SeriesRequest request;
  if (const int code = seriesRequest(args, request); code != EXIT_OK) return code;

  if (refuseSameFile(args)) return EXIT_BAD_INPUT;
  std::string text, error;
  fileio::InputText input = fileio::readInputFile(args.input, MAX_RESULTS_BYTES,
                                                  "the most perfplot reads of one results file");
  if (input.status != fileio::InputStatus::Ok) {
    return fail(input.status == fileio::InputStatus::BadInput ? EXIT_BAD_INPUT : EXIT_RUNTIME,
                input.error);
  }
  text = std::move(input.text);
  const std::string file = args.input == "-" ? "<stdin>" : args.input;
  perfplot::SourceError where;
  const std::optional<perfplot::JsonValue> document = perfplot::parseJson(text, where);
  std::vector<perfplot::BenchmarkRun> runs;
  perfplot::SeriesSet set;
  if (!document || !perfplot::readBenchmarks(*document, runs, where) ||
      !perfplot::extractSeries(runs, request, set, where)) {
    std::cerr << perfplot::formatError(file, where) << "\n";
    return EXIT_BAD_INPUT;
  }
  for (const std::string& note : set.notes) std::cerr << "perfplot: note: " << note << "\n";

  const perfplot::ChartOptions options = chartOptions(args, set.unit, width, height);
  perfplot::ChartLayout layout;
  if (!perfplot::layoutChart(options, set.series, layout, error))
    return fail(EXIT_BAD_INPUT, error);
  for (const std::string& note : layout.notes) std::cerr << "perfplot: note: " << note << "\n";

  const std::vector<grinnell::protocol::Word> words = perfplot::chartWords(layout, set.series);
  grinnell::device::Device device;
  std::string event;
  device.setEventHandler([&](const grinnell::device::Event& e) {
    if (event.empty()) event = e.str();
  });
  device.execute(words);
  // The words are this program's own; an event would be a fault in it, not in the input.
  if (!event.empty())
    return fail(EXIT_RUNTIME, "the device reported an event for the chart's words: " + event);

  return writeChart(args, device, width, height, words);
}

}  // namespace

int main(int argc, char** argv) {
  fileio::checkStandardOutputAtExit("perfplot: error: ");
  CLI::App app{
      "perfplot: a line chart of Google Benchmark results (--benchmark_format=json, or "
      "--benchmark_out=FILE --benchmark_out_format=json), drawn with GMR-27 command words on the "
      "emulated device and written from its video output.\n"
      "Each run's y is its median aggregate when the file has one, else the median over its "
      "repetitions; real_time and cpu_time are shown in the first plotted run's time unit. "
      "Series colours in order: red, blue, green, amber, violet, cyan, orange, pink (at most 8), "
      "with markers: filled square, hollow square, plus, cross. Text is upper case, as the "
      "device writes it."};
  app.footer(
      "Example: perfplot scaling.json -o points.png --title 'Point sources' --log-x --log-y "
      "--series 'one thread=^pointSources/[0-9]+/1/' --series 'two "
      "threads=^pointSources/[0-9]+/2/'\n" +
      cli::footerFor("perfplot"));
  app.set_version_flag("--version", tempus_version::line("perfplot"));
  Args args;
  app.add_option("RESULTS", args.input, "Google Benchmark JSON output ('-': standard input)")
      ->required();
  app.add_option("-o,--output", args.output,
                 "The image file (PNG; the format follows the extension)")
      ->required();
  app.add_option("--title", args.title, "The chart's title");
  app.add_option("--series", args.series,
                 "LABEL=REGEX: a series of the runs whose name the regular expression (ECMAScript) "
                 "finds; repeatable. Default: one series per benchmark family")
      ->allow_extra_args(false);
  app.add_option("--x-arg", args.xArg, "x is the N-th numeric argument in the run name (default 1)")
      ->transform(cli::decimal<int>())
      ->check(CLI::Range(1, 16));
  app.add_option("--y", args.y,
                 "y: real_time (default), cpu_time or any numeric field, such as a counter");
  app.add_flag("--log-x", args.logX, "Logarithmic x axis (powers of 2 or 10, or 1-2-5 steps)");
  app.add_flag("--log-y", args.logY, "Logarithmic y axis");
  app.add_option("--xlabel", args.xLabel, "The x axis label (default: argument N)");
  app.add_option("--ylabel", args.yLabel,
                 "The y axis label (default: the field and its time unit)");
  app.add_option("--size", args.size, "Chart size WxH, 128 to 512 each way (default 512x384)");
  app.add_option("--trace", args.trace,
                 "Also record the chart's words as a GMR-27 trace (gmr27 replay, disasm)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cmdline::handleParseError(app, e, "perfplot", EXIT_BAD_INPUT);
  }
  return run(args);
}
