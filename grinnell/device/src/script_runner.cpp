// Running word scripts and checking their .expect statements (script_runner.h lists the forms).
#include <grinnell/device/script_runner.h>

#include "script_checks.h"

namespace grinnell::device {

using checks::Check;
using checks::evaluate;
using checks::parseCheck;
using protocol::Directive;
using protocol::ScriptDiagnostic;

std::uint64_t fnv1a64(const std::uint8_t* data, std::size_t size) {
  std::uint64_t h = 14695981039346656037ull;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= data[i];
    h *= 1099511628211ull;
  }
  return h;
}

bool scriptConfig(const protocol::Script& script, const std::string& configOverride, Config& config,
                  bool& strict, std::vector<ScriptDiagnostic>& errors) {
  const std::size_t before = errors.size();
  std::string spec = "default";
  for (const Directive& d : script.directives) {
    if (d.name == "config") spec = d.args[0].text;
  }
  std::string error;
  std::optional<Config> c = Config::parse(configOverride.empty() ? spec : configOverride, error);
  if (!c) {
    for (const Directive& d : script.directives) {
      if (d.name == "config" && configOverride.empty()) {
        errors.push_back({script.file, {d.pos.line, d.args[0].column}, error});
        return false;
      }
    }
    errors.push_back({script.file, {0, 0}, error});
    return false;
  }
  strict = false;
  for (const Directive& d : script.directives) {
    if (d.name == "strict") strict = true;
    if (d.name == "set" && !c->set(d.args[0].text, d.args[1].text, error)) {
      errors.push_back({script.file, {d.pos.line, d.args[0].column}, error});
    }
  }
  config = *c;
  return errors.size() == before;
}

bool validateExpectations(const protocol::Script& script, const Config& config,
                          std::vector<ScriptDiagnostic>& errors) {
  const std::size_t before = errors.size();
  for (const Directive& d : script.directives) {
    if (d.name != "expect") continue;
    std::string error;
    int column = 0;
    if (!parseCheck(d, config, error, column))
      errors.push_back({script.file, {d.pos.line, column}, error});
  }
  return errors.size() == before;
}

ScriptRun runScript(const protocol::Script& script, Device& device, bool check) {
  ScriptRun run;
  const std::uint64_t base = device.counters().words;
  auto where = [&](std::uint64_t offset) -> protocol::SourcePos {
    const std::uint64_t k = offset - base;
    return k < script.wordPos.size() ? script.wordPos[std::size_t(k)] : protocol::SourcePos{};
  };
  device.setEventHandler([&](const Event& e) {
    run.events.push_back({{script.file, where(e.wordOffset), e.describe()}, e});
  });
  std::size_t next = 0;
  checks::Between between;
  const std::span<const protocol::Word> words(script.words);
  for (const Directive& d : script.directives) {
    if (d.wordOffset > next) {
      device.execute(words.subspan(next, d.wordOffset - next));
      between.deviceChanged();
      next = d.wordOffset;
    }
    if (device.halted()) break;
    if (d.name == "read") {
      std::vector<protocol::Word> buf(d.count);
      device.read(buf);
      between.deviceChanged();
      run.readback.insert(run.readback.end(), buf.begin(), buf.end());
    } else if (d.name == "expect" && check) {
      ++run.checks;
      std::string error;
      int column = 0;
      const std::optional<Check> c = parseCheck(d, device.config(), error, column);
      const std::string failure = c ? evaluate(*c, device, run.readback, between) : error;
      if (!failure.empty()) run.failures.push_back({script.file, d.pos, failure});
    }
  }
  if (!device.halted() && next < words.size()) device.execute(words.subspan(next));
  if (device.halted()) {
    const Event& e = *device.haltEvent();
    const protocol::SourcePos pos = where(e.wordOffset);
    // Raw words have no lines: the failure names the word instead.
    run.failures.push_back(
        {script.file, pos, "strict mode: " + (pos.line > 0 ? e.describe() : e.str())});
  }
  device.setEventHandler(nullptr);
  return run;
}

}  // namespace grinnell::device
