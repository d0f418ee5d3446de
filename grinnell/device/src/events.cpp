// Event names and messages.
#include <grinnell/device/events.h>

#include <grinnell/protocol/disassembler.h>

namespace grinnell::device {
namespace {

constexpr std::string_view NAMES[EVENT_KIND_COUNT] = {
    "reserved-bits",     "wid-data-range",       "character-outside-set", "no-peripheral",
    "absent-peripheral", "peripheral-register",  "peripheral-address",    "peripheral-data",
    "readback-conflict", "readback-unavailable", "stalled-read",          "self-test"};

}  // namespace

std::string_view eventName(EventKind kind) { return NAMES[std::size_t(kind)]; }

bool eventNamed(std::string_view name, EventKind& out) {
  for (int i = 0; i < EVENT_KIND_COUNT; ++i) {
    if (NAMES[i] == name) {
      out = EventKind(i);
      return true;
    }
  }
  return false;
}

Severity severityOf(EventKind kind) {
  switch (kind) {
    case EventKind::SelfTest:     // LPA 1 and 2: UMD's f2.c and f3.c send them
    case EventKind::StalledRead:  // the driver's interrupt wait (gr.c) reads with nothing pending
      return Severity::Note;
    default: return Severity::Error;
  }
}

std::string_view severityName(Severity severity) {
  return severity == Severity::Note ? "note" : "error";
}

std::string Event::describe() const { return message + " [" + std::string(eventName(kind)) + "]"; }

std::string Event::str() const {
  return "word " + std::to_string(wordOffset) + " (" + protocol::octal(word) + " " +
         protocol::disassemble(word) + "): " + describe();
}

std::uint64_t Counters::totalEvents() const {
  std::uint64_t n = 0;
  for (std::uint64_t e : events) n += e;
  return n;
}

}  // namespace grinnell::device
