#pragma once
// The .expect statements of word scripts: parsing one, and evaluating it against a device
// (the forms are listed in grinnell/device/script_runner.h).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <grinnell/device/device.h>
#include <grinnell/protocol/opcode.h>
#include <grinnell/protocol/word_script.h>

namespace grinnell::device::checks {

struct StateName;
struct Form;

// One parsed .expect.
struct Check {
  const Form* form = nullptr;  // its row of the table of forms: "value", "pixel", ...
  const StateName* state = nullptr;
  std::vector<long long> n;  // the numeric arguments
  EventKind event = EventKind::ReservedBits;
  bool allEvents = false;
  protocol::Opcode opcode = protocol::Opcode::WID;
};

// Parses `d`; on failure sets `error` and the 1-based `column` of the offending token.
std::optional<Check> parseCheck(const protocol::Directive& d, const Config& config,
                                std::string& error, int& column);

// What one run's checks keep from one to the next: the readback words earlier checks consumed,
// and the device's video output, made by the first check that reads it and kept until the
// runner next executes or reads words (a check never changes the device), so a row of video
// checks costs one frame.
class Between {
 public:
  std::size_t readbackUsed = 0;
  const VideoFrame& video(const Device& d);
  void deviceChanged() { m_videoValid = false; }

 private:
  VideoFrame m_video;
  bool m_videoValid = false;
};

// Evaluates one check; returns the failure message, or "" when it holds.
std::string evaluate(const Check& c, const Device& d, const std::vector<protocol::Word>& readback,
                     Between& between);

}  // namespace grinnell::device::checks
