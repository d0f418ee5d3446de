// The operator's keys as command words (see operator_keys.h and docs/live.md).
//
// Models: the operator driving the zoom/pan card, the cursor card and the video control.
// Sources: docs/reference/gmr27-sources.md, "Zoom and pan", "Independent cursors", "Video control"
// and "Peripheral map".
// Not emulated: the trackball as hardware (the mouse and keys send the cursor card's words).
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <grinnell/window/operator_keys.h>

#include <algorithm>
#include <optional>
#include <string>
#include <utility>
#include <vector>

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
    case GLFW_KEY_ENTER:
    case GLFW_KEY_KP_ENTER: return OperatorKey{OperatorAction::Enter, false};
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
    case 'j': return OperatorKey{OperatorAction::CursorLeft, upper};
    case 'l': return OperatorKey{OperatorAction::CursorRight, upper};
    case 'i': return OperatorKey{OperatorAction::CursorUp, upper};
    case 'k': return OperatorKey{OperatorAction::CursorDown, upper};
    case 'c': return OperatorKey{OperatorAction::CursorShow, false};
    case 'o': return OperatorKey{OperatorAction::Overlay, false};
    case 's': return OperatorKey{OperatorAction::Snapshot, false};
    case 'h':
    case '?': return OperatorKey{OperatorAction::Help, false};
    case ' ': return OperatorKey{OperatorAction::Pause, false};
    case 'n': return OperatorKey{OperatorAction::Step, false};
    default: return std::nullopt;
  }
}

OperatorKey clickAt(int column, int row) {
  OperatorKey k{OperatorAction::CursorTo, false};
  k.column = column;
  k.row = row;
  return k;
}

namespace {

int floorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// The zoom card's view on one axis: screen offset s shows memory coordinate origin + s / factor,
// centred on `half` when the pan point is the view's centre (the device's video output draws it
// so: grinnell/device/src/video.cpp); -1 off the memory without wrap.
int zoomedAxis(int s, int half, unsigned origin, unsigned factor, bool centre, bool wrap) {
  const int m = int(origin) + (centre ? floorDiv(s - half, int(factor)) : s / int(factor));
  if (wrap) return m & 0777;
  return (m < 0 || m >= int(device::MEMORY_SIZE)) ? -1 : m;
}

}  // namespace

bool memoryAtScreen(const device::Device& d, int column, int row, unsigned& element,
                    unsigned& line) {
  const int width = int(device::MEMORY_SIZE), height = d.displayedLines();
  if (column < 0 || row < 0 || column >= width || row >= height) return false;
  const int shown = height - 1 - row;  // displayed line, 0 at the bottom
  int mx = column, my = shown;
  const device::ZoomPan& z = d.zoomPan();
  if (d.config().peripheralBit(Peripheral::ZoomPan) >= 0 && z.enabled()) {
    const bool centre = d.config().panCentre;
    mx = zoomedAxis(column, width / 2, z.x(), z.factor(), centre, z.wrap());
    my = zoomedAxis(shown, height / 2, z.y(), z.factor(), centre, z.wrap());
    if (mx < 0 || my < 0) return false;
  }
  element = unsigned(mx) & 0777u;
  line = (unsigned(my) + d.registers().scroll) & 0777u;
  return true;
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
OperatorWords zoomKey(OperatorAction action, const device::Device& d, const ZoomCentre& centre) {
  const int bit = d.config().peripheralBit(Peripheral::ZoomPan);
  if (bit < 0) return {{}, "the " + d.config().name + " configuration has no zoom/pan card"};
  const unsigned c = d.zoomPan().control();
  const unsigned f = c & 3u;
  const bool on = d.zoomPan().enabled();
  switch (action) {
    case OperatorAction::ZoomIn: {
      if (on && f == zoom::X8) return {{}, "zoom is at x8 already"};
      const unsigned next = on ? f + 1u : unsigned(zoom::X2);
      if (on)
        return zoomControl(d, bit, (c & ~3u) | zoom::ZOOMON | next,
                           "zoom x" + std::to_string(1u << next));
      // The first zoom: the pan point first, so the view centres on cursor 1 (shown) or the
      // picture's middle. UNVERIFIED: this re-creation's console; the words are the card's.
      const device::Cursor& me = d.cursors().cursor(OPERATOR_CURSOR);
      const bool onCursor = d.config().peripheralBit(Peripheral::Cursors) >= 0 && me.visible;
      const unsigned cx = onCursor ? me.x : centre.element, cy = onCursor ? me.y : centre.line;
      // The view's middle shows the pan point itself (pan origin centre), or the point half a
      // view further (corner): the screen's half over the factor.
      const unsigned factor = 1u << next;
      const unsigned halfX = device::MEMORY_SIZE / 2 / factor,
                     halfY = unsigned(d.displayedLines()) / 2 / factor;
      const unsigned scroll = d.registers().scroll;
      unsigned px = cx, py = (cy - scroll) & 0777u;
      if (!d.config().panCentre) {
        // Kept on the memory (a corner point past 0 would show nothing without wrap).
        const int viewX = int(2 * halfX), viewY = int(2 * halfY);
        px = unsigned(
            std::clamp(int(px) - int(halfX), 0, std::max(0, int(device::MEMORY_SIZE) - viewX)));
        py = unsigned(
            std::clamp(int(py) - int(halfY), 0, std::max(0, int(device::MEMORY_SIZE) - viewY)));
      }
      return {
          onCard(unsigned(bit), d,
                 {enc::LPA(0), enc::LPD(px & 0777u), enc::LPD(py & 0777u),
                  enc::LPA(d.zoomPan().address()), enc::LPR(0, (c & ~3u) | zoom::ZOOMON | next)}),
          "zoom x" + std::to_string(factor) + " on " +
              (onCursor ? "cursor 1" : "the picture's middle") + " (" + std::to_string(cx) + ", " +
              std::to_string(cy) + ")"};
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
  if (key.action == OperatorAction::CursorTo) {
    // ABSMOV (bit 11): absolute element and line; shown if it was hidden.
    unsigned element = 0, line = 0;
    if (!memoryAtScreen(d, key.column, key.row, element, line)) {
      return {{},
              "the click at (" + std::to_string(key.column) + ", " + std::to_string(key.row) +
                  ") shows no memory pixel"};
    }
    unsigned visible = 0;
    for (int i = 0; i < device::Cursors::COUNT; ++i) visible |= cs.cursor(i).visible ? 1u << i : 0u;
    std::vector<Word> words{enc::LPA(2u * unsigned(OPERATOR_CURSOR)), enc::LPD(04000u | element),
                            enc::LPD(04000u | line), enc::LPA(cs.address())};
    if (!me.visible) words.push_back(enc::LPR(0, visible | (1u << OPERATOR_CURSOR)));
    return {onCard(unsigned(bit), d, std::move(words)),
            "cursor 1 at (" + std::to_string(element) + ", " + std::to_string(line) + ")"};
  }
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
  ZoomCentre centre;
  centre.line = unsigned(d.displayedLines()) / 2;
  return operatorWords(key, d, centre);
}

OperatorWords operatorWords(const OperatorKey& key, const device::Device& d,
                            const ZoomCentre& centre) {
  switch (key.action) {
    case OperatorAction::ZoomIn:
    case OperatorAction::ZoomOut:
    case OperatorAction::ZoomOff:
    case OperatorAction::CrossHair: return zoomKey(key.action, d, centre);
    case OperatorAction::PanLeft:
    case OperatorAction::PanRight:
    case OperatorAction::PanUp:
    case OperatorAction::PanDown:
    case OperatorAction::PanHome: return panKey(key, d);
    case OperatorAction::CursorLeft:
    case OperatorAction::CursorRight:
    case OperatorAction::CursorUp:
    case OperatorAction::CursorDown:
    case OperatorAction::CursorShow:
    case OperatorAction::CursorTo: return cursorKey(key, d);
    case OperatorAction::Enter: {
      const int bit = d.config().peripheralBit(Peripheral::Cursors);
      if (bit < 0) return {{}, "the " + d.config().name + " configuration has no cursor card"};
      return {{}, "ENTER pressed"};  // the button itself (Device::pressEnter), no words
    }
    case OperatorAction::Overlay: {
      const int bit = d.config().peripheralBit(Peripheral::VideoControl);
      if (bit < 0) return {{}, "the " + d.config().name + " configuration has no video control"};
      // UNVERIFIED: the video control's register 1 (see grinnell/device/src/peripherals.cpp).
      const bool show = !d.overlayShown();
      return {onCard(unsigned(bit), d, {enc::LPR(1, show ? 1u : 0u)}),
              show ? "overlay shown" : "overlay hidden"};
    }
    case OperatorAction::
        Snapshot:  // the host program writes the file (LiveView::setSnapshotHandler)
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
         "  arrows        pan: move the zoom/pan point (SPD 0200, LPA 0, LPD x, LPD y, LPA back, "
         "SPD back)\n"
         "  Shift+arrows  pan further\n"
         "  Home          pan point to the middle of the picture\n"
         "  X             zoom cross-hair on or off    (SPD 0200, LPR 0 ZCURSON, SPD back)\n"
         "                the first zoom centres on cursor 1 when shown, else on the picture's "
         "middle\n"
         "                                             (SPD 0200, LPA 0, LPD x, LPD y, LPA back, "
         "LPR 0, SPD back)\n"
         "  J L I K       move cursor 1 left, right, up, down; Shift: further\n"
         "                                             (SPD 04, LPA 2, LPD dx, LPD dy, LPA back, "
         "SPD back)\n"
         "  left click    cursor 1 to the clicked pixel, shown\n"
         "                                             (SPD 04, LPA 2, LPD 04000|x, LPD 04000|y, "
         "LPA back, SPD back)\n"
         "  C             cursor 1 shown or hidden     (SPD 04, LPR 0 visible bits, SPD back)\n"
         "  Return        the device's ENTER button (no words: the button raises the interrupt)\n"
         "  O             white overlay shown or hidden (SPD 020, LPR 1 1 or 0, SPD back)\n"
         "  Space         pause or resume the boxes' arrival (render, reproduce, replay)\n"
         "  N             while paused: exactly one more box (Shift+Right too)\n"
         "  S             snapshot: the video output to a numbered PNG in the current folder\n"
         "  H or ?        this list\n"
         "  Escape        quit (a picture not yet complete is not written)\n";
}

std::string keyLine() {
  return "keys: click or J L I K cursor 1, Return ENTER, + - 0 zoom, arrows pan, C cursor, X "
         "cross-hair, "
         "O overlay, S snapshot, H all keys, Escape quit\n";
}

}  // namespace grinnell::window
