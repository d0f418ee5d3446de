// WID: data into the enabled channels, LSM and Z, the run fast path, double size, the overlay
// (gmr27-sources.md, "Image loading", "Write mode", "Write rules" and "LSM and pixel writes").
#include <gtest/gtest.h>

#include <random>

#include "device_helpers.h"

namespace {

using namespace grinnell_test;

TEST(Wid, WritesEnabledChannelsAtThePosition) {
  Device d;
  run(d, {enc::LDC(05), enc::LEA(7), enc::LLA(9), enc::WID(0123)});
  EXPECT_EQ(px(d, 0, 7, 9), 0123u);
  EXPECT_EQ(px(d, 1, 7, 9), 0u);  // green not enabled
  EXPECT_EQ(px(d, 2, 7, 9), 0123u);
  EXPECT_EQ(count(d, 0, 0123), 1);
  EXPECT_EQ(d.registers().Ea, 7u);  // LUM 0: no update
}

TEST(Wid, NoChannelEnabledWritesNothing) {
  Device d;
  run(d, {enc::LDC(0), enc::WID(0377), enc::LDC(07760), enc::WID(0377)});
  for (int ch = 0; ch < 4; ++ch) EXPECT_EQ(count(d, ch, 0), 512 * 512);
  EXPECT_EQ(d.counters().totalEvents(), 0u);  // LDC bits with no channel are not an event
}

TEST(Wid, SubchannelMaskAndZeroWriteWhenSwitchedOn) {
  // lsm-masks-wid=on. Old pixel 0360; LSM 017; WID 063. Z clear: (0360 & ~017) | (063 & 017) =
  // 0363. Z set: the unselected bits are written 0: 003.
  Config c = Config::standard();
  c.lsmMasksWid = true;
  Device d(c);
  run(d, {enc::LDC(1), enc::WID(0360), enc::LSM(017), enc::WID(063)});
  EXPECT_EQ(px(d, 0, 0, 0), 0363u);
  run(d, {enc::LWM(lwm::Z), enc::WID(063)});
  EXPECT_EQ(px(d, 0, 0, 0), 003u);
}

TEST(Wid, LsmDoesNotMaskByDefaultInEitherConfiguration) {
  for (const Config& c : {Config::standard(), Config::maryland()}) {
    EXPECT_FALSE(c.lsmMasksWid) << c.name;
    Device d(c);
    run(d, {enc::LDC(1), enc::WID(0360), enc::LSM(017), enc::WID(063)});
    EXPECT_EQ(px(d, 0, 0, 0), 063u) << c.name;
    // A pixel writer after a program that left LSM 0 (it1.c:223) and Z set (gopen's LWM|ZERO).
    run(d, {enc::LSM(0), enc::LWM(lwm::Z), enc::WID(0125)});
    EXPECT_EQ(px(d, 0, 0, 0), 0125u) << c.name;
  }
}

TEST(Wid, EightBitChannelStoresDataBits7To0) {
  Device d;
  run(d, {enc::LDC(1), enc::WID(07654)});
  EXPECT_EQ(px(d, 0, 0, 0), 0254u);
  EXPECT_EQ(d.counters().eventsOf(EventKind::WidDataRange), 1u);
  Config high = Config::standard();
  std::string error;
  ASSERT_TRUE(high.set("channel-bits", "11-4", error));
  Device h(high);
  run(h, {enc::LDC(1), enc::WID(07654)});
  EXPECT_EQ(px(h, 0, 0, 0), 0372u);  // 07654 = 0xFAC: bits 11-4 are 0xFA
  EXPECT_EQ(h.counters().eventsOf(EventKind::WidDataRange), 1u);  // bits 3-0 are not stored
}

TEST(Wid, RowWrapsAtElement511OnTheSameLine) {
  Device d;
  run(d, {enc::LDC(1), enc::LUM(lum::EBA), enc::LEB(1), enc::LEA(510), enc::LLA(4)});
  run(d, {enc::WID(1), enc::WID(2), enc::WID(3)});
  EXPECT_EQ(px(d, 0, 510, 4), 1u);
  EXPECT_EQ(px(d, 0, 511, 4), 2u);
  EXPECT_EQ(px(d, 0, 0, 4), 3u);
  EXPECT_EQ(d.registers().Ea, 1u);
  EXPECT_EQ(d.registers().La, 4u);
}

TEST(Wid, RightToLeftAndColumns) {
  Device d;
  run(d, {enc::LDC(1), enc::LUM(lum::EBA), enc::LEB(0777), enc::LEA(1), enc::LLA(0)});
  run(d, {enc::WID(1), enc::WID(2), enc::WID(3)});
  EXPECT_EQ(px(d, 0, 1, 0), 1u);
  EXPECT_EQ(px(d, 0, 0, 0), 2u);
  EXPECT_EQ(px(d, 0, 511, 0), 3u);
  // gwcol: LUM|LBA with Lb 1 writes a column.
  run(d, {enc::LUM(lum::LBA), enc::LLB(1), enc::LEA(100), enc::LLA(510), enc::WID(4), enc::WID(5),
          enc::WID(6)});
  EXPECT_EQ(px(d, 0, 100, 510), 4u);
  EXPECT_EQ(px(d, 0, 100, 511), 5u);
  EXPECT_EQ(px(d, 0, 100, 0), 6u);
}

TEST(Wid, RandomAccessPairs) {
  // ms.c: LUM|ECA with Ec 1, then LLA|y, WID|pixel pairs.
  Device d;
  run(d, {enc::LDC(3), enc::LSM(07777), enc::LWM(lwm::Z), enc::LUM(lum::ECA), enc::LEA(0),
          enc::LEC(1)});
  run(d, {enc::LLA(5), enc::WID(0101), enc::LLA(300), enc::WID(0202)});
  EXPECT_EQ(px(d, 0, 0, 5), 0101u);
  EXPECT_EQ(px(d, 1, 1, 300), 0202u);
}

TEST(Wid, DoubleSizeWritesBlocks) {
  Device d;
  run(d, {enc::LDC(1), enc::LWM(lwm::H | lwm::W), enc::LEA(511), enc::LLA(20), enc::WID(7)});
  EXPECT_EQ(px(d, 0, 511, 20), 7u);
  EXPECT_EQ(px(d, 0, 0, 20), 7u);  // the block's second column wraps like any address
  EXPECT_EQ(px(d, 0, 511, 21), 7u);
  EXPECT_EQ(px(d, 0, 0, 21), 7u);
  EXPECT_EQ(count(d, 0, 7), 4);
  run(d, {enc::LWM(lwm::H), enc::LEA(40), enc::WID(8)});
  EXPECT_EQ(count(d, 0, 8), 2);
  EXPECT_EQ(px(d, 0, 40, 21), 8u);
}

TEST(Wid, OverlayIsSetByAnySelectedBit) {
  Device d;  // the default overlay is LDC bit 3
  run(d, {enc::LDC(010), enc::LEA(1), enc::WID(04000), enc::LEA(2), enc::WID(0), enc::LEA(3),
          enc::WID(1)});
  EXPECT_EQ(px(d, 3, 1, 0), 1u);
  EXPECT_EQ(px(d, 3, 2, 0), 0u);
  EXPECT_EQ(px(d, 3, 3, 0), 1u);
  EXPECT_EQ(d.counters().eventsOf(EventKind::WidDataRange), 0u);
  Config c = Config::standard();
  c.overlayAnyBit = false;
  Device b(c);
  run(b, {enc::LDC(010), enc::LEA(1), enc::WID(2), enc::LEA(3), enc::WID(3)});
  EXPECT_EQ(px(b, 3, 1, 0), 0u);
  EXPECT_EQ(px(b, 3, 3, 0), 1u);
}

// `words` executed at once (the run paths) and one word at a time from the same device leave the
// same memory, registers and counters.
void expectSameAsWordByWord(const Device& base, const std::vector<Word>& words, int trial) {
  Device fast(base), slow(base);
  fast.execute(words);
  for (Word w : words) slow.execute(w);
  for (int ch = 0; ch < 4; ++ch) {
    ASSERT_TRUE(std::equal(fast.memory().plane(ch).begin(), fast.memory().plane(ch).end(),
                           slow.memory().plane(ch).begin()))
        << "trial " << trial << " channel " << ch;
  }
  ASSERT_EQ(fast.registers().Ea, slow.registers().Ea);
  ASSERT_EQ(fast.registers().La, slow.registers().La);
  ASSERT_EQ(fast.registers().scroll, slow.registers().scroll);
  ASSERT_EQ(fast.counters().words, slow.counters().words);
  ASSERT_EQ(fast.counters().executed, slow.counters().executed);
  ASSERT_EQ(fast.counters().totalEvents(), slow.counters().totalEvents());
}

TEST(Wid, RunPathEqualsWordByWord) {
  // The span fast path must do exactly what one word at a time does, for every update mode,
  // mask and mode, including wrap-around and WID data the channels do not store.
  std::mt19937 rng(1984);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Word> words;
    words.push_back(enc::LDC(rng() & 017));
    words.push_back(enc::LSM(rng() & 07777));
    words.push_back(enc::LWM(rng() & (lwm::Z | lwm::R | lwm::H | lwm::W)));
    words.push_back(enc::LUM(rng() & 077));
    words.push_back(enc::LEB(rng() % 3 == 0 ? 1 : rng() & 0777));
    words.push_back(enc::LLB(rng() & 0777));
    words.push_back(enc::LEC(rng() & 0777));
    words.push_back(enc::LLC(rng() & 0777));
    words.push_back(enc::LEA(rng() & 0777));
    words.push_back(enc::LLA(rng() & 0777));
    const int n = int(rng() % 1500);
    for (int k = 0; k < n; ++k)
      words.push_back(enc::WID(rng() % 5 == 0 ? rng() & 07777 : rng() & 0377));
    expectSameAsWordByWord(Device(), words, trial);
    if (::testing::Test::HasFatalFailure()) return;
  }
}

TEST(Wid, RowRunsEqualWordByWord) {
  // The row form of the fast path (LUM EBA, Eb 1) in sixteen-pixel pieces, four words checked at
  // a time: runs of every length from 0 to 40 starting at every phase, broken by SLU, LSM, NOP and
  // LEA words, some with data bits no channel stores, across element 511, with Z on and off (so
  // old bits are kept), against one word at a time on the same random memory.
  std::mt19937 rng(27);
  auto next = [&rng] { return unsigned(rng()); };
  Device base;  // random memory in every channel
  std::vector<Word> fill{enc::LDC(017), enc::LSM(07777), enc::LWM(lwm::Z), enc::LUM(lum::EBA),
                         enc::LEB(1),   enc::LEA(0),     enc::LLA(0)};
  for (int k = 0; k < 512 * 512; ++k) fill.push_back(enc::WID(next() & 0377));
  base.execute(fill);
  for (int trial = 0; trial < 120; ++trial) {
    std::vector<Word> words;
    words.push_back(enc::LDC(017));
    words.push_back(enc::LSM(07777));
    words.push_back(enc::LWM(lwm::Z));
    words.push_back(enc::LUM(lum::EBA));
    words.push_back(enc::LEB(1));
    words.push_back(enc::LLB(1));
    words.push_back(enc::LEC(next() & 0777));
    words.push_back(enc::LEA(next() & 0777));
    words.push_back(enc::LLA(next() & 0777));
    words.push_back(enc::LDC(1 + next() % 15));
    words.push_back(enc::LSM(next() % 3 == 0 ? 07777 : next() & 07777));
    words.push_back(enc::LWM(next() % 2 ? lwm::Z : 0u));
    for (int piece = 0; piece < 30; ++piece) {
      const int n = int(next() % 41);
      for (int k = 0; k < n; ++k)
        words.push_back(enc::WID(next() % 40 == 0 ? next() & 07777 : next() & 0377));
      switch (next() % 4) {
        case 0: words.push_back(enc::SLU(lum::LBA | lum::EC)); break;
        case 1: words.push_back(enc::LSM(next() & 07777)); break;
        case 2: words.push_back(enc::NOP()); break;
        default: words.push_back(enc::LEA(next() % 4 == 0 ? 0777 - (next() % 20) : next() & 0777));
      }
    }
    expectSameAsWordByWord(base, words, trial);
    if (::testing::Test::HasFatalFailure()) return;
  }
}

TEST(Wid, UlispFullScreenRow) {
  // ULISP make: per row 512 data words then SLU 034011 (La += Lb, Ea := Ec).
  Device d;
  run(d, {enc::LUM(lum::EBA), enc::LWM(lwm::Z | lwm::VCURSOR), enc::LEA(0), enc::LLA(0),
          enc::LEB(1), enc::LLB(1), enc::LEC(0), enc::LLC(1), enc::LDC(7), enc::LSM(07777)});
  std::vector<Word> rows;
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 512; ++x) rows.push_back(enc::WID(unsigned(x + y) & 0377));
    rows.push_back(enc::SLU(034011 & 0177));
  }
  d.execute(rows);
  EXPECT_EQ(px(d, 0, 0, 0), 0u);
  EXPECT_EQ(px(d, 1, 511, 0), 0377u);
  EXPECT_EQ(px(d, 2, 5, 2), 7u);
  EXPECT_EQ(d.registers().La, 3u);
  EXPECT_EQ(d.registers().Ea, 0u);
}

}  // namespace
