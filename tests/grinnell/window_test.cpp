// The window under the tests' own Xvfb: what it shows is the device's video output byte for byte
// (at scale 1 and, nearest neighbour, at scale 2); a paced replay screenshotted after box k equals
// the video output after box k; the operator's keys change the picture exactly as their words
// do in a device that is sent them directly; keys wait while the byte unpacker expects data.
// Skips only when Xvfb is not installed.
#include <gtest/gtest.h>

#include <sstream>

#include <grinnell/device/device_sink.h>
#include <grinnell/trace/trace_reader.h>
#include <grinnell/trace/trace_writer.h>
#include <grinnell/window/live_view.h>

#include "device_helpers.h"
#include "xvfb_display.h"

namespace {

using namespace grinnell_test;
using grinnell::device::DeviceSink;
using grinnell::device::VideoFrame;
using grinnell::protocol::BoxMark;
using grinnell::protocol::WordBuffer;
using grinnell::window::LiveView;
using grinnell::window::OperatorAction;
using grinnell::window::OperatorKey;
using grinnell::window::Window;
using grinnell::window::WindowOptions;

// The words of a 64 x 64 box at device (x0, y0) in the box writer's form: each channel's pixels
// a pattern of the box number, so every box and every pixel differs.
void boxWords(WordBuffer& out, int index, unsigned x0, unsigned y0) {
  out.mark({index, int(x0), int(512 - 64 - y0), 64, 64});
  for (unsigned ch = 0; ch < 3; ++ch) {
    out.write(std::vector<Word>{enc::LDC(1u << ch), enc::LSM(07777), enc::LWM(lwm::Z),
                                enc::LUM(lum::EBA), enc::LEB(1), enc::LLB(1), enc::LEC(x0),
                                enc::LEA(x0), enc::LLA(y0)});
    for (unsigned y = 0; y < 64; ++y) {
      for (unsigned x = 0; x < 64; ++x) {
        out.write(enc::WID((x * (ch + 1) + y * 3 + unsigned(index) * 41 + ch * 70) & 0377u));
      }
      out.write(enc::SLU(034011));
    }
  }
}

WordBuffer sixBoxes() {
  WordBuffer b;
  for (int i = 0; i < 6; ++i) boxWords(b, i, unsigned(64 * (i % 3)), unsigned(64 * (i / 3)));
  return b;
}

class WindowTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    s_xvfb = XvfbDisplay::find();
    if (s_xvfb.empty()) return;
    s_display = new XvfbDisplay();
    if (!s_display->start(s_xvfb, s_error)) {
      delete s_display;
      s_display = nullptr;
    }
  }
  static void TearDownTestSuite() {
    delete s_display;
    s_display = nullptr;
  }
  void SetUp() override {
    if (s_xvfb.empty()) GTEST_SKIP() << "Xvfb is not installed (apt-get install xvfb xauth)";
    ASSERT_NE(s_display, nullptr) << s_error;
  }

  static std::string s_xvfb;
  static std::string s_error;
  static XvfbDisplay* s_display;
};

std::string WindowTest::s_xvfb;
std::string WindowTest::s_error;
XvfbDisplay* WindowTest::s_display = nullptr;

// The first byte where two frames differ, for a readable failure.
std::string firstDifference(const VideoFrame& a, const VideoFrame& b) {
  if (a.width != b.width || a.height != b.height) {
    return std::to_string(a.width) + "x" + std::to_string(a.height) + " against " +
           std::to_string(b.width) + "x" + std::to_string(b.height);
  }
  for (std::size_t i = 0; i < a.rgb.size(); ++i) {
    if (a.rgb[i] != b.rgb[i]) {
      const std::size_t p = i / 3;
      return "pixel (" + std::to_string(p % std::size_t(a.width)) + ", " +
             std::to_string(p / std::size_t(a.width)) + ") channel " + std::to_string(i % 3) +
             ": " + std::to_string(a.rgb[i]) + " against " + std::to_string(b.rgb[i]);
    }
  }
  return "";
}

TEST_F(WindowTest, ShowsTheVideoOutputByteForByte) {
  Device d;
  const WordBuffer b = sixBoxes();
  d.execute(b.words);
  run(d, {enc::LDC(010), enc::LEA(100), enc::LLA(30), enc::WID(1)});  // one overlay pixel
  const VideoFrame frame = d.video();
  std::string error;
  std::unique_ptr<Window> w = Window::open(frame.width, frame.height, {}, error);
  ASSERT_TRUE(w) << error;
  w->present(frame);
  const VideoFrame shot = w->screenshot();
  EXPECT_EQ(firstDifference(shot, frame), "");
  EXPECT_TRUE(shot.rgb == frame.rgb);
}

TEST_F(WindowTest, ScaleTwoIsNearestNeighbour) {
  Device d;
  d.execute(sixBoxes().words);
  const VideoFrame frame = d.video();
  std::string error;
  WindowOptions o;
  o.scale = 2;
  std::unique_ptr<Window> w = Window::open(frame.width, frame.height, o, error);
  ASSERT_TRUE(w) << error;
  w->present(frame);
  const VideoFrame shot = w->screenshot();
  ASSERT_EQ(shot.width, 1024);
  ASSERT_EQ(shot.height, 1024);
  VideoFrame expected = shot;
  for (int r = 0; r < 1024; ++r) {
    for (int c = 0; c < 1024; ++c) {
      const std::uint8_t* src = frame.pixel(c / 2, r / 2);
      std::copy(src, src + 3, expected.rgb.begin() + std::ptrdiff_t(3 * (r * 1024 + c)));
    }
  }
  EXPECT_EQ(firstDifference(shot, expected), "");
}

// A replay sink as `gmr27 replay --window --pace` wires it: the device executes the words; at
// each box mark the view waits out the pace (serving the window) and shows the picture.
class PacedView : public DeviceSink {
 public:
  PacedView(Device& d, LiveView& view, double pace) : DeviceSink(d), m_view(view), m_pace(pace) {}
  void mark(const BoxMark& box) override {
    if (box.index > 0) m_view.waitFor(m_pace);
    m_view.show();
    if (onBox) onBox(box);
  }
  std::function<void(const BoxMark&)> onBox;

 private:
  LiveView& m_view;
  double m_pace;
};

TEST_F(WindowTest, APacedReplayAfterBoxKShowsTheVideoOutputAfterBoxK) {
  const WordBuffer boxes = sixBoxes();
  std::ostringstream trace;
  {
    grinnell::trace::TraceHeader h;
    h.config = "default";
    h.width = 192;
    h.height = 128;
    grinnell::trace::TraceWriter writer(trace, h);
    std::size_t at = 0;
    for (const WordBuffer::Mark& m : boxes.marks) {
      writer.write(std::span<const Word>(boxes.words.data() + at, m.wordOffset - at));
      writer.mark(m.box);
      at = m.wordOffset;
    }
    writer.write(std::span<const Word>(boxes.words.data() + at, boxes.words.size() - at));
    std::string error;
    ASSERT_TRUE(writer.finish(error)) << error;
  }
  Device d;
  std::ostringstream console;
  std::string error;
  std::unique_ptr<LiveView> view = LiveView::open(d, {}, console, error);
  ASSERT_TRUE(view) << error;
  PacedView sink(d, *view, 0.01);
  std::vector<VideoFrame> shots;
  sink.onBox = [&](const BoxMark&) { shots.push_back(view->window().screenshot()); };
  const grinnell::trace::TraceReadResult r = grinnell::trace::readTrace(trace.str(), sink);
  ASSERT_TRUE(r.ok) << r.error;
  view->show();
  shots.push_back(view->window().screenshot());
  ASSERT_EQ(shots.size(), 7u);
  // After box k (k = 0..5) is at the mark of box k + 1, or the end: compare with a device that
  // executed exactly the words of boxes 0..k.
  for (std::size_t k = 0; k < 6; ++k) {
    Device ref;
    const std::size_t end =
        k + 1 < boxes.marks.size() ? boxes.marks[k + 1].wordOffset : boxes.words.size();
    ref.execute(std::span<const Word>(boxes.words.data(), end));
    EXPECT_EQ(firstDifference(shots[k + 1], ref.video()), "") << "after box " << k;
  }
  // Before box 0 the device was black; each box changes the picture.
  EXPECT_EQ(firstDifference(shots[0], Device().video()), "");
  for (std::size_t k = 0; k + 1 < shots.size(); ++k)
    EXPECT_NE(firstDifference(shots[k], shots[k + 1]), "");
}

// What the first zoom key prints: its words, disassembled.
const char* const ZOOM_ECHO =
    "zoom x2 on the picture's middle (96, 64): SPD 0200 LPA 0 LPD 0140 LPD 0100 LPA 0 LPR 0 011 "
    "SPD 0\n";

// Presses a key in the view and screenshots the result; the reference device gets the words the
// documentation gives for that key, directly.
VideoFrame afterKey(LiveView& view, OperatorKey key) {
  view.press(key);
  view.service(false);
  view.show();
  return view.window().screenshot();
}

TEST_F(WindowTest, AZoomKeyChangesThePictureExactlyAsTheZoomWordsDo) {
  Device d;
  d.execute(sixBoxes().words);
  Device ref = d;
  std::ostringstream console;
  std::string error;
  std::unique_ptr<LiveView> view = LiveView::open(d, {}, console, error);
  ASSERT_TRUE(view) << error;
  const VideoFrame before = view->window().screenshot();
  EXPECT_EQ(firstDifference(before, ref.video()), "");

  // The first zoom centres on the picture's middle (cursor 1 is hidden; the six boxes are a
  // 192 x 128 picture): the pan point, then x2.
  view->setPictureCentre({96, 64});
  console.str("");
  const VideoFrame zoomed = afterKey(*view, {OperatorAction::ZoomIn, false});
  run(ref, {enc::SPD(spd::ZOOM), enc::LPA(0), enc::LPD(96), enc::LPD(64), enc::LPA(0),
            enc::LPR(0, 011), enc::SPD(0)});  // ZOOMON | x2
  EXPECT_EQ(firstDifference(zoomed, ref.video()), "");
  EXPECT_NE(firstDifference(zoomed, before), "");
  EXPECT_EQ(console.str(), ZOOM_ECHO);

  // Pan the x2 view right: the point moves 32 / 2 = 16 elements.
  const VideoFrame panned = afterKey(*view, {OperatorAction::PanRight, false});
  run(ref,
      {enc::SPD(spd::ZOOM), enc::LPA(0), enc::LPD(112), enc::LPD(64), enc::LPA(0), enc::SPD(0)});
  EXPECT_EQ(firstDifference(panned, ref.video()), "");
  EXPECT_NE(firstDifference(panned, zoomed), "");

  // The cross-hair, cursor 1 shown and moved, the overlay hidden: each as its words.
  afterKey(*view, {OperatorAction::CrossHair, false});
  afterKey(*view, {OperatorAction::CursorShow, false});
  const VideoFrame last = afterKey(*view, {OperatorAction::CursorRight, true});
  run(ref, {enc::SPD(spd::ZOOM), enc::LPR(0, 051), enc::SPD(0), enc::SPD(spd::CURSOR),
            enc::LPR(0, 2), enc::SPD(0), enc::SPD(spd::CURSOR), enc::LPA(2), enc::LPD(16),
            enc::LPD(0), enc::LPA(0), enc::SPD(0)});
  EXPECT_EQ(firstDifference(last, ref.video()), "");
  EXPECT_EQ(view->keyWords().size(), 7u + 6u + 3u + 3u + 6u);
}

TEST_F(WindowTest, KeysWaitWhileTheUnpackerExpectsData) {
  Device d;
  std::ostringstream console;
  std::string error;
  std::unique_ptr<LiveView> view = LiveView::open(d, {}, console, error);
  ASSERT_TRUE(view) << error;
  // The host starts a 2-word image-byte transfer (low byte first) and has sent one word of it.
  run(d, {enc::LDC(1), enc::LUM(lum::EBA), enc::LEB(1), enc::SPD(spd::UNPACK), Word(0141002),
          Word(0x0102)});
  console.str("");
  view->press({OperatorAction::ZoomIn, false});
  view->service(true);
  EXPECT_TRUE(view->keyWords().empty());
  EXPECT_EQ(console.str(), "key waits: the byte unpacker expects more data words\n");
  run(d, {Word(0x0304)});
  view->service(true);
  EXPECT_EQ(view->keyWords(),
            (std::vector<Word>{0120200, 0130000, 0150400, 0150400, 0130000, 0140011, 0121000}));
  EXPECT_TRUE(d.zoomPan().enabled());
  // The host's bytes 2, 1, 4, 3 landed at elements 0-3, none of the key's words among them.
  EXPECT_EQ(px(d, 0, 0, 0), 2u);
  EXPECT_EQ(px(d, 0, 1, 0), 1u);
  EXPECT_EQ(px(d, 0, 2, 0), 4u);
  EXPECT_EQ(px(d, 0, 3, 0), 3u);
}

// Events until the window has the framebuffer size asked for (the window system's answer to a
// resize arrives as an event); false if it never comes.
bool resizedTo(Window& w, int width, int height) {
  w.resize(width, height);
  for (int i = 0; i < 2000; ++i) {
    w.waitEvents(0.01);
    int fw = 0, fh = 0;
    const VideoFrame shot = w.screenshot();
    fw = shot.width;
    fh = shot.height;
    if (fw == width && fh == height) return true;
  }
  return false;
}

// The expected window: black, with the frame at (left, top) enlarged `scale` times.
VideoFrame placed(const VideoFrame& frame, int width, int height, int left, int top, int scale) {
  VideoFrame out;
  out.width = width;
  out.height = height;
  out.rgb.assign(std::size_t(width) * std::size_t(height) * 3, 0);
  for (int r = 0; r < frame.height * scale; ++r) {
    for (int c = 0; c < frame.width * scale; ++c) {
      const std::uint8_t* src = frame.pixel(c / scale, r / scale);
      std::copy(src, src + 3, out.rgb.begin() + std::ptrdiff_t(3 * ((top + r) * width + left + c)));
    }
  }
  return out;
}

TEST_F(WindowTest, AResizedWindowCentresThePictureAtTheLargestWholeScale) {
  Device d;
  d.execute(sixBoxes().words);
  const VideoFrame frame = d.video();
  std::string error;
  std::unique_ptr<Window> w = Window::open(frame.width, frame.height, {}, error);
  ASSERT_TRUE(w) << error;
  w->present(frame);
  // 1100 x 700: x1 fits (x2 would need 1024 lines), centred at (294, 94).
  ASSERT_TRUE(resizedTo(*w, 1100, 700));
  EXPECT_EQ(w->scale(), 1);
  EXPECT_EQ(firstDifference(w->screenshot(), placed(frame, 1100, 700, 294, 94, 1)), "");
  int column = -1, row = -1;
  EXPECT_TRUE(w->frameAt(294 + 10.5, 94 + 20.5, column, row));
  EXPECT_EQ(column, 10);
  EXPECT_EQ(row, 20);
  EXPECT_FALSE(w->frameAt(293.5, 100, column, row));  // the black border is off the frame
  // 1200 x 1090: x2 fits, centred at (88, 33).
  ASSERT_TRUE(resizedTo(*w, 1200, 1090));
  EXPECT_EQ(w->scale(), 2);
  EXPECT_EQ(firstDifference(w->screenshot(), placed(frame, 1200, 1090, 88, 33, 2)), "");
  EXPECT_TRUE(w->frameAt(88 + 2 * 300 + 1, 33 + 2 * 7, column, row));
  EXPECT_EQ(column, 300);
  EXPECT_EQ(row, 7);
  // Smaller than the frame: x1 at the top-left, the rest cut off.
  EXPECT_EQ(grinnell::window::placeFrame(512, 512, 300, 200).scale, 1);
}

TEST_F(WindowTest, TheTitleFollowsTheState) {
  Device d;
  std::ostringstream console;
  std::string error;
  std::unique_ptr<LiveView> view = LiveView::open(d, {}, console, error);
  ASSERT_TRUE(view) << error;
  view->setName("fig07", 64);
  EXPECT_EQ(view->window().title(), "fig07");
  grinnell::window::LiveViewSink sink(*view);
  WordBuffer b = sixBoxes();
  std::size_t at = 0;
  for (std::size_t k = 0; k < 2; ++k) {
    sink.write(std::span<const Word>(b.words.data() + at, b.marks[k].wordOffset - at));
    sink.mark(b.marks[k].box);
    at = b.marks[k].wordOffset;
  }
  EXPECT_EQ(view->window().title(), "fig07 - box 2/64");
  view->setPaused(true);
  EXPECT_EQ(view->window().title(), "fig07 - paused");
  view->setName("fig08", 16);  // the next figure of a run paused between figures
  EXPECT_EQ(view->window().title(), "fig08 - paused");
  view->setPaused(false);
  EXPECT_EQ(view->window().title(), "fig08");
  sink.mark(b.marks[2].box);
  EXPECT_EQ(view->window().title(), "fig08 - box 1/16");
  view->setPaused(true);
  view->done();
  EXPECT_EQ(view->window().title(), "fig08 - done");
}

TEST_F(WindowTest, SnapshotIsTheVideoOutputAfterTheKeysBeforeIt) {
  Device d;
  d.execute(sixBoxes().words);
  std::ostringstream console;
  std::string error;
  WindowOptions o;
  o.scale = 2;
  std::unique_ptr<LiveView> view = LiveView::open(d, o, console, error);
  ASSERT_TRUE(view) << error;
  VideoFrame kept;
  view->setSnapshotHandler([&](const VideoFrame& f) {
    kept = f;
    return std::string("kept");
  });
  Device ref = d;
  view->press({OperatorAction::Overlay, false});
  view->press({OperatorAction::Snapshot, false});
  view->service(false);
  run(ref, {enc::SPD(spd::VCNTRL), enc::LPR(1, 0), enc::SPD(0)});
  // The device's frame (512 x 512, not the x2 window), with the overlay key's words applied.
  EXPECT_EQ(firstDifference(kept, ref.video()), "");
  // The overlay key's 3 words are not the host's.
  EXPECT_NE(
      console.str().find("kept, after " + std::to_string(d.counters().words - 3) + " host words\n"),
      std::string::npos)
      << console.str();
}

TEST_F(WindowTest, EnterPressesTheDevicesButton) {
  Device d;
  std::ostringstream console;
  std::string error;
  std::unique_ptr<LiveView> view = LiveView::open(d, {}, console, error);
  ASSERT_TRUE(view) << error;
  view->press(grinnell::window::clickAt(40, 500));
  view->press({OperatorAction::Enter, false});
  view->service(false);
  EXPECT_TRUE(d.interruptPending());
  EXPECT_TRUE(d.cursors().enterFlag());
  EXPECT_EQ(d.cursors().cursor(1).x, 40u);
  EXPECT_EQ(d.cursors().cursor(1).y, 11u);
  EXPECT_NE(console.str().find("cursor 1 at (40, 11): SPD 04 LPA 02 LPD 04050 LPD 04013"),
            std::string::npos)
      << console.str();
  EXPECT_NE(console.str().find("ENTER pressed\n"), std::string::npos) << console.str();
}

TEST_F(WindowTest, WithNoDisplayTheErrorSaysWhatToDo) {
  const std::string saved = std::getenv("DISPLAY");
  ::unsetenv("DISPLAY");
  std::string error;
  EXPECT_FALSE(Window::open(512, 512, {}, error));
  ::setenv("DISPLAY", saved.c_str(), 1);
  EXPECT_NE(error.find("no display (DISPLAY is not set)"), std::string::npos) << error;
  EXPECT_NE(error.find("use -o FILE"), std::string::npos) << error;
}

}  // namespace
