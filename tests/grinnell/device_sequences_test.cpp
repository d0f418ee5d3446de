// Whole sequences of the sources, with their results worked out by hand: the box write
// (gmr27-sources.md, "Box words", in its three-channel form), a whole frame of boxes, it1.c's frame
// chain ("Vectors and rectangles"). The word scripts in scripts/ check these and the other
// sequences too.
#include <gtest/gtest.h>

#include <set>

#include "device_helpers.h"

namespace {

using namespace grinnell_test;

// One colour channel of one box in the "Box words" form: LDC c, LSM 07777, LWM 024040,
// LUM 026002, LEB 1, LLB 1, LEC x0, LEA x0, LLA y0, then per row w WID words and SLU 034011.
void boxWords(std::vector<Word>& w, unsigned channelBit, unsigned x0, unsigned y0, unsigned width,
              unsigned height, unsigned (*value)(unsigned x, unsigned y)) {
  w.insert(w.end(), {enc::LDC(channelBit), enc::LSM(07777), 024040, 026002, enc::LEB(1),
                     enc::LLB(1), enc::LEC(x0), enc::LEA(x0), enc::LLA(y0)});
  for (unsigned r = 0; r < height; ++r) {
    for (unsigned c = 0; c < width; ++c) w.push_back(enc::WID(value(x0 + c, y0 + r)));
    w.push_back(034011);
  }
}

unsigned red(unsigned x, unsigned y) { return (x * 3 + y) & 0377; }
unsigned green(unsigned x, unsigned y) { return (x ^ y) & 0377; }
unsigned blue(unsigned x, unsigned y) { return (255 - x + 2 * y) & 0377; }

TEST(Section79, OneBoxIs12507WordsAndWritesOnlyItsPixels) {
  std::vector<Word> w;
  boxWords(w, 1, 64, 128, 64, 64, red);
  boxWords(w, 2, 64, 128, 64, 64, green);
  boxWords(w, 4, 64, 128, 64, 64, blue);
  EXPECT_EQ(w.size(), 3u * (9 + 64 * 65));
  EXPECT_EQ(w.size(), 12507u);
  Device d;
  d.setStrict(true);
  d.execute(w);
  ASSERT_FALSE(d.halted());
  for (unsigned y = 0; y < 512; ++y) {
    for (unsigned x = 0; x < 512; ++x) {
      const bool inside = x >= 64 && x < 128 && y >= 128 && y < 192;
      ASSERT_EQ(px(d, 0, x, y), inside ? red(x, y) : 0u) << x << "," << y;
      ASSERT_EQ(px(d, 1, x, y), inside ? green(x, y) : 0u);
      ASSERT_EQ(px(d, 2, x, y), inside ? blue(x, y) : 0u);
    }
  }
  // After the last row: La = y0 + 64, Ea = Ec = x0.
  EXPECT_EQ(d.registers().La, 192u);
  EXPECT_EQ(d.registers().Ea, 64u);
  EXPECT_EQ(d.counters().executedOf(grinnell::protocol::Opcode::WID), 3u * 4096u);
  EXPECT_EQ(d.counters().executedOf(grinnell::protocol::Opcode::SLU), 3u * 64u);
}

TEST(Section79, AWholeFrameOfBoxesInAnyOrder) {
  // 64 boxes, delivered in a scrambled order; the picture is the same function everywhere.
  std::vector<Word> w;
  for (unsigned k = 0; k < 64; ++k) {
    const unsigned b = (k * 37) % 64;
    const unsigned x0 = 64 * (b % 8), y0 = 64 * (b / 8);
    boxWords(w, 1, x0, y0, 64, 64, red);
    boxWords(w, 2, x0, y0, 64, 64, green);
    boxWords(w, 4, x0, y0, 64, 64, blue);
  }
  EXPECT_EQ(w.size(), 64u * 12507u);
  Device d;
  d.execute(w);
  const auto f = d.video();
  for (unsigned y = 0; y < 512; ++y) {
    for (unsigned x = 0; x < 512; ++x) {
      const std::uint8_t* p = f.pixel(int(x), int(511 - y));
      ASSERT_EQ(p[0], red(x, y));
      ASSERT_EQ(p[1], green(x, y));
      ASSERT_EQ(p[2], blue(x, y));
    }
  }
}

TEST(Section43, It1FrameChainRoundThe480LineScreen) {
  // it1.c under LUM|LBA|EBA: LEA 0, LLA 0, LEB 0, LLB|W|479; LLB -1, LEB|W|511; LEB 0, LLB|W|35;
  // LLB -1, LEB|W|1. Left edge x 0, lines 0-479; top lines 478-479; right edge x 511, lines 1-478
  // (478 + 35 = 513 -> 1: no wrap); bottom lines 0-1 (511 + 1 -> 0).
  Device d(Config::maryland());
  run(d, {enc::LDC(3), enc::LSM(07777), enc::LWM(0), enc::LUM(lum::LBA | lum::EBA), enc::LEA(0),
          enc::LLA(0), enc::LEB(0), enc::LLB(479, true), enc::LLB(0777), enc::LEB(511, true),
          enc::LEB(0), enc::LLB(35, true), enc::LLB(0777), enc::LEB(1, true)});
  std::set<std::pair<unsigned, unsigned>> want;
  for (unsigned y = 0; y <= 479; ++y) want.insert({0, y});
  for (unsigned x = 0; x <= 511; ++x) want.insert({x, 478}), want.insert({x, 479});
  for (unsigned y = 1; y <= 478; ++y) want.insert({511, y});
  for (unsigned x = 0; x <= 511; ++x) want.insert({x, 0}), want.insert({x, 1});
  EXPECT_EQ(want.size(), 3000u);
  std::set<std::pair<unsigned, unsigned>> got;
  for (unsigned y = 0; y < 512; ++y) {
    for (unsigned x = 0; x < 512; ++x) {
      if (px(d, 0, x, y)) {
        got.insert({x, y});
        EXPECT_EQ(px(d, 0, x, y), 0377u);
        EXPECT_EQ(px(d, 1, x, y), 017u);
      }
    }
  }
  EXPECT_EQ(got, want);
  EXPECT_EQ(d.registers().Ea, 0u);
  EXPECT_EQ(d.registers().La, 0u);
}

}  // namespace
