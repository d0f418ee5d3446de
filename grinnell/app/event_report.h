#pragma once
// What gmr27 run, replay and serve say about the device's events (docs/gmr27.md, "Events and
// strict mode"): with --events a summary at the end (each kind that happened, its count and the
// word offset of its first event), with --events=all every event as it happens; in strict mode
// every note as it happens (an error halts the device and is reported as the failure).
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include <grinnell/device/events.h>

namespace gmr27 {

enum class EventsMode { Off, Summary, All };
// The --events words, by mode: "summary" is what --events alone gives; Off has no word (the option
// not given).
inline constexpr std::array<std::string_view, 3> EVENTS_MODE_NAMES{"", "summary", "all"};

class EventReport {
 public:
  // `prefix` starts every line ("gmr27 serve: "; empty for none).
  EventReport(EventsMode mode, bool strict, std::string prefix = {});

  // Strict mode for the events that follow (a program's .strict, or --strict).
  void setStrict(bool strict) { m_strict = strict; }
  // One event. `where` locates it for the reader: "file:line:col" of the script word, or the
  // input's name.
  void add(const grinnell::device::Event& e, const std::string& where);
  // With --events: one line per kind that happened, at its first event ("t.gws:3:1: events:
  // reserved-bits (error): 2, the first at word 1"), or one saying there was none.
  void summarise(const std::string& name) const;

 private:
  struct Kind {
    std::uint64_t count = 0;
    std::uint64_t firstOffset = 0;
    std::string firstWhere;
  };
  EventsMode m_mode;
  bool m_strict;
  std::string m_prefix;
  std::array<Kind, grinnell::device::EVENT_KIND_COUNT> m_kinds{};
};

}  // namespace gmr27
