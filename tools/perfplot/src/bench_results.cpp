// Google Benchmark's JSON entries as runs (see bench_results.h).
#include "perfplot/bench_results.h"

#include <cstddef>

namespace perfplot {

std::optional<double> BenchmarkRun::number(std::string_view key) const {
  for (const auto& [k, v] : numbers) {
    if (k == key) return v;
  }
  return std::nullopt;
}

std::optional<double> secondsPerUnit(std::string_view unit) {
  if (unit == "ns") return 1e-9;
  if (unit == "us") return 1e-6;
  if (unit == "ms") return 1e-3;
  if (unit == "s") return 1.0;
  return std::nullopt;
}

namespace {

bool failAt(const JsonValue& at, std::string message, SourceError& error) {
  error = SourceError{at.line, at.column, std::move(message)};
  return false;
}

// The string member `key` of `entry` into `out`; absent is fine, another type is an error.
bool stringMember(const JsonValue& entry, const char* key, std::string& out, SourceError& error) {
  const JsonValue* v = entry.find(key);
  if (!v) return true;
  if (!v->isString()) return failAt(*v, std::string("\"") + key + "\" must be a string", error);
  out = v->text;
  return true;
}

bool readRun(const JsonValue& entry, BenchmarkRun& run, SourceError& error) {
  if (!entry.isObject())
    return failAt(entry, "each entry of \"benchmarks\" must be an object", error);
  run.line = entry.line;
  run.column = entry.column;
  const JsonValue* name = entry.find("name");
  if (!name) return failAt(entry, "the benchmark entry has no \"name\"", error);
  if (!name->isString()) return failAt(*name, "\"name\" must be a string", error);
  run.name = name->text;

  std::string runType;
  if (!stringMember(entry, "run_type", runType, error)) return false;
  if (!runType.empty() && runType != "iteration" && runType != "aggregate") {
    return failAt(*entry.find("run_type"),
                  "\"run_type\" must be \"iteration\" or \"aggregate\", not \"" +
                      runType.substr(0, 40) + "\"",
                  error);
  }
  run.aggregate = runType == "aggregate";
  if (!stringMember(entry, "aggregate_name", run.aggregateName, error)) return false;
  if (!stringMember(entry, "time_unit", run.timeUnit, error)) return false;
  if (!run.timeUnit.empty() && !secondsPerUnit(run.timeUnit)) {
    return failAt(
        *entry.find("time_unit"),
        "\"time_unit\" must be ns, us, ms or s, not \"" + run.timeUnit.substr(0, 40) + "\"", error);
  }
  if (!stringMember(entry, "run_name", run.runName, error)) return false;
  if (run.runName.empty()) {
    // Older outputs have no run_name: an aggregate is named "<run>_<aggregate_name>".
    run.runName = run.name;
    const std::string suffix = "_" + run.aggregateName;
    if (run.aggregate && !run.aggregateName.empty() && run.name.size() > suffix.size() &&
        run.name.compare(run.name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      run.runName = run.name.substr(0, run.name.size() - suffix.size());
    }
  }
  for (const char* flag : {"error_occurred", "skipped"}) {
    const JsonValue* v = entry.find(flag);
    if (v && v->kind == JsonValue::Kind::Bool && v->boolean) run.failed = true;
  }
  if (run.failed) {
    if (!stringMember(entry, "error_message", run.failure, error)) return false;
    if (run.failure.empty() && !stringMember(entry, "skip_message", run.failure, error))
      return false;
  }
  for (std::size_t i = 0; i < entry.keys.size(); ++i) {
    if (entry.items[i].isNumber()) run.numbers.emplace_back(entry.keys[i], entry.items[i].number);
  }
  return true;
}

}  // namespace

bool readBenchmarks(const JsonValue& document, std::vector<BenchmarkRun>& runs,
                    SourceError& error) {
  runs.clear();
  const JsonValue* list = document.find("benchmarks");
  if (!list) {
    return failAt(document,
                  "expected an object with a \"benchmarks\" array (Google Benchmark's JSON output)",
                  error);
  }
  if (!list->isArray()) return failAt(*list, "\"benchmarks\" must be an array", error);
  for (const JsonValue& entry : list->items) {
    BenchmarkRun run;
    if (!readRun(entry, run, error)) return false;
    runs.push_back(std::move(run));
  }
  return true;
}

}  // namespace perfplot
