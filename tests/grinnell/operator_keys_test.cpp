// The operator's keys as command words, with no window: each key's words written out in octal
// (docs/live.md's table), what they do to the device, and that SPD and the cards' address
// registers are left as the host set them.
#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <grinnell/window/operator_keys.h>

#include "device_helpers.h"

namespace {

using namespace grinnell_test;
using grinnell::window::keyForChar;
using grinnell::window::keyForCode;
using grinnell::window::keyLine;
using grinnell::window::keyList;
using grinnell::window::OperatorAction;
using grinnell::window::OperatorKey;
using grinnell::window::operatorWords;
using Words = std::vector<Word>;

Words press(Device& d, OperatorAction a, bool far = false) {
  const auto w = operatorWords(OperatorKey{a, far}, d);
  d.execute(w.words);
  return w.words;
}

TEST(OperatorKeys, ZoomStepsThroughTheZoomPanCard) {
  Device d;
  // The first zoom sets the pan point to the picture's middle (cursor 1 is hidden), then zooms.
  EXPECT_EQ(press(d, OperatorAction::ZoomIn),
            (Words{0120200, 0130000, 0150400, 0150400, 0130000, 0140011, 0120000}));
  EXPECT_TRUE(d.zoomPan().enabled());
  EXPECT_EQ(d.zoomPan().factor(), 2u);
  EXPECT_EQ(press(d, OperatorAction::ZoomIn), (Words{0120200, 0140012, 0120000}));
  EXPECT_EQ(press(d, OperatorAction::ZoomIn), (Words{0120200, 0140013, 0120000}));
  EXPECT_EQ(d.zoomPan().factor(), 8u);
  EXPECT_TRUE(press(d, OperatorAction::ZoomIn).empty());  // x8 is the largest
  EXPECT_EQ(press(d, OperatorAction::ZoomOut), (Words{0120200, 0140012, 0120000}));
  EXPECT_EQ(press(d, OperatorAction::ZoomOut), (Words{0120200, 0140011, 0120000}));
  EXPECT_EQ(press(d, OperatorAction::ZoomOut),
            (Words{0120200, 0140000, 0120000}));  // below x2: off
  EXPECT_FALSE(d.zoomPan().enabled());
  EXPECT_TRUE(press(d, OperatorAction::ZoomOut).empty());
  // The cross-hair and wrap bits are kept by the zoom keys.
  EXPECT_EQ(press(d, OperatorAction::CrossHair), (Words{0120200, 0140040, 0120000}));
  EXPECT_EQ(press(d, OperatorAction::ZoomIn),
            (Words{0120200, 0130000, 0150400, 0150400, 0130000, 0140051, 0120000}));
  EXPECT_EQ(press(d, OperatorAction::ZoomOff), (Words{0120200, 0140040, 0120000}));
  EXPECT_TRUE(d.zoomPan().cursorOn());
  EXPECT_EQ(d.counters().totalEvents(), 0u);
}

TEST(OperatorKeys, PanMovesThePointAndRestoresTheCardsAddress) {
  Device d;
  // The host left SPD at the unpacker and the card's address at y (1).
  run(d, {enc::SPD(spd::ZOOM), enc::LPA(1), enc::SPD(spd::UNPACK)});
  EXPECT_EQ(press(d, OperatorAction::PanRight),
            (Words{0120200, 0130000, 0150040, 0150000, 0130001, 0121000}));
  EXPECT_EQ(d.zoomPan().x(), 32u);
  EXPECT_EQ(d.zoomPan().address(), 1u);
  EXPECT_EQ(d.registers().SPD, spd::UNPACK);
  EXPECT_EQ(press(d, OperatorAction::PanDown),
            (Words{0120200, 0130000, 0150040, 0150740, 0130001, 0121000}));
  EXPECT_EQ(d.zoomPan().y(), 512u - 32u);
  // At x4 a step is 32 / 4 = 8 memory pixels; Shift: 256 / 4 = 64.
  run(d, {enc::SPD(spd::ZOOM), enc::LPR(0, 012), enc::SPD(0)});
  press(d, OperatorAction::PanLeft);
  EXPECT_EQ(d.zoomPan().x(), 24u);
  press(d, OperatorAction::PanUp, true);
  EXPECT_EQ(d.zoomPan().y(), (480u + 64u) & 0777u);
  EXPECT_EQ(press(d, OperatorAction::PanHome),
            (Words{0120200, 0130000, 0150400, 0150400, 0130001, 0120000}));
  EXPECT_EQ(d.counters().totalEvents(), 0u);
}

TEST(OperatorKeys, CursorOneMovesThroughTheCursorCard) {
  Device d;
  EXPECT_EQ(press(d, OperatorAction::CursorShow), (Words{0120004, 0140002, 0120000}));
  EXPECT_TRUE(d.cursors().cursor(1).visible);
  EXPECT_EQ(press(d, OperatorAction::CursorRight),
            (Words{0120004, 0130002, 0150001, 0150000, 0130000, 0120000}));
  EXPECT_EQ(press(d, OperatorAction::CursorUp, true),
            (Words{0120004, 0130002, 0150000, 0150020, 0130000, 0120000}));
  EXPECT_EQ(d.cursors().cursor(1).x, 1u);
  EXPECT_EQ(d.cursors().cursor(1).y, 16u);
  // Left from 0 is the 9-bit -1: the cursor wraps to 511.
  press(d, OperatorAction::CursorLeft);
  press(d, OperatorAction::CursorLeft);
  EXPECT_EQ(d.cursors().cursor(1).x, 511u);
  EXPECT_EQ(d.cursors().address(), 0u);
  // Cursor 0, shown by the host, stays shown when the key hides cursor 1.
  run(d, {enc::SPD(spd::CURSOR), enc::LPR(0, 3), enc::SPD(0)});
  EXPECT_EQ(press(d, OperatorAction::CursorShow), (Words{0120004, 0140001, 0120000}));
  EXPECT_TRUE(d.cursors().cursor(0).visible);
  EXPECT_FALSE(d.cursors().cursor(1).visible);
  EXPECT_EQ(d.counters().totalEvents(), 0u);
}

TEST(OperatorKeys, OverlayThroughTheVideoControl) {
  Device d;
  run(d, {enc::LDC(010), enc::WID(1)});
  EXPECT_EQ(d.video().pixel(0, 511)[0], 255);
  EXPECT_EQ(press(d, OperatorAction::Overlay), (Words{0120020, 0141000, 0120000}));
  EXPECT_FALSE(d.overlayShown());
  EXPECT_EQ(d.video().pixel(0, 511)[0], 0);
  EXPECT_EQ(press(d, OperatorAction::Overlay), (Words{0120020, 0141001, 0120000}));
  EXPECT_EQ(d.video().pixel(0, 511)[0], 255);
}

TEST(OperatorKeys, TheMarylandUnitHasNoZoomCard) {
  Device d(Config::maryland());
  const auto w = operatorWords(OperatorKey{OperatorAction::ZoomIn, false}, d);
  EXPECT_TRUE(w.words.empty());
  EXPECT_EQ(w.what, "the maryland configuration has no zoom/pan card");
  // Its cursor card and video control are there.
  EXPECT_FALSE(operatorWords(OperatorKey{OperatorAction::CursorShow, false}, d).words.empty());
  EXPECT_FALSE(operatorWords(OperatorKey{OperatorAction::Overlay, false}, d).words.empty());
}

TEST(OperatorKeys, KeysAndCharacters) {
  EXPECT_EQ(keyForChar('+')->action, OperatorAction::ZoomIn);
  EXPECT_EQ(keyForChar('=')->action, OperatorAction::ZoomIn);
  EXPECT_EQ(keyForChar('-')->action, OperatorAction::ZoomOut);
  EXPECT_EQ(keyForChar('0')->action, OperatorAction::ZoomOff);
  EXPECT_EQ(keyForChar('?')->action, OperatorAction::Help);
  EXPECT_EQ(keyForChar('h')->action, OperatorAction::Help);
  EXPECT_EQ(keyForChar('o')->action, OperatorAction::Overlay);
  EXPECT_EQ(keyForChar('l')->action, OperatorAction::CursorRight);
  EXPECT_EQ(keyForChar('j')->action, OperatorAction::CursorLeft);
  EXPECT_EQ(keyForChar('i')->action, OperatorAction::CursorUp);
  EXPECT_EQ(keyForChar('k')->action, OperatorAction::CursorDown);
  EXPECT_TRUE(keyForChar('L')->far);
  EXPECT_FALSE(keyForChar('l')->far);
  EXPECT_EQ(keyForChar('s')->action, OperatorAction::Snapshot);
  EXPECT_EQ(keyForChar('S')->action, OperatorAction::Snapshot);
  EXPECT_EQ(keyForCode(GLFW_KEY_ENTER, 0)->action, OperatorAction::Enter);
  EXPECT_EQ(keyForCode(GLFW_KEY_KP_ENTER, 0)->action, OperatorAction::Enter);
  EXPECT_FALSE(keyForChar('q'));
  EXPECT_EQ(keyForCode(GLFW_KEY_ESCAPE, 0)->action, OperatorAction::Quit);
  EXPECT_EQ(keyForCode(GLFW_KEY_LEFT, GLFW_MOD_SHIFT)->action, OperatorAction::PanLeft);
  EXPECT_TRUE(keyForCode(GLFW_KEY_LEFT, GLFW_MOD_SHIFT)->far);
  EXPECT_FALSE(keyForCode(GLFW_KEY_A, 0));  // letters arrive as characters
  EXPECT_NE(keyList().find("Escape        quit"), std::string::npos);
  // The run keys send no words; the live view gives them to the run's gate.
  EXPECT_EQ(keyForChar(' ')->action, OperatorAction::Pause);
  EXPECT_EQ(keyForChar('n')->action, OperatorAction::Step);
  EXPECT_EQ(keyForChar('N')->action, OperatorAction::Step);
  grinnell::device::Device device;
  EXPECT_TRUE(operatorWords(*keyForChar(' '), device).words.empty());
  EXPECT_NE(keyList().find("Space         pause or resume"), std::string::npos);
  EXPECT_NE(keyList().find("left click"), std::string::npos);
  EXPECT_NE(keyLine().find("Return ENTER"), std::string::npos);
}

// The first zoom from off centres the view on cursor 1 when it is shown: the middle of the
// video output then shows cursor 1's memory pixel (pan origin centre, and corner).
TEST(OperatorKeys, FirstZoomCentresOnCursorOne) {
  for (const bool centre : {true, false}) {
    Config config = Config::standard();
    config.panCentre = centre;
    Device d(config);
    run(d, {enc::SPD(spd::CURSOR), enc::LPA(2), enc::LPD(04000 | 200), enc::LPD(04000 | 300),
            enc::LPR(0, 2), enc::SPD(0)});
    const auto w = operatorWords(OperatorKey{OperatorAction::ZoomIn, false}, d);
    EXPECT_NE(w.what.find("on cursor 1 (200, 300)"), std::string::npos) << w.what;
    d.execute(w.words);
    ASSERT_EQ(d.zoomPan().factor(), 2u);
    unsigned element = 0, line = 0;
    ASSERT_TRUE(grinnell::window::memoryAtScreen(d, 256, 511 - 256, element, line));
    EXPECT_EQ(element, 200u) << "pan origin centre: " << centre;
    EXPECT_EQ(line, 300u) << "pan origin centre: " << centre;
    // Later zooms keep the pan point.
    const auto next = operatorWords(OperatorKey{OperatorAction::ZoomIn, false}, d);
    EXPECT_EQ(next.words.size(), 3u);
  }
  // Hidden cursor: the picture's middle the host named.
  Device d;
  grinnell::window::ZoomCentre middle{32, 24};
  const auto w = operatorWords(OperatorKey{OperatorAction::ZoomIn, false}, d, middle);
  d.execute(w.words);
  unsigned element = 0, line = 0;
  ASSERT_TRUE(grinnell::window::memoryAtScreen(d, 256, 511 - 256, element, line));
  EXPECT_EQ(element, 32u);
  EXPECT_EQ(line, 24u);
}

// A click moves cursor 1 to the memory pixel shown there, absolutely (ABSMOV), and shows it;
// through a zoom, a pan and a scroll the pixel is the one the video output draws there.
TEST(OperatorKeys, ClickMovesCursorOneAbsolutely) {
  Device d;
  run(d, {enc::SPD(spd::CURSOR), enc::LPR(4, 2), enc::LPA(5),
          enc::SPD(spd::UNPACK)});  // cursor 1 white
  const auto w = operatorWords(grinnell::window::clickAt(10, 500), d);
  EXPECT_EQ(w.words, (Words{0120004, 0130002, 0154012, 0154013, 0130005, 0140002, 0121000}));
  EXPECT_EQ(w.what, "cursor 1 at (10, 11)");
  d.execute(w.words);
  EXPECT_EQ(d.cursors().cursor(1).x, 10u);
  EXPECT_EQ(d.cursors().cursor(1).y, 11u);
  EXPECT_TRUE(d.cursors().cursor(1).visible);
  EXPECT_EQ(d.cursors().address(), 5u);
  EXPECT_EQ(d.registers().SPD, spd::UNPACK);
  // Shown already: no visible word.
  EXPECT_EQ(operatorWords(grinnell::window::clickAt(0, 511), d).words.size(), 6u);
  // Zoom x4 on the pan point (200, 100): screen column 256 + 4k shows element 200 + k.
  run(d, {enc::SPD(spd::ZOOM), enc::LPA(0), enc::LPD(200), enc::LPD(100), enc::LPR(0, 012),
          enc::SPD(0)});
  for (const int k : {-3, 0, 5}) {
    d.execute(
        operatorWords(grinnell::window::clickAt(256 + 4 * k + 3, 511 - (256 + 4 * k)), d).words);
    EXPECT_EQ(d.cursors().cursor(1).x, unsigned(200 + k));
    EXPECT_EQ(d.cursors().cursor(1).y, unsigned(100 + k));
    // The video output draws cursor 1's white cross at that pixel's middle.
    const auto frame = d.video();
    const std::uint8_t* p = frame.pixel(256 + 4 * k + 2, 511 - (256 + 4 * k) - 2);
    EXPECT_EQ(p[0] + p[1] + p[2], 3 * 255);
  }
  // Off the memory without wrap: nothing sent.
  run(d, {enc::SPD(spd::ZOOM), enc::LPA(0), enc::LPD(0), enc::LPD(0), enc::SPD(0)});
  const auto off = operatorWords(grinnell::window::clickAt(0, 0), d);
  EXPECT_TRUE(off.words.empty());
  EXPECT_NE(off.what.find("shows no memory pixel"), std::string::npos);
  EXPECT_EQ(d.counters().totalEvents(), 0u);
}

}  // namespace
