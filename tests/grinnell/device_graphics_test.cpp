// Graphics: filled rectangles that do not wrap, vectors, WGD, WAC characters, ERS and ERL, and the
// write-mode rules (R, A, Z, H, W) (gmr27-sources.md, "Write mode", "Write rules", "Vectors and
// rectangles" and "Characters").
#include <gtest/gtest.h>

#include <random>
#include <set>

#include <grinnell/device/font.h>

#include "device_helpers.h"

namespace {

using namespace grinnell_test;
using Points = std::set<std::pair<unsigned, unsigned>>;

// Every pixel of channel 0 that is not 0.
Points lit(const Device& d) {
  Points p;
  for (unsigned y = 0; y < 512; ++y) {
    for (unsigned x = 0; x < 512; ++x) {
      if (px(d, 0, x, y)) p.insert({x, y});
    }
  }
  return p;
}

Device drawing(unsigned lwmBits) {
  Device d;
  run(d, {enc::LDC(1), enc::LSM(0377), enc::LWM(lwmBits)});
  return d;
}

TEST(Rectangle, InclusiveBoxBetweenStartAndEnd) {
  Device d = drawing(lwm::Z);
  run(d, {enc::LEA(10), enc::LEB(3), enc::LLA(20), enc::LLB(2), enc::EGW()});
  EXPECT_EQ(count(d, 0, 0377), 12);  // x 10..13, y 20..22
  EXPECT_EQ(px(d, 0, 10, 20), 0377u);
  EXPECT_EQ(px(d, 0, 13, 22), 0377u);
  EXPECT_EQ(px(d, 0, 14, 22), 0u);
}

TEST(Rectangle, DoesNotWrapRoundTheEdge) {
  // Ea 510, Eb 3: the end is (510 + 3) mod 512 = 1, so the box spans x 1..510, not 510..1 round.
  Device d = drawing(lwm::Z);
  run(d, {enc::LEA(510), enc::LEB(3), enc::LLA(7), enc::LLB(0), enc::EGW()});
  EXPECT_EQ(count(d, 0, 0377), 510);
  EXPECT_EQ(px(d, 0, 1, 7), 0377u);
  EXPECT_EQ(px(d, 0, 510, 7), 0377u);
  EXPECT_EQ(px(d, 0, 0, 7), 0u);
  EXPECT_EQ(px(d, 0, 511, 7), 0u);
}

TEST(Rectangle, FullScreenCorners) {
  Device d = drawing(lwm::Z);
  run(d, {enc::LEA(0), enc::LEB(0777), enc::LLA(0), enc::LLB(0777), enc::EGW()});
  // End (511, 511): the whole memory.
  EXPECT_EQ(count(d, 0, 0377), 512 * 512);
}

TEST(Rectangle, ZeroWriteAndReverse) {
  // Z clear: the pixel keeps its unselected bits (pixel |= LSM); Z set: pixel := LSM.
  Device d;
  run(d, {enc::LDC(1), enc::WID(0300), enc::LSM(017), enc::LWM(0), enc::EGW()});
  EXPECT_EQ(px(d, 0, 0, 0), 0317u);
  run(d, {enc::LWM(lwm::Z), enc::EGW()});
  EXPECT_EQ(px(d, 0, 0, 0), 017u);
  // R (LIGHT) without Z: selected bits 0, the rest kept (gclear's clear).
  run(d,
      {enc::LSM(07777), enc::LWM(0), enc::WID(0377), enc::LSM(017), enc::LWM(lwm::R), enc::EGW()});
  EXPECT_EQ(px(d, 0, 0, 0), 0360u);
  // R with Z: selected 0, unselected zero written: 0. With reverse-zero=ones: unselected 1.
  run(d, {enc::LSM(07777), enc::LWM(0), enc::WID(0377), enc::LSM(017), enc::LWM(lwm::R | lwm::Z),
          enc::EGW()});
  EXPECT_EQ(px(d, 0, 0, 0), 0u);
  Config c = Config::standard();
  c.reverseZeroWritesOnes = true;
  Device o(c);
  run(o, {enc::LDC(1), enc::LSM(017), enc::LWM(lwm::R | lwm::Z), enc::EGW()});
  EXPECT_EQ(px(o, 0, 0, 0), 0360u);
}

TEST(Rectangle, LsmZeroWithZIsBlack) {
  // genter.7: "010000 (octal) must be used to set black channel values": LSM 0 with Z.
  Device d;
  run(d, {enc::LDC(1), enc::WID(0377), enc::LSM(0), enc::LWM(lwm::Z), enc::EGW()});
  EXPECT_EQ(px(d, 0, 0, 0), 0u);
}

TEST(Vector, BresenhamBothEnds) {
  Device d = drawing(lwm::Z | lwm::V);
  run(d, {enc::LEA(0), enc::LLA(0), enc::LEB(4), enc::LLB(2), enc::EGW()});
  EXPECT_EQ(lit(d), (Points{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}}));
}

TEST(Vector, DotAndAxes) {
  Device d = drawing(lwm::Z | lwm::V);
  run(d, {enc::LEA(5), enc::LLA(6), enc::LEB(0), enc::LLB(0), enc::EGW()});
  EXPECT_EQ(lit(d), (Points{{5, 6}}));
  run(d, {enc::LLB(3), enc::EGW()});  // vertical 6..9
  EXPECT_EQ(lit(d).size(), 4u);
  run(d, {enc::LLB(0777), enc::EGW()});  // dy -1: 6..5
  EXPECT_EQ(px(d, 0, 5, 5), 0377u);
}

TEST(Vector, PgplotDeltaModulo512) {
  // PGPLOT sends DX = (x1 - x0) AND 1FF; from x0 500 to x1 10 that is 22, and the vector runs
  // from 500 back to 10 (the end points, not a wrap round the edge).
  Device d = drawing(lwm::Z | lwm::V);
  run(d, {enc::LEA(500), enc::LEB((10u - 500u) & 0777u), enc::LLA(40), enc::LLB(0, true)});
  EXPECT_EQ(count(d, 0, 0377), 491);
  EXPECT_EQ(px(d, 0, 10, 40), 0377u);
  EXPECT_EQ(px(d, 0, 500, 40), 0377u);
  EXPECT_EQ(px(d, 0, 9, 40), 0u);
  EXPECT_EQ(px(d, 0, 501, 40), 0u);
}

TEST(Vector, DiagonalAndPolyline) {
  Device d = drawing(lwm::Z | lwm::V);
  run(d, {enc::LUM(lum::EBA | lum::LBA), enc::LEA(100), enc::LLA(100), enc::LEB(3),
          enc::LLB(3, true), enc::LEB(0777 & unsigned(-3)), enc::LLB(3, true)});
  EXPECT_EQ(
      lit(d),
      (Points{{100, 100}, {101, 101}, {102, 102}, {103, 103}, {102, 104}, {101, 105}, {100, 106}}));
  EXPECT_EQ(d.registers().Ea, 100u);
  EXPECT_EQ(d.registers().La, 106u);
}

TEST(Wgd, EightBitsLeftToRight) {
  Device d = drawing(lwm::Z);
  run(d, {enc::LUM(lum::EBA), enc::LEB(8), enc::LEA(20), enc::LLA(3), enc::WGD(0201)});
  EXPECT_EQ(lit(d), (Points{{20, 3}, {27, 3}}));
  EXPECT_EQ(d.registers().Ea, 28u);
  Config c = Config::standard();
  c.wgdMsbFirst = false;
  Device l(c);
  run(l, {enc::LDC(1), enc::LSM(0377), enc::LWM(lwm::Z), enc::WGD(0003)});
  EXPECT_EQ(lit(l), (Points{{0, 0}, {1, 0}}));
}

TEST(Wgd, BackgroundAndAdditive) {
  Device d;
  run(d, {enc::LDC(1), enc::LUM(lum::EBA), enc::LEB(1), enc::LLA(0)});
  for (int k = 0; k < 8; ++k) run(d, {enc::WID(055)});
  run(d, {enc::LSM(0377), enc::LWM(lwm::Z), enc::LEA(0), enc::LUM(0), enc::WGD(0200)});
  EXPECT_EQ(px(d, 0, 0, 0), 0377u);
  EXPECT_EQ(px(d, 0, 1, 0), 0u);  // background written 0
  run(d, {enc::LEA(1), enc::WID(055), enc::LWM(lwm::Z | lwm::A), enc::LEA(0), enc::WGD(0100)});
  EXPECT_EQ(px(d, 0, 1, 0), 0377u);
  EXPECT_EQ(px(d, 0, 0, 0), 0377u);  // A: the background pixel is not written
}

TEST(Wgd, DoubleWidth) {
  Device d = drawing(lwm::Z | lwm::W | lwm::H);
  run(d, {enc::WGD(0300)});
  EXPECT_EQ(lit(d), (Points{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {0, 1}, {1, 1}, {2, 1}, {3, 1}}));
}

// The cell pixels of a glyph from the font's own definition (columns 1-5, rows 1-7).
Points glyphAt(unsigned code, unsigned x, unsigned y) {
  bool in = false;
  const unsigned cell = grinnell::device::characterCell(code, in);
  Points p;
  for (int row = 0; row < 9; ++row) {
    for (int col = 0; col < 7; ++col) {
      if (grinnell::device::glyphPixel(cell, col, row))
        p.insert({x + unsigned(col), y + unsigned(row)});
    }
  }
  return p;
}

TEST(Wac, LetterLInItsCell) {
  // 'L' is drawn as column 1, rows 1-7, and row 1, columns 1-5: 11 pixels.
  Device d = drawing(lwm::Z);
  run(d, {enc::LUM(lum::EBA), enc::LEB(7), enc::LEA(30), enc::LLA(40), enc::WAC('L')});
  Points want;
  for (unsigned r = 1; r <= 7; ++r) want.insert({31, 40 + r});
  for (unsigned c = 1; c <= 5; ++c) want.insert({30 + c, 41});
  EXPECT_EQ(lit(d), want);
  EXPECT_EQ(glyphAt('L', 30, 40), want);
  EXPECT_EQ(d.registers().Ea, 37u);
}

TEST(Wac, CellBackgroundIsWritten) {
  Device d;
  run(d, {enc::LDC(1), enc::LSM(0377), enc::LWM(lwm::Z), enc::LEA(0), enc::LLA(0), enc::LUM(0)});
  run(d, {enc::LSM(0377), enc::EGW()});  // one pixel at (0, 0)... then a 7x9 fill:
  run(d, {enc::LEB(6), enc::LLB(8), enc::EGW()});
  EXPECT_EQ(count(d, 0, 0377), 63);
  run(d, {enc::WAC(' ')});
  EXPECT_EQ(count(d, 0, 0377), 0);  // a space cell writes 63 background pixels
  run(d, {enc::EGW(), enc::LWM(lwm::Z | lwm::A), enc::WAC(' ')});
  EXPECT_EQ(count(d, 0, 0377), 63);  // A leaves the background alone
}

TEST(Wac, DoubleSizeIs14By18) {
  Device d = drawing(lwm::Z | lwm::H | lwm::W);
  run(d, {enc::LEA(100), enc::LLA(100), enc::WAC('L')});
  EXPECT_EQ(count(d, 0, 0377), 44);
  EXPECT_EQ(px(d, 0, 102, 102), 0377u);  // column 1 -> 102-103, row 1 -> 102-103
  EXPECT_EQ(px(d, 0, 103, 115), 0377u);  // row 7 -> 114-115
  EXPECT_EQ(px(d, 0, 101, 102), 0u);
}

TEST(Wac, LowerCaseFoldsAndCounts) {
  Device a = drawing(lwm::Z), b = drawing(lwm::Z);
  run(a, {enc::WAC('q')});
  run(b, {enc::WAC('Q')});
  EXPECT_EQ(lit(a), lit(b));
  EXPECT_EQ(a.counters().eventsOf(EventKind::CharacterOutsideSet), 1u);
  EXPECT_EQ(b.counters().eventsOf(EventKind::CharacterOutsideSet), 0u);
}

TEST(Font, SixtyFourGlyphsEachDistinctAndInside) {
  std::set<std::vector<bool>> seen;
  for (unsigned code = 040; code <= 0137; ++code) {
    bool in = false;
    const unsigned cell = grinnell::device::characterCell(code, in);
    EXPECT_TRUE(in);
    EXPECT_EQ(cell, code - 040);
    std::vector<bool> bits;
    for (int row = 0; row < 9; ++row) {
      for (int col = 0; col < 7; ++col) {
        const bool on = grinnell::device::glyphPixel(cell, col, row);
        if (on) {
          EXPECT_TRUE(col >= 1 && col <= 5 && row >= 1 && row <= 7) << char(code);
        }
        bits.push_back(on);
      }
    }
    EXPECT_TRUE(seen.insert(bits).second) << "glyph for '" << char(code) << "' repeats another";
  }
}

TEST(Erase, ErsClearsEnabledChannelsOnly) {
  Device d;
  run(d, {enc::LDC(3), enc::WID(0377), enc::LEA(511), enc::LLA(511), enc::WID(1), enc::LDC(1),
          enc::ERS()});
  EXPECT_EQ(count(d, 0, 0), 512 * 512);
  EXPECT_EQ(px(d, 1, 0, 0), 0377u);
  EXPECT_EQ(px(d, 1, 511, 511), 1u);
  // With R, erase writes 1s in the selected subchannels.
  run(d, {enc::LSM(0252), enc::LWM(lwm::R | lwm::Z), enc::ERS()});
  EXPECT_EQ(count(d, 0, 0252), 512 * 512);
}

TEST(Erase, ErlWithLightLightsTheLine) {
  // it1.c's separator rules: LWM|LIGHT, ERL at chosen lines.
  Device d;
  run(d, {enc::LDC(1), enc::LSM(0377), enc::LWM(lwm::LIGHT), enc::LLA(55), enc::ERL(),
          enc::LLA(418), enc::ERL()});
  EXPECT_EQ(count(d, 0, 0377), 1024);
  EXPECT_EQ(px(d, 0, 0, 55), 0377u);
  EXPECT_EQ(px(d, 0, 511, 418), 0377u);
  EXPECT_EQ(px(d, 0, 0, 56), 0u);
  run(d, {enc::LWM(0), enc::ERL()});
  EXPECT_EQ(count(d, 0, 0377), 512);
}

TEST(Graphics, RectanglesEqualTheirPixelsOneByOne) {
  // A filled rectangle writes whole rows at once (one memset where no old bit is kept, the whole
  // block when it spans every element): each must equal the same rectangle drawn as its pixels,
  // one-pixel rectangles, for Z on and off, R, every LSM, full-width and narrow boxes, on memory
  // that is not blank.
  std::mt19937 rng(15);
  auto next = [&rng] { return unsigned(rng()); };
  Device base;
  std::vector<Word> fill{enc::LDC(017), enc::LSM(07777), enc::LWM(lwm::Z), enc::LUM(lum::EBA),
                         enc::LEB(1),   enc::LEA(0),     enc::LLA(0)};
  for (int k = 0; k < 512 * 512; ++k) fill.push_back(enc::WID(next() & 0377));
  base.execute(fill);
  for (int trial = 0; trial < 40; ++trial) {
    const unsigned ldc = 1 + next() % 15, lsm = next() % 3 ? next() & 07777 : 07777;
    const unsigned mode = (next() % 2 ? lwm::Z : 0u) | (next() % 3 == 0 ? lwm::R : 0u);
    const bool full = trial % 3 == 0;
    const unsigned x0 = full ? 0 : next() % 512, y0 = next() % 500;
    const unsigned w = full ? 511 : next() % (512 - x0), h = next() % 12;
    Device whole(base), pixels(base);
    run(whole, {enc::LDC(ldc), enc::LSM(lsm), enc::LWM(mode), enc::LUM(0), enc::LEA(x0),
                enc::LLA(y0), enc::LEB(w), enc::LLB(h, true)});
    run(pixels,
        {enc::LDC(ldc), enc::LSM(lsm), enc::LWM(mode), enc::LUM(0), enc::LEB(0), enc::LLB(0)});
    for (unsigned y = y0; y <= y0 + h; ++y) {
      for (unsigned x = x0; x <= x0 + w; ++x) run(pixels, {enc::LEA(x), enc::LLA(y, true)});
    }
    for (int ch = 0; ch < 4; ++ch) {
      ASSERT_TRUE(std::equal(whole.memory().plane(ch).begin(), whole.memory().plane(ch).end(),
                             pixels.memory().plane(ch).begin()))
          << "trial " << trial << " channel " << ch;
    }
  }
}

}  // namespace
