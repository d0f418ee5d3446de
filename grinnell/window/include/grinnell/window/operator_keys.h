#pragma once
// The operator's keys: each one becomes the command words that make the device do it (the
// zoom/pan card, the cursor card, the video control), executed like any host's words. The window
// itself never changes a pixel.
//
// Models: an operator at the GMR-27's console driving its peripheral cards.
// Sources: docs/reference/gmr27-sources.md, "Zoom and pan" (LPR bits and LPA 0 / LPD x / LPD y),
// "Independent cursors" (the cursor card's LPA 2c + L and relative LPD), "Video control" and
// "Peripheral map".
// Not emulated: the trackball and the ENTER button as hardware (the keys use the cursor card's
// words instead).
//
// Every key's words leave the registers a host uses as they were: SPD is set back to its value,
// and a card's address register (LPA) too, so a host stream that the key interrupts goes on as
// if nothing happened (docs/live.md lists the words of each key).
#include <optional>
#include <string>
#include <vector>

#include <grinnell/device/device.h>
#include <grinnell/protocol/word.h>

namespace grinnell::window {

enum class OperatorAction {
  ZoomIn,         // + or =: the next zoom factor (x2, x4, x8)
  ZoomOut,        // -: the previous factor; below x2 the zoom goes off
  ZoomOff,        // 0: zoom off
  PanLeft,        // arrow keys: move the zoom/pan point (Shift: further)
  PanRight,
  PanUp,
  PanDown,
  PanHome,        // Home: the pan point to the middle of the picture
  CrossHair,      // X: the zoom cross-hair on or off
  CursorLeft,     // A D W S: move cursor 1 (Shift: further)
  CursorRight,
  CursorUp,
  CursorDown,
  CursorShow,     // C: cursor 1 shown or hidden
  Overlay,        // O: the white overlay shown or hidden
  Help,           // H or ?: list the keys on standard output
  Quit,           // Escape
  Pause,          // Space: pause or resume a run's boxes (a run that has the gate; no words)
  Step,           // N, or Shift+Right while paused: exactly one more box (no words)
};

struct OperatorKey {
  OperatorAction action = OperatorAction::Help;
  bool far = false;  // Shift: the bigger step
};

// The key for a GLFW key code (arrows, Home, Escape and the keypad) with its modifier bits.
std::optional<OperatorKey> keyForCode(int glfwKey, int mods);
// The key for a typed character (letters, + - = 0 ?).
std::optional<OperatorKey> keyForChar(unsigned codepoint);

// What a key does to the device, as it stands now.
struct OperatorWords {
  std::vector<protocol::Word> words;  // empty when the key sends nothing
  std::string what;                   // "zoom x2", "cursor 1 at (12, 40)", or why nothing
};
OperatorWords operatorWords(const OperatorKey& key, const device::Device& device);

// The key list that H prints.
std::string keyList();

// Steps in memory pixels: the pan point moves PAN_STEP / factor (Shift: PAN_FAR / factor), at
// least 1; cursor 1 moves CURSOR_STEP (Shift: CURSOR_FAR).
inline constexpr unsigned PAN_STEP = 32;
inline constexpr unsigned PAN_FAR = 256;
inline constexpr unsigned CURSOR_STEP = 1;
inline constexpr unsigned CURSOR_FAR = 16;
// The cursor the trackball moves (gmr27-sources.md, "Independent cursors").
inline constexpr int OPERATOR_CURSOR = 1;

}  // namespace grinnell::window
