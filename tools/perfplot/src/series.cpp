// Series from benchmark runs (see series.h).
#include "perfplot/series.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <map>
#include <regex>
#include <system_error>
#include <unordered_map>
#include <utility>

namespace perfplot {

bool parseSeriesSpec(std::string_view text, SeriesSpec& spec, std::string& error) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0 || eq + 1 == text.size()) {
    error = "--series takes LABEL=REGEX, not '" + std::string(text) + "'";
    return false;
  }
  spec.label = std::string(text.substr(0, eq));
  spec.pattern = std::string(text.substr(eq + 1));
  return true;
}

namespace {

std::optional<double> wholeNumber(std::string_view s) {
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  const std::from_chars_result r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  // from_chars also takes "inf" and "nan"; an argument is written with digits.
  if (s.find_first_of("0123456789") == std::string_view::npos) return std::nullopt;
  return v;
}

bool isSetting(std::string_view key) {
  return key == "iterations" || key == "repeats" || key == "threads" || key == "min_time" ||
         key == "min_warmup_time";
}

std::string regexEscape(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (std::string_view("\\^$.|?*+()[]{}").find(c) != std::string_view::npos) out += '\\';
    out += c;
  }
  return out;
}

std::string familyOf(const std::string& runName) { return runName.substr(0, runName.find('/')); }

bool isTimeField(std::string_view field) { return field == "real_time" || field == "cpu_time"; }

// One run over its entries: its median aggregate, or else its repetitions.
struct RunGroup {
  std::string name;
  const BenchmarkRun* median = nullptr;
  std::vector<const BenchmarkRun*> repetitions;
  const BenchmarkRun* failed = nullptr;
  const BenchmarkRun* first = nullptr;
};

std::vector<RunGroup> groupRuns(const std::vector<BenchmarkRun>& runs) {
  std::vector<RunGroup> groups;
  std::unordered_map<std::string, std::size_t> index;
  for (const BenchmarkRun& run : runs) {
    auto [it, added] = index.emplace(run.runName, groups.size());
    if (added) groups.push_back(RunGroup{run.runName, nullptr, {}, nullptr, &run});
    RunGroup& g = groups[it->second];
    if (run.failed) {
      if (!g.failed) g.failed = &run;
    } else if (run.aggregate) {
      if (run.aggregateName == "median" && !g.median) g.median = &run;
    } else {
      g.repetitions.push_back(&run);
    }
  }
  return groups;
}

bool failAt(const BenchmarkRun& run, std::string message, SourceError& error) {
  error = SourceError{run.line, run.column, std::move(message)};
  return false;
}

class Extractor {
 public:
  Extractor(const SeriesRequest& request, SeriesSet& out) : m_request(request), m_out(out) {}

  // The run's y, converted to the plot's time unit; nothing (and no error) when the run has
  // nothing to plot, which is noted once.
  bool value(const RunGroup& g, std::optional<double>& y, SourceError& error) {
    y.reset();
    std::vector<const BenchmarkRun*> from;
    if (g.median) {
      from.push_back(g.median);
    } else {
      from = g.repetitions;
    }
    if (from.empty()) {
      if (g.failed) {
        note("'" + g.name + "' failed" +
             (g.failed->failure.empty() ? "" : ": " + g.failed->failure) + "; left out");
      } else {
        note("'" + g.name + "' has neither a median aggregate nor repetitions; left out");
      }
      return true;
    }
    std::vector<double> values;
    for (const BenchmarkRun* run : from) {
      const std::optional<double> v = run->number(m_request.field);
      if (!v)
        return failAt(*run, "'" + run->name + "' has no numeric \"" + m_request.field + "\"",
                      error);
      if (!std::isfinite(*v)) {
        return failAt(
            *run,
            "'" + run->name + "' has a \"" + m_request.field + "\" that is not a finite number",
            error);
      }
      double scaled = *v;
      if (isTimeField(m_request.field)) {
        if (m_out.unit.empty()) m_out.unit = run->timeUnit.empty() ? "ns" : run->timeUnit;
        const double perUnit = *secondsPerUnit(run->timeUnit.empty() ? "ns" : run->timeUnit);
        scaled = *v * (perUnit / *secondsPerUnit(m_out.unit));
      }
      values.push_back(scaled);
    }
    y = median(values);
    return true;
  }

  void note(std::string text) {
    if (std::find(m_out.notes.begin(), m_out.notes.end(), text) == m_out.notes.end())
      m_out.notes.push_back(text);
  }

 private:
  const SeriesRequest& m_request;
  SeriesSet& m_out;
};

}  // namespace

std::optional<double> nameArgument(std::string_view runName, int n) {
  std::size_t start = runName.find('/');
  int seen = 0;
  while (start != std::string_view::npos) {
    const std::size_t end = runName.find('/', start + 1);
    std::string_view part =
        runName.substr(start + 1, end == std::string_view::npos ? end : end - start - 1);
    const std::size_t colon = part.find(':');
    std::optional<double> v;
    if (colon == std::string_view::npos) {
      v = wholeNumber(part);
    } else if (!isSetting(part.substr(0, colon))) {
      v = wholeNumber(part.substr(colon + 1));
    }
    if (v && ++seen == n) return v;
    start = end;
  }
  return std::nullopt;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size(), mid = n / 2;
  return n % 2 == 1 ? values[mid] : (values[mid - 1] + values[mid]) / 2.0;
}

namespace {

// One series for each benchmark family no spec names yet, in the order the runs have them.
void addFamilies(const std::vector<RunGroup>& groups, std::vector<SeriesSpec>& specs) {
  for (const RunGroup& g : groups) {
    const std::string family = familyOf(g.name);
    const bool known = std::any_of(specs.begin(), specs.end(),
                                   [&](const SeriesSpec& s) { return s.label == family; });
    if (!known) specs.push_back(SeriesSpec{family, "^" + regexEscape(family) + "(/|$)"});
  }
}

// The series' points sorted by x, which must differ (stable, so equal x keep the runs' order in
// the message). False (with `error`) when two have the same x.
bool sortByX(Series& series, bool byFamily, SourceError& error) {
  std::stable_sort(series.points.begin(), series.points.end(),
                   [](const SeriesPoint& a, const SeriesPoint& b) { return a.x < b.x; });
  for (std::size_t i = 1; i < series.points.size(); ++i) {
    if (series.points[i].x == series.points[i - 1].x) {
      error = SourceError{
          0, 0,
          "series '" + series.label + "': '" + series.points[i - 1].run + "' and '" +
              series.points[i].run + "' have the same x; " +
              (byFamily ? "choose the runs with --series LABEL=REGEX" : "narrow its pattern")};
      return false;
    }
  }
  return true;
}

}  // namespace

bool extractSeries(const std::vector<BenchmarkRun>& runs, const SeriesRequest& request,
                   SeriesSet& out, SourceError& error) {
  out = SeriesSet{};
  const std::vector<RunGroup> groups = groupRuns(runs);
  const bool byFamily = request.specs.empty();
  std::vector<SeriesSpec> specs = request.specs;
  if (byFamily) addFamilies(groups, specs);
  Extractor extractor(request, out);
  for (const SeriesSpec& spec : specs) {
    const std::string quoted = "--series '" + spec.label + "=" + spec.pattern + "'";
    Series series{spec.label, {}};
    try {
      const std::regex pattern(spec.pattern, std::regex::ECMAScript);
      for (const RunGroup& g : groups) {
        if (!std::regex_search(g.name, pattern)) continue;
        const std::optional<double> x = nameArgument(g.name, request.xArg);
        if (!x) {
          const std::string why = "'" + g.name + "' has no numeric argument " +
                                  std::to_string(request.xArg) + " in its name (--x-arg)";
          if (!byFamily) return failAt(*g.first, why + ", and " + quoted + " matches it", error);
          extractor.note(why + "; left out");
          continue;
        }
        std::optional<double> y;
        if (!extractor.value(g, y, error)) return false;
        if (y) series.points.push_back(SeriesPoint{*x, *y, g.name});
      }
    } catch (const std::regex_error& e) {
      error = SourceError{0, 0, quoted + ": not a usable regular expression (" + e.what() + ")"};
      return false;
    }
    if (!sortByX(series, byFamily, error)) return false;
    if (series.points.empty()) {
      if (!byFamily) {
        error = SourceError{0, 0, quoted + " matches no benchmark run with a value to plot"};
        return false;
      }
      continue;
    }
    if (request.maxSeries > 0 && int(out.series.size()) == request.maxSeries) {
      error = SourceError{0, 0,
                          "more than " + std::to_string(request.maxSeries) +
                              " series (one per benchmark family), but at most " +
                              std::to_string(request.maxSeries) +
                              " can be told apart; choose them with --series"};
      return false;
    }
    out.series.push_back(std::move(series));
  }
  if (out.series.empty()) {
    error = SourceError{
        0, 0,
        "no benchmark run with a numeric argument " + std::to_string(request.xArg) + " to plot"};
    return false;
  }
  return true;
}

}  // namespace perfplot
