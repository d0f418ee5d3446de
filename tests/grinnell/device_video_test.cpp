// The video output: maps, grey, overlay, scroll, zoom and pan, cursors, both configurations
// (gmr27-sources.md, "Pixel stores", "Video control", "Lookup table", "Zoom and pan" and
// "Independent cursors").
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "device_helpers.h"

namespace {

using namespace grinnell_test;
using grinnell::device::VideoFrame;

std::array<int, 3> at(const VideoFrame& f, int col, int row) {
  const std::uint8_t* p = f.pixel(col, row);
  return {p[0], p[1], p[2]};
}

TEST(Video, DefaultShowsThreeChannelsThroughIdentityMaps) {
  Device d;
  run(d, {enc::LEA(3), enc::LLA(0), enc::LDC(1), enc::WID(10), enc::LDC(2), enc::WID(20),
          enc::LDC(4), enc::WID(30)});
  const VideoFrame f = d.video();
  EXPECT_EQ(f.width, 512);
  EXPECT_EQ(f.height, 512);
  EXPECT_EQ(at(f, 3, 511), (std::array<int, 3>{10, 20, 30}));  // line 0 is the bottom row
  EXPECT_EQ(at(f, 3, 510), (std::array<int, 3>{0, 0, 0}));
}

TEST(Video, MapsBypassGreyAndOverlay) {
  Device d;
  run(d, {enc::LDC(7), enc::WID(5), enc::SPD(spd::LOOKUP), enc::LPA(0 | 5), enc::LPD(200),
          enc::LPA(02000 | 5), enc::LPD(100), enc::LPA(04000 | 5), enc::LPD(50)});
  EXPECT_EQ(at(d.video(), 0, 511), (std::array<int, 3>{200, 100, 50}));
  run(d, {enc::LPR(0, 1)});
  EXPECT_EQ(at(d.video(), 0, 511), (std::array<int, 3>{5, 5, 5}));
  run(d, {enc::LPR(0, 0), enc::SPD(spd::VCNTRL), enc::LPR(0, 1)});
  EXPECT_EQ(at(d.video(), 0, 511),
            (std::array<int, 3>{200, 200, 200}));  // grey: the red channel's map
  run(d, {enc::LDC(010), enc::WID(1)});
  EXPECT_EQ(at(d.video(), 0, 511), (std::array<int, 3>{255, 255, 255}));
}

TEST(Video, MarylandFourBitLevelsAndGrey) {
  Device d(Config::maryland());
  run(d, {enc::LDC(3), enc::LEA(1), enc::LLA(2), enc::WID(0xABC)});
  const VideoFrame f = d.video();
  EXPECT_EQ(f.height, 480);
  // Blue 11-8 = 0xA, green 7-4 = 0xB, red 3-0 = 0xC, each level n shown as 17 n.
  EXPECT_EQ(at(f, 1, 477), (std::array<int, 3>{0xC * 17, 0xB * 17, 0xA * 17}));
  run(d, {enc::SPD(spd::VCNTRL), enc::LPR(0, 1)});
  EXPECT_EQ(at(d.video(), 1, 477), (std::array<int, 3>{0xAB, 0xAB, 0xAB}));  // grey: bits 11-4
  run(d, {enc::SPD(spd::LOOKUP), enc::LPA(0xABC), enc::LPD(0x0F0)});
  EXPECT_EQ(at(d.video(), 1, 477), (std::array<int, 3>{0x0F, 0x0F, 0x0F}));
  run(d, {enc::SPD(spd::VCNTRL), enc::LPR(0, 0)});
  EXPECT_EQ(at(d.video(), 1, 477), (std::array<int, 3>{0, 255, 0}));
}

TEST(Video, MarylandShowsOnlyTheBottom480Lines) {
  Device d(Config::maryland());
  run(d, {enc::LDC(3), enc::LLA(479), enc::WID(07777), enc::LLA(480), enc::WID(07777)});
  const VideoFrame f = d.video();
  EXPECT_EQ(at(f, 0, 0), (std::array<int, 3>{255, 255, 255}));  // line 479 is the top row
  for (int row = 0; row < 480; ++row) {
    if (row != 0) {
      EXPECT_EQ(at(f, 0, row)[0], 0) << row;
    }
  }
}

TEST(Video, ScrollMovesTheWindow) {
  Device d;
  run(d, {enc::LDC(1), enc::LLA(1), enc::WID(9), enc::SLU(lum::SDOWN)});
  EXPECT_EQ(at(d.video(), 0, 511)[0], 9);  // the bottom row now shows line 1
  run(d, {enc::SLU(lum::SUP), enc::SLU(lum::SUP)});
  EXPECT_EQ(at(d.video(), 0, 509)[0], 9);  // scroll 511: line 1 is displayed line 2
}

TEST(Video, ZoomTwoAroundTheCentre) {
  Device d;
  run(d, {enc::LDC(1), enc::LEA(100), enc::LLA(200), enc::WID(7), enc::SPD(spd::ZOOM), enc::LPA(0),
          enc::LPD(100), enc::LPD(200), enc::LPR(0, 010 | 1)});
  const VideoFrame f = d.video();
  // Screen column 256 + k shows 100 + floor(k / 2); displayed line 256 + k shows 200 + floor(k / 2).
  for (int c : {256, 257}) {
    for (int line : {256, 257}) EXPECT_EQ(at(f, c, 511 - line)[0], 7) << c << " " << line;
  }
  EXPECT_EQ(at(f, 255, 511 - 256)[0], 0);
  EXPECT_EQ(at(f, 258, 511 - 256)[0], 0);
  EXPECT_EQ(at(f, 256, 511 - 258)[0], 0);
}

TEST(Video, ZoomWithoutWrapShowsBlackOffTheMemory) {
  Device d;
  run(d, {enc::LDC(1), enc::LSM(0377), enc::LWM(lwm::Z), enc::LEB(0777), enc::LLB(0777), enc::EGW(),
          enc::SPD(spd::ZOOM), enc::LPA(0), enc::LPD(0), enc::LPD(0), enc::LPR(0, 010 | 2)});
  const VideoFrame f = d.video();
  EXPECT_EQ(at(f, 0, 511)[0], 0);       // x 0 - 64 is off the memory
  EXPECT_EQ(at(f, 256, 255)[0], 255);   // the centre shows (0, 0)
  run(d, {enc::LPR(0, 010 | 2 | 04)});  // with wrap, the view wraps round
  EXPECT_EQ(at(d.video(), 0, 511)[0], 255);
}

TEST(Video, CursorsAreDrawnOverThePicture) {
  Device d;
  run(d, {enc::SPD(spd::CURSOR), enc::LPA(0), enc::LPD(04000 | 50), enc::LPD(04000 | 60),
          enc::LPR(0, 1), enc::LPR(4, 1)});
  const VideoFrame f = d.video();
  EXPECT_EQ(at(f, 50, 511 - 60), (std::array<int, 3>{255, 255, 255}));
  EXPECT_EQ(at(f, 55, 511 - 60)[0], 255);
  EXPECT_EQ(at(f, 50, 511 - 65)[0], 255);
  EXPECT_EQ(at(f, 56, 511 - 60)[0], 0);
  EXPECT_EQ(at(f, 51, 511 - 61)[0], 0);
}

TEST(Video, UnzoomedRowsEqualTheZoomCardAtOneToOne) {
  // Without a zoom each row is read straight across (colours, then the row's overlay pixels, eight
  // overlay bytes tested at once); the zoom card at x1 panned to the centre shows the same columns
  // through the column-by-column path. Random memory, a sparse overlay, scrolled, with identity
  // and random maps, in colour and grey mode.
  std::mt19937 rng(1024);
  auto next = [&rng] { return unsigned(rng()); };
  std::vector<Word> words{enc::LDC(017), enc::LSM(07777), enc::LWM(lwm::Z), enc::LUM(lum::EBA),
                          enc::LEB(1),   enc::LEA(0),     enc::LLA(0),      enc::LDC(7)};
  for (int k = 0; k < 512 * 512; ++k) words.push_back(enc::WID(next() & 0377));
  words.push_back(enc::LDC(010));
  words.push_back(enc::LUM(0));
  for (int k = 0; k < 3000; ++k) {
    words.push_back(enc::LEA(next() & 0777));
    words.push_back(enc::LLA(next() & 0777));
    words.push_back(enc::WID(1));
  }
  for (int k = 0; k < 37; ++k) words.push_back(enc::SLU(040));  // scroll 37 lines
  std::vector<Word> maps{enc::SPD(spd::LOOKUP)};
  for (unsigned m = 0; m < 3; ++m) {
    maps.push_back(enc::LPA(m << 10));
    for (int i = 0; i < 256; ++i) maps.push_back(enc::LPD(next() & 0377));
  }
  maps.push_back(enc::SPD(0));
  // The identity maps of power-on (each row's planes interleaved sixteen pixels at a time), then
  // random maps (looked up pixel by pixel).
  for (int variant = 0; variant < 4; ++variant) {
    const bool grey = variant % 2 == 1, identity = variant < 2;
    Device plain;
    plain.execute(words);
    if (!identity) plain.execute(maps);
    if (grey) run(plain, {enc::SPD(spd::VCNTRL), enc::LPR(0, 1), enc::SPD(0)});
    Device zoomed(plain);
    run(zoomed, {enc::SPD(spd::ZOOM), enc::LPA(0), enc::LPD(256), enc::LPD(256), enc::LPR(0, 010),
                 enc::SPD(0)});
    ASSERT_TRUE(zoomed.zoomPan().enabled());
    const VideoFrame a = plain.video(), b = zoomed.video();
    ASSERT_EQ(a.rgb.size(), b.rgb.size());
    EXPECT_TRUE(a.rgb == b.rgb) << (grey ? "grey" : "colour") << (identity ? ", identity" : "");
    EXPECT_GT(std::count(a.rgb.begin(), a.rgb.end(), std::uint8_t(255)), 3000);
  }
}

TEST(Video, FrameIsReusedWithoutReallocation) {
  Device d;
  VideoFrame f;
  d.video(f);
  const std::uint8_t* storage = f.rgb.data();
  run(d, {enc::LDC(1), enc::WID(1)});
  d.video(f);
  EXPECT_EQ(f.rgb.data(), storage);
  EXPECT_EQ(at(f, 0, 511)[0], 1);
}

}  // namespace
