// libFuzzer target: the word-script reader. Any text either assembles, and then every word's
// disassembly assembles back to it, or gives errors that each say where (line and column inside
// the text) and what, with no words. Scripts that assemble also go through the configuration,
// expectation checks and a bounded run on the device.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include <grinnell/device/script_runner.h>
#include <grinnell/protocol/disassembler.h>
#include <grinnell/protocol/word_script.h>

namespace {

void require(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::size_t lines = 1;
  for (char c : text) lines += c == '\n';
  grinnell::protocol::Script script;
  std::vector<grinnell::protocol::ScriptDiagnostic> errors;
  grinnell::protocol::AssembleOptions options;
  options.maxWords = 1 << 16;
  options.maxDirectives = 1 << 12;
  const bool ok = grinnell::protocol::assemble(text, "fuzz.gws", script, errors, options);
  if (!ok) {
    require(!errors.empty() && script.words.empty() && script.directives.empty());
    for (const auto& e : errors) {
      require(e.pos.line >= 1 && std::size_t(e.pos.line) <= lines && e.pos.column >= 1);
      require(!e.message.empty());
      require(e.str().rfind("fuzz.gws:", 0) == 0);
    }
    return 0;
  }
  require(errors.empty());
  require(script.words.size() == script.wordPos.size() && script.words.size() <= options.maxWords);
  for (std::size_t i = 0; i < script.words.size(); ++i) {
    grinnell::protocol::Word back = 0;
    std::string error;
    require(grinnell::protocol::assembleLine(grinnell::protocol::disassemble(script.words[i]), back,
                                             error));
    require(back == script.words[i]);
    require(script.wordPos[i].line >= 1 && std::size_t(script.wordPos[i].line) <= lines);
  }
  for (const auto& d : script.directives) require(d.wordOffset <= script.words.size());

  grinnell::device::Config config;
  bool strict = false;
  if (!grinnell::device::scriptConfig(script, "", config, strict, errors)) return 0;
  if (!grinnell::device::validateExpectations(script, config, errors)) {
    for (const auto& e : errors) require(e.pos.line >= 1 && !e.message.empty());
    return 0;
  }
  grinnell::device::Device device(config);
  device.setStrict(strict);
  const auto run = grinnell::device::runScript(script, device, true);
  for (const auto& f : run.failures) require(!f.message.empty());
  require(device.halted() || device.counters().words == script.words.size());
  return 0;
}
