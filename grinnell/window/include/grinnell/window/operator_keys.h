#pragma once
// The operator's keys: each one becomes the command words that make the device do it (the
// zoom/pan card, the cursor card, the video control), executed like any host's words. The window
// itself never changes a pixel.
//
// Models: an operator at the GMR-27's console driving its peripheral cards.
// Sources: docs/reference/gmr27-sources.md, "Zoom and pan" (LPR bits and LPA 0 / LPD x / LPD y),
// "Independent cursors" (the cursor card's LPA 2c + L and relative LPD), "Video control" and
// "Peripheral map".
// Not emulated: the trackball as hardware (the keys and the mouse use the cursor card's words
// instead). The ENTER button is the device's own (Device::pressEnter): Return presses it.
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
  ZoomIn,   // + or =: the next zoom factor (x2, x4, x8)
  ZoomOut,  // -: the previous factor; below x2 the zoom goes off
  ZoomOff,  // 0: zoom off
  PanLeft,  // arrow keys: move the zoom/pan point (Shift: further)
  PanRight,
  PanUp,
  PanDown,
  PanHome,     // Home: the pan point to the middle of the picture
  CrossHair,   // X: the zoom cross-hair on or off
  CursorLeft,  // J L I K: move cursor 1 (Shift: further)
  CursorRight,
  CursorUp,
  CursorDown,
  CursorShow,  // C: cursor 1 shown or hidden
  CursorTo,    // a left click: cursor 1 to the clicked pixel (absolute moves), and shown
  Enter,       // Return or keypad Enter: the device's ENTER button
  Overlay,     // O: the white overlay shown or hidden
  Snapshot,    // S: the video output to a file (the host program writes it)
  Help,        // H or ?: list the keys on standard output
  Quit,        // Escape
  Pause,       // Space: pause or resume a run's boxes (a run that has the gate; no words)
  Step,        // N, or Shift+Right while paused: exactly one more box (no words)
};

struct OperatorKey {
  OperatorAction action = OperatorAction::Help;
  bool far = false;  // Shift: the bigger step
  // CursorTo: the clicked pixel of the video frame (column, row from the top).
  int column = 0, row = 0;
};

// The key for a GLFW key code (arrows, Home, Return, Escape and the keypad) with its modifier bits.
std::optional<OperatorKey> keyForCode(int glfwKey, int mods);
// The key for a typed character (letters, + - = 0 ?).
std::optional<OperatorKey> keyForChar(unsigned codepoint);
// The click at frame pixel (column, row).
OperatorKey clickAt(int column, int row);

// The memory pixel (element, line) the video output shows at frame pixel (column, row from the
// top), through the zoom/pan card and the scroll as the device stands; false where it shows no
// memory (a zoomed view without wrap, past the memory's edge).
bool memoryAtScreen(const device::Device& device, int column, int row, unsigned& element,
                    unsigned& line);

// What a key does to the device, as it stands now.
struct OperatorWords {
  std::vector<protocol::Word> words;  // empty when the key sends nothing
  std::string what;                   // "zoom x2", "cursor 1 at (12, 40)", or why nothing
};
OperatorWords operatorWords(const OperatorKey& key, const device::Device& device);

// The key list that H prints, and the one line the window prints when it opens.
std::string keyList();
std::string keyLine();

// Steps in memory pixels: the pan point moves PAN_STEP / factor (Shift: PAN_FAR / factor), at
// least 1; cursor 1 moves CURSOR_STEP (Shift: CURSOR_FAR).
inline constexpr unsigned PAN_STEP = 32;
inline constexpr unsigned PAN_FAR = 256;
inline constexpr unsigned CURSOR_STEP = 1;
inline constexpr unsigned CURSOR_FAR = 16;
// The cursor the trackball moves (gmr27-sources.md, "Independent cursors").
inline constexpr int OPERATOR_CURSOR = 1;

// The first zoom (from off) centres its view on cursor 1 when it is shown, else on (element, line)
// `centre` (the picture's middle; the host says where its picture is).
struct ZoomCentre {
  unsigned element = 256, line = 256;
};
OperatorWords operatorWords(const OperatorKey& key, const device::Device& device,
                            const ZoomCentre& centre);

}  // namespace grinnell::window
