// gmr27 run: execute a word script on the device and write its video output.
#include <iostream>

#include <grinnell/device/script_runner.h>
#include <grinnell/protocol/word_script.h>

#include "commands.h"
#include "host_io.h"

namespace gmr27 {

namespace dev = grinnell::device;
namespace proto = grinnell::protocol;

namespace {

void printDiagnostics(const std::vector<proto::ScriptDiagnostic>& diagnostics) {
  for (const proto::ScriptDiagnostic& d : diagnostics) {
    if (d.pos.line > 0) {
      std::cerr << d.str() << "\n";
    } else {
      printError(d.message);
    }
  }
}

}  // namespace

int runCommand(const RunOptions& o) {
  if (refuseSameFile({{o.output, "-o"}}, {{o.script, "the script"}})) return EXIT_BAD_INPUT;
  std::string error;
  const std::optional<std::string> text = readInput(o.script, error);
  if (!text) {
    printError(error);
    return EXIT_RUNTIME;
  }
  const std::string name = o.script == "-" ? "<stdin>" : o.script;
  proto::Script script;
  std::vector<proto::ScriptDiagnostic> diagnostics;
  if (!proto::assemble(*text, name, script, diagnostics)) {
    printDiagnostics(diagnostics);
    return EXIT_BAD_INPUT;
  }
  dev::Config config;
  bool strict = false;
  if (!dev::scriptConfig(script, o.config, config, strict, diagnostics)) {
    printDiagnostics(diagnostics);
    return EXIT_BAD_INPUT;
  }
  for (const std::string& s : o.sets) {
    const std::size_t eq = s.find('=');
    if (eq == std::string::npos || !config.set(s.substr(0, eq), s.substr(eq + 1), error)) {
      printError(eq == std::string::npos ? "--set takes name=value, not '" + s + "'" : error);
      return EXIT_BAD_INPUT;
    }
  }
  if (o.check && !dev::validateExpectations(script, config, diagnostics)) {
    printDiagnostics(diagnostics);
    return EXIT_BAD_INPUT;
  }
  int width = dev::MEMORY_SIZE, height = config.displayedLines;
  if (!o.size.empty() && !parseSize(o.size, width, height, error)) {
    printError(error);
    return EXIT_BAD_INPUT;
  }

  dev::Device device(config);
  device.setStrict(strict || o.strict);
  const dev::ScriptRun run = dev::runScript(script, device, o.check);
  if (o.events) {
    for (const proto::ScriptDiagnostic& e : run.events) {
      std::cerr << e.file << ":" << e.pos.line << ":" << e.pos.column << ": warning: " << e.message << "\n";
    }
  }
  if (!run.failures.empty()) {
    printDiagnostics(run.failures);
    return EXIT_BAD_INPUT;
  }
  if (o.check) std::cout << name << ": " << run.checks << " checks passed\n";
  if (!o.output.empty() && !writeVideo(device, width, height, o.output, error)) {
    printError(error);
    return EXIT_RUNTIME;
  }
  return EXIT_OK;
}

}  // namespace gmr27
