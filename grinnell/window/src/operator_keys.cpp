// The operator's keys as command words (see operator_keys.h and docs/live.md).
//
// Models: the operator driving the zoom/pan card, the cursor card and the video control.
// Sources: docs/reference/gmr27-sources.md, "Zoom and pan", "Independent cursors", "Video control"
// and "Peripheral map".
// Not emulated: the trackball and ENTER as hardware.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <grinnell/window/operator_keys.h>

#include <algorithm>

#include <grinnell/protocol/encode.h>
#include <grinnell/protocol/mode_bits.h>

namespace grinnell::window {

namespace enc = protocol::encode;
namespace zoom = protocol::zoom;
using device::Peripheral;
using protocol::Word;

std::optional<OperatorKey> keyForCode(int key, int mods) {
  const bool far = (mods & GLFW_MOD_SHIFT) != 0;
  switch (key) {
    case GLFW_KEY_LEFT: return OperatorKey{OperatorAction::PanLeft, far};
    case GLFW_KEY_RIGHT: return OperatorKey{OperatorAction::PanRight, far};
    case GLFW_KEY_UP: return OperatorKey{OperatorAction::PanUp, far};
    case GLFW_KEY_DOWN: return OperatorKey{OperatorAction::PanDown, far};
    case GLFW_KEY_HOME: return OperatorKey{OperatorAction::PanHome, false};
    case GLFW_KEY_ESCAPE: return OperatorKey{OperatorAction::Quit, false};
    default: return std::nullopt;  // printable keys come as characters (keyForChar)
  }
}

std::optional<OperatorKey> keyForChar(unsigned c) {
  const bool upper = c >= 'A' && c <= 'Z';
  switch (upper ? c - 'A' + 'a' : c) {
    case '+':
    case '=': return OperatorKey{OperatorAction::ZoomIn, false};
    case '-':
    case '_': return OperatorKey{OperatorAction::ZoomOut, false};
    case '0': return OperatorKey{OperatorAction::ZoomOff, false};
    case 'x': return OperatorKey{OperatorAction::CrossHair, false};
    case 'a': return OperatorKey{OperatorAction::CursorLeft, upper};
    case 'd': return OperatorKey{OperatorAction::CursorRight, upper};
    case 'w': return OperatorKey{OperatorAction::CursorUp, upper};
    case 's': return OperatorKey{OperatorAction::CursorDown, upper};
    case 'c': return OperatorKey{OperatorAction::CursorShow, false};
    case 'o': return OperatorKey{OperatorAction::Overlay, false};
    case 'h':
    case '?': return OperatorKey{OperatorAction::Help, false};
    case ' ': return OperatorKey{OperatorAction::Pause, false};
    case 'n': return OperatorKey{OperatorAction::Step, false};
    default: return std::nullopt;
  }
}

namespace {

// SPD with the card's bit, the card's words, then SPD back as the host left it.
std::vector<Word> onCard(unsigned bit, const device::Device& d, std::vector<Word> words) {
  std::vector<Word> out;
  out.reserve(words.size() + 2);
  out.push_back(enc::SPD(1u << bit));
  out.insert(out.end(), words.begin(), words.end());
  out.push_back(enc::SPD(d.registers().SPD));
  return out;
}

OperatorWords zoomControl(const device::Device& d, int bit, unsigned control, std::string what) {
  return {onCard(unsigned(bit), d, {enc::LPR(0, control)}), std::move(what)};
}

// UNVERIFIED: the zoom keys' steps (x2, x4, x8, then off below x2) are this re-creation's
// console; the words are the card's documented LPR register 0 (Utah fb.h bits).
OperatorWords zoomKey(OperatorAction action, const device::Device& d) {
  const int bit = d.config().peripheralBit(Peripheral::ZoomPan);
  if (bit < 0) return {{}, "the " + d.config().name + " configuration has no zoom/pan card"};
  const unsigned c = d.zoomPan().control();
  const unsigned f = c & 3u;
  const bool on = d.zoomPan().enabled();
  switch (action) {
    case OperatorAction::ZoomIn: {
      if (on && f == zoom::X8) return {{}, "zoom is at x8 already"};
      const unsigned next = on ? f + 1u : unsigned(zoom::X2);
      return zoomControl(d, bit, (c & ~3u) | zoom::ZOOMON | next, "zoom x" + std::to_string(1u << next));
    }
    case OperatorAction::ZoomOut: {
      if (!on) return {{}, "zoom is off already"};
      if (f <= zoom::X2) return zoomControl(d, bit, c & ~(3u | zoom::ZOOMON), "zoom off");
      return zoomControl(d, bit, (c & ~3u) | (f - 1u), "zoom x" + std::to_string(1u << (f - 1u)));
    }
    case OperatorAction::ZoomOff:
      if (!on && f == 0) return {{}, "zoom is off already"};
      return zoomControl(d, bit, c & ~(3u | zoom::ZOOMON), "zoom off");
    default: {  // CrossHair
      const bool show = !d.zoomPan().cursorOn();
      return zoomControl(d, bit, c ^ zoom::ZCURSON, show ? "cross-hair on" : "cross-hair off");
    }
  }
}

// The pan point (LPA 0, LPD x, LPD y), then the card's address as it was. UNVERIFIED: the steps
// (32 / factor, Shift 256 / factor) are this re-creation's console.
OperatorWords panKey(const OperatorKey& key, const device::Device& d) {
  const int bit = d.config().peripheralBit(Peripheral::ZoomPan);
  if (bit < 0) return {{}, "the " + d.config().name + " configuration has no zoom/pan card"};
  const device::ZoomPan& z = d.zoomPan();
  unsigned x = z.x(), y = z.y();
  const unsigned step = std::max(1u, (key.far ? PAN_FAR : PAN_STEP) / z.factor());
  switch (key.action) {
    case OperatorAction::PanLeft: x -= step; break;
    case OperatorAction::PanRight: x += step; break;
    case OperatorAction::PanUp: y += step; break;  // line 0 is at the bottom
    case OperatorAction::PanDown: y -= step; break;
    default:  // PanHome: the point that shows the picture unmoved at x1
      x = d.config().panCentre ? unsigned(device::MEMORY_SIZE / 2) : 0u;
      y = d.config().panCentre ? unsigned(d.displayedLines() / 2) : 0u;
      break;
  }
  x &= 0777u;
  y &= 0777u;
  return {onCard(unsigned(bit), d, {enc::LPA(0), enc::LPD(x), enc::LPD(y), enc::LPA(z.address())}),
          "pan point (" + std::to_string(x) + ", " + std::to_string(y) + ")"};
}

// Cursor 1: a relative move (LPA 2, LPD dx, LPD dy) or its visible bit (LPR 0), then the card's
// address as it was. UNVERIFIED: the keys drive cursor 1 (the trackball's) by 1 or 16.
OperatorWords cursorKey(const OperatorKey& key, const device::Device& d) {
  const int bit = d.config().peripheralBit(Peripheral::Cursors);
  if (bit < 0) return {{}, "the " + d.config().name + " configuration has no cursor card"};
  const device::Cursors& cs = d.cursors();
  const device::Cursor& me = cs.cursor(OPERATOR_CURSOR);
  if (key.action == OperatorAction::CursorShow) {
    unsigned visible = 0;
    for (int i = 0; i < device::Cursors::COUNT; ++i) visible |= cs.cursor(i).visible ? 1u << i : 0u;
    visible ^= 1u << OPERATOR_CURSOR;
    return {onCard(unsigned(bit), d, {enc::LPR(0, visible)}),
            me.visible ? "cursor 1 hidden" : "cursor 1 shown"};
  }
  const int step = int(key.far ? CURSOR_FAR : CURSOR_STEP);
  int dx = 0, dy = 0;
  switch (key.action) {
    case OperatorAction::CursorLeft: dx = -step; break;
    case OperatorAction::CursorRight: dx = step; break;
    case OperatorAction::CursorUp: dy = step; break;
    default: dy = -step; break;  // CursorDown
  }
  const unsigned addr = 2u * unsigned(OPERATOR_CURSOR);
  const unsigned x = unsigned(int(me.x) + dx) & 0777u, y = unsigned(int(me.y) + dy) & 0777u;
  return {onCard(unsigned(bit), d,
                 {enc::LPA(addr), enc::LPD(unsigned(dx) & 0777u), enc::LPD(unsigned(dy) & 0777u),
                  enc::LPA(cs.address())}),
          "cursor 1 at (" + std::to_string(x) + ", " + std::to_string(y) + ")" +
              (me.visible ? "" : " (hidden: C shows it)")};
}

}  // namespace

OperatorWords operatorWords(const OperatorKey& key, const device::Device& d) {
  switch (key.action) {
    case OperatorAction::ZoomIn:
    case OperatorAction::ZoomOut:
    case OperatorAction::ZoomOff:
    case OperatorAction::CrossHair: return zoomKey(key.action, d);
    case OperatorAction::PanLeft:
    case OperatorAction::PanRight:
    case OperatorAction::PanUp:
    case OperatorAction::PanDown:
    case OperatorAction::PanHome: return panKey(key, d);
    case OperatorAction::CursorLeft:
    case OperatorAction::CursorRight:
    case OperatorAction::CursorUp:
    case OperatorAction::CursorDown:
    case OperatorAction::CursorShow: return cursorKey(key, d);
    case OperatorAction::Overlay: {
      const int bit = d.config().peripheralBit(Peripheral::VideoControl);
      if (bit < 0) return {{}, "the " + d.config().name + " configuration has no video control"};
      // UNVERIFIED: the video control's register 1 (see grinnell/device/src/peripherals.cpp).
      const bool show = !d.overlayShown();
      return {onCard(unsigned(bit), d, {enc::LPR(1, show ? 1u : 0u)}), show ? "overlay shown" : "overlay hidden"};
    }
    case OperatorAction::Help:
    case OperatorAction::Quit:
    case OperatorAction::Pause:
    case OperatorAction::Step: break;
  }
  return {{}, ""};
}

std::string keyList() {
  return "Keys (each sends command words to the device; docs/live.md lists them):\n"
         "  + or =        zoom in: x2, x4, x8          (SPD 0200, LPR 0 ZOOMON|factor, SPD back)\n"
         "  -             zoom out; below x2, off      (SPD 0200, LPR 0, SPD back)\n"
         "  0             zoom off\n"
         "  arrows        pan: move the zoom/pan point (SPD 0200, LPA 0, LPD x, LPD y, LPA back, SPD back)\n"
         "  Shift+arrows  pan further\n"
         "  Home          pan point to the middle of the picture\n"
         "  X             zoom cross-hair on or off    (SPD 0200, LPR 0 ZCURSON, SPD back)\n"
         "  A D W S       move cursor 1 left, right, up, down; Shift: further\n"
         "                                             (SPD 04, LPA 2, LPD dx, LPD dy, LPA back, SPD back)\n"
         "  C             cursor 1 shown or hidden     (SPD 04, LPR 0 visible bits, SPD back)\n"
         "  O             white overlay shown or hidden (SPD 020, LPR 1 1 or 0, SPD back)\n"
         "  Space         pause or resume the boxes' arrival (render, reproduce, replay)\n"
         "  N             while paused: exactly one more box (Shift+Right too)\n"
         "  H or ?        this list\n"
         "  Escape        quit (a picture not yet complete is not written)\n";
}

}  // namespace grinnell::window
