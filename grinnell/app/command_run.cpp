// gmr27 run: execute word scripts or raw words on the device, one after another on the same
// device (which keeps its state between them, as the real one did between programs), and write
// its video output.
#include <algorithm>
#include <cstddef>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <grinnell/device/script_runner.h>
#include <grinnell/protocol/word_script.h>

#include "commands.h"
#include "event_report.h"
#include "host_io.h"
#include "program_input.h"

namespace gmr27 {

namespace dev = grinnell::device;
namespace proto = grinnell::protocol;

namespace {

void printDiagnostics(const std::vector<proto::ScriptDiagnostic>& diagnostics) {
  for (const proto::ScriptDiagnostic& d : diagnostics) {
    if (d.pos.line > 0) {
      std::cerr << d.str() << "\n";
    } else {
      printError(d.file.empty() ? d.message : d.file + ": " + d.message);
    }
  }
}

bool asksForConfig(const proto::Script& script) {
  for (const proto::Directive& d : script.directives) {
    if (d.name == "config" || d.name == "set") return true;
  }
  return false;
}

// The one device every program runs on: --config, else the configuration the scripts' .config
// and .set ask for (the default configuration when none asks), then --set. Scripts that ask for
// different configurations are an error, since some words would run on a device they were not
// written for. `strict` gets each program's .strict.
bool sequenceConfig(const std::vector<Program>& programs, const RunOptions& o, dev::Config& config,
                    std::vector<bool>& strict, std::vector<proto::ScriptDiagnostic>& errors) {
  std::string spec, error;
  if (!o.config.empty() && !dev::Config::parse(o.config, error)) {
    errors.push_back({"", {0, 0}, error});
    return false;
  }
  for (const Program& p : programs) {
    dev::Config mine;
    bool s = false;
    if (!dev::scriptConfig(p.script, o.config, mine, s, errors)) return false;
    strict.push_back(s);
    if (&p == &programs.front()) config = mine;  // when no program asks
    if (!asksForConfig(p.script)) continue;
    if (spec.empty()) {
      config = mine;
      spec = mine.spec();
    } else if (mine.spec() != spec) {
      errors.push_back({p.script.file,
                        {0, 0},
                        "written for the " + mine.spec() +
                            " configuration, but the device of this run is " + spec +
                            " (the programs of one run share one device)"});
      return false;
    }
  }
  for (const std::string& s : o.sets) {
    const std::size_t eq = s.find('=');
    if (eq == std::string::npos || !config.set(s.substr(0, eq), s.substr(eq + 1), error)) {
      errors.push_back(
          {"",
           {0, 0},
           eq == std::string::npos ? "--set takes name=value, not '" + s + "'" : error});
      return false;
    }
  }
  return true;
}

// Runs one program; false (with its failures printed) when a check failed or strict mode halted.
bool runProgram(const Program& p, bool strict, bool check, dev::Device& device,
                EventReport& events) {
  device.setStrict(strict);
  events.setStrict(strict);
  const dev::ScriptRun run = dev::runScript(p.script, device, check);
  for (const dev::ScriptEvent& e : run.events) {
    events.add(e.event, e.where.pos.line > 0
                            ? e.where.file + ":" + std::to_string(e.where.pos.line) + ":" +
                                  std::to_string(e.where.pos.column)
                            : p.name);
  }
  if (!run.failures.empty()) {
    printDiagnostics(run.failures);
    return false;
  }
  if (check) std::cout << p.name << ": " << run.checks << " checks passed\n";
  return true;
}

}  // namespace

int runCommand(const RunOptions& o) {
  std::vector<fileio::NamedFile> inputs;
  for (const std::string& input : o.inputs) inputs.push_back({input, "the input"});
  if (refuseSameFile({{o.output, "-o"}}, inputs)) return EXIT_BAD_INPUT;
  std::string error;
  const EventsMode mode = o.events;
  std::vector<Program> programs(o.inputs.size());
  for (std::size_t i = 0; i < o.inputs.size(); ++i) {
    if (const int code = loadProgram(o.inputs[i], o.raw, programs[i]); code != EXIT_OK) return code;
  }
  dev::Config config;
  std::vector<bool> strict;
  std::vector<proto::ScriptDiagnostic> diagnostics;
  if (!sequenceConfig(programs, o, config, strict, diagnostics)) {
    printDiagnostics(diagnostics);
    return EXIT_BAD_INPUT;
  }
  for (const Program& p : programs) {
    if (o.check && !dev::validateExpectations(p.script, config, diagnostics)) {
      printDiagnostics(diagnostics);
      return EXIT_BAD_INPUT;
    }
  }
  int width = dev::MEMORY_SIZE, height = config.displayedLines;
  if (!o.size.empty() && !parseSize(o.size, width, height, error)) {
    printError(error);
    return EXIT_BAD_INPUT;
  }

  const bool anyStrict = o.strict || std::find(strict.begin(), strict.end(), true) != strict.end();
  if (o.output.empty() && !o.check && o.events == EventsMode::Off && !anyStrict) {
    printError("nothing to do: add -o FILE or --check");
    return EXIT_BAD_INPUT;
  }
  dev::Device device(config);
  EventReport events(mode, o.strict);
  for (std::size_t i = 0; i < programs.size(); ++i) {
    if (!runProgram(programs[i], strict[i] || o.strict, o.check, device, events))
      return EXIT_BAD_INPUT;
  }
  events.summarise(programs.size() == 1 ? programs[0].name : "the run");
  if (!o.output.empty() && !writeVideo(device, width, height, o.output, error)) {
    printError(error);
    return EXIT_RUNTIME;
  }
  return EXIT_OK;
}

}  // namespace gmr27
