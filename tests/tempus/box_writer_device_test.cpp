// The box writer through the device, in memory: the video output is the direct path's image
// byte for byte, each box's words write exactly its own pixels, the Maryland configuration shows
// 16 levels per channel, the colour maps and the byte unpacker do what docs/box-writer.md says.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include <grinnell/device/device.h>
#include <grinnell/protocol/word.h>
#include <tempus/box_writer.h>
#include <tempus/encode8.h>

#include "box_writer_helpers.h"

namespace tempus {
namespace {

using grinnell::device::Device;
using grinnell::protocol::Word;
using testing::DeviceRender;
using testing::loadTestScene;
using testing::renderThroughDevice;

const Scene& room() {
  static const Scene scene = loadTestScene("colour_room.surf");
  return scene;
}

TEST(BoxWriterDevice, VideoOutputIsTheDirectImage) {
  const DeviceRender r = renderThroughDevice(room(), {});
  ASSERT_EQ(r.video.size(), std::size_t(160 * 120 * 3));
  EXPECT_EQ(r.video, r.direct);
  EXPECT_EQ(r.counters.totalEvents(), 0u);
  // The picture is not trivially black: several hundred distinct codes.
  EXPECT_GT(std::set<std::uint8_t>(r.direct.begin(), r.direct.end()).size(), 100u);
}

TEST(BoxWriterDevice, SameWordsForAnyThreadCountAndOrderGivesSamePicture) {
  const DeviceRender one = renderThroughDevice(room(), {}, 1);
  const DeviceRender two = renderThroughDevice(room(), {}, 2);
  EXPECT_EQ(one.words.words, two.words.words);
  const DeviceRender up = renderThroughDevice(room(), {}, 2, BoxOrder::BottomUp);
  const DeviceRender out = renderThroughDevice(room(), {}, 1, BoxOrder::CentreOut);
  EXPECT_EQ(up.video, one.video);
  EXPECT_EQ(out.video, one.video);
}

TEST(BoxWriterDevice, WholeFrameInOneBoxGivesTheSamePicture) {
  SceneOverrides big;
  big.boxSize = 512;
  const DeviceRender whole = renderThroughDevice(loadTestScene("colour_room.surf", big), {});
  EXPECT_EQ(whole.words.marks.size(), 1u);
  EXPECT_EQ(whole.video, renderThroughDevice(room(), {}).video);
}

// Every pixel of every channel plane, as a copy.
std::vector<std::uint8_t> planes(const Device& d) {
  std::vector<std::uint8_t> all;
  for (int ch = 0; ch < d.memory().channelCount(); ++ch) {
    const auto p = d.memory().plane(ch);
    all.insert(all.end(), p.begin(), p.end());
  }
  return all;
}

// Fills every channel of the whole memory with `value` (a 512 x 512 rectangle, LSM = value).
void fillMemory(Device& d, unsigned value) {
  const std::vector<Word> fill = {
      0100017, Word(010000 | value), 024040, 026000, 044000, 064000, 050777, 072777};
  d.execute(std::span<const Word>(fill));
}

void checkBoxesWriteOnlyTheirPixels(DeviceLayout layout) {
  BoxWriterOptions o;
  o.layout = layout;
  const DeviceRender r = renderThroughDevice(room(), o);
  const auto& words = r.words.words;
  const auto& marks = r.words.marks;
  ASSERT_EQ(marks.size(), r.order.size());
  for (std::size_t k = 0; k < marks.size(); ++k) {
    const std::size_t begin = marks[k].wordOffset;
    const std::size_t end = k + 1 < marks.size() ? marks[k + 1].wordOffset : words.size();
    const PixelRect& rect = r.order[k].rect;
    // The box's device rectangle: elements x0..x1-1, lines H-y1 .. H-1-y0.
    const int e0 = rect.x0, e1 = rect.x1, l0 = r.height - rect.y1, l1 = r.height - rect.y0;
    std::vector<bool> changed(512 * 512, false);
    // Over a memory of all zeros and one of all ones, every pixel the box writes changes in one
    // of the two (no code equals both), so the union of the changes is exactly what it writes.
    for (unsigned sentinel : {0u, 07777u}) {
      Device d(testing::configFor(layout));
      d.setStrict(true);
      fillMemory(d, sentinel);
      const std::vector<std::uint8_t> before = planes(d);
      d.execute(std::span<const Word>(words.data() + begin, end - begin));
      ASSERT_FALSE(d.halted());
      const std::vector<std::uint8_t> after = planes(d);
      for (std::size_t i = 0; i < before.size(); ++i) {
        if (before[i] != after[i]) changed[i % (512 * 512)] = true;
      }
    }
    int outside = 0, missed = 0;
    for (int line = 0; line < 512; ++line) {
      for (int e = 0; e < 512; ++e) {
        const bool in = e >= e0 && e < e1 && line >= l0 && line < l1;
        const bool c = changed[std::size_t(line) * 512 + std::size_t(e)];
        outside += c && !in;
        missed += in && !c;
      }
    }
    EXPECT_EQ(outside, 0) << "box " << r.order[k].index << " wrote pixels outside its rectangle";
    EXPECT_EQ(missed, 0) << "box " << r.order[k].index << " left pixels of its rectangle unwritten";
  }
}

TEST(BoxWriterDevice, EachBoxWritesExactlyItsOwnPixels) {
  checkBoxesWriteOnlyTheirPixels(DeviceLayout::Default);
}
TEST(BoxWriterDevice, EachMarylandBoxWritesExactlyItsOwnPixels) {
  checkBoxesWriteOnlyTheirPixels(DeviceLayout::Maryland);
}

TEST(BoxWriterDevice, MarylandShowsSixteenLevelsPerChannel) {
  BoxWriterOptions o;
  o.layout = DeviceLayout::Maryland;
  const DeviceRender m = renderThroughDevice(room(), o);
  ASSERT_EQ(m.video.size(), m.direct.size());
  std::set<std::uint8_t> levels;
  for (std::size_t i = 0; i < m.video.size(); ++i) {
    // A 4-bit level n shows as 17 n: the top four bits of the code the direct path wrote.
    ASSERT_EQ(m.video[i], std::uint8_t((m.direct[i] >> 4) * 17)) << "byte " << i;
    levels.insert(m.video[i]);
  }
  EXPECT_LE(levels.size(), 16u);
  EXPECT_GE(levels.size(), 8u);
  EXPECT_EQ(m.counters.totalEvents(), 0u);
}

TEST(BoxWriterDevice, InvertedMapsShowTheComplement) {
  for (DeviceLayout layout : {DeviceLayout::Default, DeviceLayout::Maryland}) {
    BoxWriterOptions o;
    o.layout = layout;
    const DeviceRender plain = renderThroughDevice(room(), o);
    o.colourMap = ColourMapKind::Invert;
    const DeviceRender inv = renderThroughDevice(room(), o);
    ASSERT_EQ(plain.video.size(), inv.video.size());
    for (std::size_t i = 0; i < plain.video.size(); ++i) {
      ASSERT_EQ(inv.video[i], 255 - plain.video[i]) << deviceLayoutName(layout) << " byte " << i;
    }
  }
}

TEST(BoxWriterDevice, GammaMapsShowTheCorrectedCodes) {
  BoxWriterOptions o;
  o.colourMap = ColourMapKind::Gamma;
  const DeviceRender g = renderThroughDevice(room(), o);
  for (std::size_t i = 0; i < g.video.size(); ++i) {
    ASSERT_EQ(g.video[i], encode8(std::pow(g.direct[i] / 255.0, 1.0 / 2.2))) << "byte " << i;
  }
}

TEST(BoxWriterDevice, ByteUnpackerGivesTheSamePicture) {
  BoxWriterOptions o;
  o.encoding = BoxEncoding::ByteUnpacker;
  const DeviceRender u = renderThroughDevice(room(), o);
  EXPECT_EQ(u.video, u.direct);
  EXPECT_EQ(u.counters.unpackedBytes, 3u * 160 * 120);
  EXPECT_EQ(u.counters.totalEvents(), 0u);
  // Fewer words than one per pixel: about half.
  EXPECT_LT(u.words.words.size(), renderThroughDevice(room(), {}).words.words.size() * 6 / 10);
}

TEST(BoxWriterDevice, PrologueMakesThePictureIndependentOfEarlierState) {
  // A device left with a white memory, grey mode, the zoom at x4, visible cursors, a scrolled
  // origin and strange maps shows exactly the frame after the writer's words.
  const DeviceRender clean = renderThroughDevice(room(), {});
  Device d(grinnell::device::Config::standard());
  fillMemory(d, 07777);
  const std::vector<Word> mess = {0120020, 0140001,           // grey mode
                                  0120200, 0140012,           // zoom on, x4
                                  0120004, 0140017,           // all cursors visible
                                  0120040, 0136000, 0150017,  // map entry 0 := 017
                                  0120000, 034040,  034040};  // scroll down twice
  d.execute(std::span<const Word>(mess));
  d.execute(std::span<const Word>(clean.words.words));
  EXPECT_EQ(testing::videoWindow(d, 160, 120), clean.direct);
  // The erase covers the image region only: memory beyond it keeps its old contents.
  EXPECT_EQ(d.memory().pixel(0, 200, 200), 255u);
  // Element 159 of line 119 is image pixel (159, 0).
  EXPECT_EQ(d.memory().pixel(0, 159, 119), unsigned(clean.direct[159 * 3]));
  EXPECT_EQ(d.memory().pixel(2, 0, 0), unsigned(clean.direct[(119 * 160) * 3 + 2]));
}

}  // namespace
}  // namespace tempus
