#pragma once
// Running a word script on the device: its words, its host reads (.read) and its statements
// about the device state (.expect), which the tests and `gmr27 run --check` use.
//
// The .expect forms (coordinates are device coordinates, element x and line y from the bottom,
// except video, whose column and row count from the top-left of the video output):
//
//   .expect NAME VALUE                     a register or state value (names below)
//   .expect pixel CH X Y VALUE             one pixel of channel CH (its LDC bit number)
//   .expect rect CH X0 Y0 X1 Y1 VALUE      every pixel of the inclusive box
//   .expect count CH VALUE N               N pixels of channel CH hold VALUE
//   .expect lut MAP INDEX VALUE            a colour-map entry (map 0-2, or 0 for Maryland)
//   .expect cursor N X Y VISIBLE WHITE     an independent cursor
//   .expect video COL ROW R G B            one pixel of the video output
//   .expect video-rect C0 R0 C1 R1 R G B   every pixel of a box of the video output
//   .expect readback WORD...               the next words the host read (.read) were these
//   .expect events KIND|all N              the count of one event kind (events.h names)
//   .expect executed MNEMONIC N            command words executed of one opcode
//   .expect hash CH 0xHEX                  FNV-1a 64 of channel CH's plane (regression guard)
//   .expect video-hash 0xHEX               FNV-1a 64 of the video output's bytes
//
// NAME: Ea Eb Ec La Lb Lc LWM LUM LDC LSM SPD scroll grey overlay (shown) bypass zoom (factor)
// zoom-on zoom-x zoom-y zoom-cursor zoom-wrap unpack (words the unpacker still expects) enter
// interrupt words.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <grinnell/device/device.h>
#include <grinnell/protocol/word_script.h>

namespace grinnell::device {

// The configuration and mode a script's .config, .set and .strict directives ask for. A
// non-empty `configOverride` (a Config::parse spec) replaces .config; .set still applies.
bool scriptConfig(const protocol::Script& script, const std::string& configOverride, Config& config,
                  bool& strict, std::vector<protocol::ScriptDiagnostic>& errors);

// Checks the form of every .expect (names, argument counts, numbers, channel numbers).
bool validateExpectations(const protocol::Script& script, const Config& config,
                          std::vector<protocol::ScriptDiagnostic>& errors);

// A device event and the script line of the word that caused it.
struct ScriptEvent {
  protocol::ScriptDiagnostic where;  // the word's file:line:col; the message is the event's
  Event event;
};

struct ScriptRun {
  std::vector<protocol::ScriptDiagnostic> failures;  // failed checks, and a strict-mode halt
  std::vector<ScriptEvent> events;                   // every device event, where it happened
  std::size_t checks = 0;                            // .expect statements evaluated
  std::vector<protocol::Word> readback;              // every word the host read
};

// Executes the script on `device`. With `check`, evaluates the .expect statements (validate them
// first: a malformed one counts as a failure here).
ScriptRun runScript(const protocol::Script& script, Device& device, bool check);

std::uint64_t fnv1a64(const std::uint8_t* data, std::size_t size);

}  // namespace grinnell::device
