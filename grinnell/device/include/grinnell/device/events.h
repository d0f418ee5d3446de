#pragma once
// What the device counts: words executed per opcode, and the events a word stream can cause.
// Most events are words a correct program would not send (reserved bits, out-of-range values,
// commands to absent cards): errors. A few are valid words the emulator models only in part (an
// internal test shown as its initial screen, a read that would wait for the operator): notes.
// The device always does what the hardware plausibly did and goes on; a handler can log each
// event, and strict mode stops the device at the first error (never at a note).
//
// Sources: docs/architecture.md, "Errors" (bad command words: count and log, strict mode for
// tests); docs/reference/gmr27-sources.md, "Internal self-test" and "Interrupt reads" (the notes).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <grinnell/protocol/opcode.h>
#include <grinnell/protocol/word.h>

namespace grinnell::device {

enum class EventKind : std::uint8_t {
  ReservedBits,         // the word sets bits the sources mark unused (x)
  WidDataRange,         // WID data bits that no enabled image channel stores
  CharacterOutsideSet,  // WAC code outside the 64-character set 040-0137
  NoPeripheral,         // LPA, LPR, LPD or RPD with no card selected (SPD 0)
  AbsentPeripheral,     // SPD selects a bit that no card of this configuration answers
  PeripheralRegister,   // LPR names a register or bits the card does not have
  PeripheralAddress,    // LPA (or an auto-increment) beyond what the card holds
  PeripheralData,       // LPD data bits the card does not store
  ReadbackConflict,     // RPD with several readable cards selected
  ReadbackUnavailable,  // a host read with no readable card selected by an RPD
  StalledRead,          // a read that would wait for the ENTER button or trackball
  SelfTest,             // an internal test shown as its initial screen only (LPA 1 or 2)
};

inline constexpr int EVENT_KIND_COUNT = 12;

std::string_view eventName(EventKind kind);  // "reserved-bits", ...
bool eventNamed(std::string_view name, EventKind& out);

// An error is a word a correct program would not send (strict mode halts at it); a note is a
// valid word that the emulator models only in part.
enum class Severity : std::uint8_t { Error, Note };
Severity severityOf(EventKind kind);
std::string_view severityName(Severity severity);  // "error", "note"

struct Event {
  EventKind kind = EventKind::ReservedBits;
  protocol::Word word = 0;       // the command word that caused it
  std::uint64_t wordOffset = 0;  // its position in the host's word stream (0-based)
  std::string message;           // what happened, in a sentence
  // "message [kind]": what happened, naming its documented kind.
  std::string describe() const;
  // "word 12 (044123 LEA 0123): message [kind]"
  std::string str() const;
};

struct Counters {
  std::uint64_t words = 0;  // every word the host sent (commands and unpacker data)
  std::array<std::uint64_t, protocol::OPCODE_COUNT> executed{};  // command words per opcode
  std::uint64_t unpackerWords = 0;  // data words consumed by the byte unpacker
  std::uint64_t unpackedBytes = 0;  // bytes it executed as WID, WGD or WAC
  std::uint64_t readbackWords = 0;  // words the host read
  std::array<std::uint64_t, EVENT_KIND_COUNT> events{};

  std::uint64_t executedOf(protocol::Opcode op) const { return executed[std::size_t(op)]; }
  std::uint64_t eventsOf(EventKind k) const { return events[std::size_t(k)]; }
  std::uint64_t totalEvents() const;
};

}  // namespace grinnell::device
