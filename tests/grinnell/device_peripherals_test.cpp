// The peripheral cards: colour maps, video control, cursors, zoom/pan, memory readback, the byte
// unpacker, interrupts and the self-test (gmr27-sources.md, "Readback", "Peripheral map", "Lookup
// table", "Independent cursors", "Zoom and pan", "Byte unpacker" and "Internal self-test").
#include <gtest/gtest.h>

#include "device_helpers.h"

namespace {

using namespace grinnell_test;
using grinnell::protocol::lut::BLUE;
using grinnell::protocol::lut::GREEN;

TEST(ColourMaps, PgplotLoadsSixteenEntriesPerTable) {
  // PGPLOT: LPA 0xB000|i (table A, red), 16 x LPD 0xD0vv; 0xB400 (B, green), 0xB800 (C, blue).
  Device d;
  std::vector<Word> w{enc::SPD(spd::LOOKUP), enc::LPA(0)};
  for (unsigned i = 0; i < 16; ++i) w.push_back(enc::LPD(255 - 16 * i));
  w.push_back(enc::LPA(GREEN));
  for (unsigned i = 0; i < 16; ++i) w.push_back(enc::LPD(i));
  w.push_back(enc::LPA(BLUE | 8));
  w.push_back(enc::LPD(0123));
  w.push_back(enc::SPD(0));
  run(d, w);
  EXPECT_EQ(d.colourMaps().entry(0, 0), 255u);
  EXPECT_EQ(d.colourMaps().entry(0, 15), 15u);
  EXPECT_EQ(d.colourMaps().entry(0, 16), 16u);  // untouched identity
  EXPECT_EQ(d.colourMaps().entry(1, 7), 7u);
  EXPECT_EQ(d.colourMaps().entry(2, 8), 0123u);
  EXPECT_EQ(d.colourMaps().entry(2, 9), 9u);
  EXPECT_EQ(d.counters().totalEvents(), 0u);
}

TEST(ColourMaps, WriteAllIndexWrapAndReadback) {
  Device d;
  run(d, {enc::SPD(spd::LOOKUP), enc::LPA(06000 | 255), enc::LPD(1), enc::LPD(2)});
  for (int m = 0; m < 3; ++m) {
    EXPECT_EQ(d.colourMaps().entry(m, 255), 1u);
    EXPECT_EQ(d.colourMaps().entry(m, 0), 2u);
  }
  run(d, {enc::LPA(GREEN | 254), enc::RPD()});
  EXPECT_EQ(readWords(d, 3), (std::vector<Word>{0100376, 0100001, 0100002}));
}

TEST(ColourMaps, DataBeyondEightBitsIsAnEvent) {
  Device d;
  run(d, {enc::SPD(spd::LOOKUP), enc::LPA(0), enc::LPD(07777)});
  EXPECT_EQ(d.colourMaps().entry(0, 0), 0377u);
  EXPECT_EQ(d.counters().eventsOf(EventKind::PeripheralData), 1u);
  run(d, {enc::LPA(0400)});
  EXPECT_EQ(d.counters().eventsOf(EventKind::PeripheralAddress), 1u);
}

TEST(ColourMaps, BypassAndVideoControl) {
  Device d;
  run(d, {enc::SPD(spd::LOOKUP), enc::LPR(0, 1)});
  EXPECT_TRUE(d.colourMaps().bypass());
  run(d, {enc::LPR(0, 0), enc::SPD(spd::VCNTRL), enc::LPR(0, 1)});
  EXPECT_FALSE(d.colourMaps().bypass());
  EXPECT_TRUE(d.grey());  // UMD gray.c: 0120020, 0140001, 0120000
  run(d, {enc::LPR(0, 0)});
  EXPECT_FALSE(d.grey());
  EXPECT_EQ(d.counters().totalEvents(), 0u);
}

TEST(Cursors, UlispSequenceAndReadback) {
  // ULISP: SPD Cursors; 130000, 154037 x2 (cursor 0 to (31, 31)), 154077 x2 (cursor 1 to (63, 63)),
  // 140017 (all four on), 144017 (all white).
  Device d;
  run(d, {enc::SPD(spd::CURSOR), 0130000, 0154037, 0154037, 0154077, 0154077, 0140017, 0144017});
  const auto& c = d.cursors();
  EXPECT_EQ(c.cursor(0).x, 31u);
  EXPECT_EQ(c.cursor(0).y, 31u);
  EXPECT_EQ(c.cursor(1).x, 63u);
  EXPECT_EQ(c.cursor(1).y, 63u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(c.cursor(i).visible);
    EXPECT_TRUE(c.cursor(i).white);
  }
  // Readback `0 00F 0CL AAA AAA AAA`: x0, y0, x1, y1; ENTER sets F until a line word is read.
  d.pressEnter();
  run(d, {enc::LPA(0), enc::RPD()});
  EXPECT_EQ(readWords(d, 4), (std::vector<Word>{010037, 011037, 02077, 03077}));
  EXPECT_FALSE(d.cursors().enterFlag());
}

TEST(Cursors, RelativeMovesAndTrackball) {
  Device d;
  run(d, {enc::SPD(spd::CURSOR), enc::LPA(2), enc::LPD(04000 | 510), enc::LPD(5), enc::LPA(2),
          enc::LPD(3)});
  EXPECT_EQ(d.cursors().cursor(1).x, 1u);  // 510 + 3 wraps
  EXPECT_EQ(d.cursors().cursor(1).y, 5u);
  d.trackball(-2, 10);
  EXPECT_EQ(d.cursors().cursor(1).x, 511u);
  EXPECT_EQ(d.cursors().cursor(1).y, 15u);
  run(d, {enc::LPR(4, 2)});
  EXPECT_FALSE(d.cursors().cursor(0).white);
  EXPECT_TRUE(d.cursors().cursor(1).white);
}

TEST(ZoomPan, RegisterAndPoint) {
  Device d;
  // PGPLOT GR273 initial values: LPR 0, LPA 0, LPD 0xFF, LPD 0xFF; then enable the cursor.
  run(d,
      {enc::SPD(spd::ZOOM), enc::LPR(0, 0), enc::LPA(0), enc::LPD(0xFF), enc::LPD(0xFF), 0xC020});
  EXPECT_EQ(d.zoomPan().x(), 255u);
  EXPECT_EQ(d.zoomPan().y(), 255u);
  EXPECT_TRUE(d.zoomPan().cursorOn());
  EXPECT_FALSE(d.zoomPan().enabled());
  run(d, {enc::LPR(0, 010 | 3)});
  EXPECT_TRUE(d.zoomPan().enabled());
  EXPECT_EQ(d.zoomPan().factor(), 8u);
  run(d, {enc::LPR(0, 010 | 1 | 04)});
  EXPECT_EQ(d.zoomPan().factor(), 2u);
  EXPECT_TRUE(d.zoomPan().wrap());
}

TEST(ZoomPan, AbsentInMaryland) {
  Device d(Config::maryland());
  run(d, {enc::SPD(spd::ZOOM), enc::LPR(0, 011)});
  EXPECT_EQ(d.counters().eventsOf(EventKind::AbsentPeripheral), 1u);
  EXPECT_EQ(d.counters().eventsOf(EventKind::PeripheralRegister), 1u);
  EXPECT_FALSE(d.zoomPan().enabled());
}

TEST(MemoryReadback, StepsByLumAndMasksByLsm) {
  // grrow: LDC, LSM, LUM|EBA, LEA, LEB, LLA, SPD|0400, RPD, then n words.
  Device d;
  run(d, {enc::LDC(1), enc::LUM(lum::EBA), enc::LEB(1), enc::LEA(10), enc::LLA(5), enc::WID(0123),
          enc::WID(0377), enc::WID(7)});
  run(d, {enc::LSM(0370), enc::LEA(10), enc::SPD(spd::MEMORY), enc::RPD()});
  EXPECT_EQ(readWords(d, 3), (std::vector<Word>{0120, 0370, 0}));
  EXPECT_EQ(d.registers().Ea, 13u);
  EXPECT_EQ(d.counters().readbackWords, 3u);
}

TEST(MemoryReadback, SeveralChannelsAreOred) {
  Device d;
  run(d, {enc::LDC(1), enc::WID(0101), enc::LDC(2), enc::WID(0030), enc::LDC(3),
          enc::SPD(spd::MEMORY), enc::RPD()});
  EXPECT_EQ(readWords(d, 1), (std::vector<Word>{0131}));
  Config c = Config::standard();
  c.readbackOr = false;
  Device l(c);
  run(l, {enc::LDC(1), enc::WID(0101), enc::LDC(2), enc::WID(0030), enc::LDC(3),
          enc::SPD(spd::MEMORY), enc::RPD()});
  EXPECT_EQ(readWords(l, 1), (std::vector<Word>{0101}));
}

TEST(MemoryReadback, MarylandReadsTwelveBits) {
  Device d(Config::maryland());
  run(d, {enc::LDC(3), enc::WID(07531), enc::SPD(spd::MEMORY), enc::RPD()});
  EXPECT_EQ(readWords(d, 1), (std::vector<Word>{07531}));
}

TEST(Readback, ACommandEndsIt) {
  Device d;
  run(d, {enc::SPD(spd::MEMORY), enc::RPD(), enc::NOP()});
  EXPECT_EQ(readWords(d, 2), (std::vector<Word>{0, 0}));
  EXPECT_EQ(d.counters().eventsOf(EventKind::ReadbackUnavailable), 1u);
}

TEST(Readback, HandlerSeesTheWords) {
  Device d;
  std::vector<Word> seen;
  d.setReadbackHandler([&](std::span<const Word> w) { seen.assign(w.begin(), w.end()); });
  run(d, {enc::SPD(spd::LOOKUP), enc::LPA(9), enc::RPD()});
  readWords(d, 2);
  EXPECT_EQ(seen, (std::vector<Word>{0100011, 0100012}));
}

TEST(Interrupts, EnterWordOrStall) {
  Device d;
  run(d, {enc::SPD(spd::INTRP), enc::RPD()});
  EXPECT_EQ(readWords(d, 1), (std::vector<Word>{0}));
  EXPECT_EQ(d.counters().eventsOf(EventKind::StalledRead), 1u);
  d.pressEnter();
  run(d, {enc::RPD()});
  EXPECT_EQ(readWords(d, 1), (std::vector<Word>{04}));
  EXPECT_FALSE(d.interruptPending());
}

TEST(ByteUnpacker, ImagePairsInBothOrders) {
  // Utah: SPD 0121000, LEA, LEB 1, LLA, LUM A_AB, LPR|(1<<9)|n (low byte first), n words.
  Device d;
  run(d, {enc::LDC(1), enc::SPD(spd::UNPACK), enc::LEA(10), enc::LEB(1), enc::LLA(20),
          enc::LUM(lum::EBA), enc::LPR(1, 2), 0x0201, 0x0403});
  EXPECT_EQ(px(d, 0, 10, 20), 1u);
  EXPECT_EQ(px(d, 0, 11, 20), 2u);
  EXPECT_EQ(px(d, 0, 12, 20), 3u);
  EXPECT_EQ(px(d, 0, 13, 20), 4u);
  EXPECT_EQ(d.counters().unpackedBytes, 4u);
  EXPECT_EQ(d.counters().unpackerWords, 2u);
  run(d, {enc::LEA(10), enc::LPR(0, 2), 0x0506, 0x0708});  // high byte first
  EXPECT_EQ(px(d, 0, 10, 20), 5u);
  EXPECT_EQ(px(d, 0, 11, 20), 6u);
  EXPECT_EQ(px(d, 0, 13, 20), 8u);
}

TEST(ByteUnpacker, OddByteDropsTheLastByte) {
  Device d;
  run(d, {enc::LDC(1), enc::SPD(spd::UNPACK), enc::LUM(lum::EBA), enc::LEB(1),
          enc::LPR(1, 0400 | 2), 0x0201, 0x0403, enc::WID(9)});
  EXPECT_EQ(px(d, 0, 0, 0), 1u);
  EXPECT_EQ(px(d, 0, 1, 0), 2u);
  EXPECT_EQ(px(d, 0, 2, 0), 3u);
  EXPECT_EQ(px(d, 0, 3, 0), 9u);  // the word after the data is a command again
}

TEST(ByteUnpacker, DataWordsAreNotCommands) {
  // While the count runs, words are bytes whatever their opcode bits: NON (0xF000) is 0x00, 0xF0.
  Device d;
  run(d, {enc::LDC(1), enc::SPD(spd::UNPACK), enc::LUM(lum::EBA), enc::LEB(1), enc::LPR(1, 1),
          enc::NON(), enc::NON()});
  EXPECT_EQ(px(d, 0, 0, 0), 0u);
  EXPECT_EQ(px(d, 0, 1, 0), 0360u);
  EXPECT_EQ(d.counters().executedOf(grinnell::protocol::Opcode::NON), 1u);
  EXPECT_FALSE(d.unpacker().active());
}

TEST(ByteUnpacker, AlphanumericAndGraphicBytes) {
  Device a, b;
  run(a, {enc::LDC(1), enc::LSM(0377), enc::LWM(lwm::Z), enc::LUM(lum::EBA), enc::LEB(7),
          enc::SPD(spd::UNPACK), enc::LPR(6, 1),
          Word('T' << 8 | 'L')});  // ABYTES&~SWTBYT (reg 6): high byte first
  run(b, {enc::LDC(1), enc::LSM(0377), enc::LWM(lwm::Z), enc::LUM(lum::EBA), enc::LEB(7),
          enc::WAC('T'), enc::WAC('L')});
  EXPECT_TRUE(std::equal(a.memory().plane(0).begin(), a.memory().plane(0).end(),
                         b.memory().plane(0).begin()));
  EXPECT_EQ(a.registers().Ea, 14u);
  Device g;
  run(g, {enc::LDC(1), enc::LSM(0377), enc::LWM(lwm::Z), enc::LUM(lum::EBA), enc::LEB(8),
          enc::SPD(spd::UNPACK), enc::LPR(5, 1), 0x0180});  // GBYTES, low first: 0x80 then 0x01
  EXPECT_EQ(px(g, 0, 0, 0), 0377u);
  EXPECT_EQ(px(g, 0, 15, 0), 0377u);
  EXPECT_EQ(count(g, 0, 0377), 2);
}

TEST(SelectedCards, OneCardTakingACommandIsEnough) {
  // it1.c keeps SPD|ITESTS|UNPACK selected: LPR reaches the unpacker; the self-test has none.
  Device d;
  run(d, {enc::LDC(1), enc::SPD(spd::ITESTS | spd::UNPACK), enc::LPR(1, 1), 0x0102});
  EXPECT_EQ(d.counters().totalEvents(), 0u);
  EXPECT_EQ(px(d, 0, 0, 0), 1u);  // LUM 0: both bytes land on (0, 0), low byte (2) first
}

// Test 1 is it1.c's screen (sys/it1.c lines 8-223), worked out by hand from its words.
TEST(SelfTest, TestOneDrawsIt1sScreen) {
  Device d(Config::maryland());
  run(d, {enc::LEA(77), enc::SPD(spd::ITESTS), enc::LPA(0)});
  // The frame (lines 159-170): x 0 lines 0-479, lines 478-479, x 511 lines 1-478, lines 0-1,
  // in every channel (LDC 0777).
  EXPECT_EQ(px(d, 0, 0, 0), 0377u);
  EXPECT_EQ(px(d, 1, 0, 479), 017u);
  EXPECT_EQ(px(d, 2, 511, 240), 1u);
  EXPECT_EQ(px(d, 0, 511, 478), 0377u);
  EXPECT_EQ(px(d, 0, 300, 1), 0377u);
  EXPECT_EQ(px(d, 0, 300, 2), 0u);
  EXPECT_EQ(px(d, 0, 300, 480), 0u);
  // The light rules (lines 150-158): ERL under LIGHT sets every bit of lines 56, 55, 418, 419.
  EXPECT_EQ(px(d, 0, 200, 55), 0377u);
  EXPECT_EQ(px(d, 1, 200, 56), 017u);
  EXPECT_EQ(px(d, 2, 300, 418), 1u);
  EXPECT_EQ(px(d, 0, 300, 419), 0377u);
  EXPECT_EQ(px(d, 0, 300, 417), 0u);
  // The dots (lines 171-189): WID 1 << n at x 164 + 28n, line 26, doubled; 02000 at 451, 04000
  // at 493; the "any" overlay takes each.
  EXPECT_EQ(px(d, 0, 164, 26), 1u);
  EXPECT_EQ(px(d, 0, 165, 27), 1u);
  EXPECT_EQ(px(d, 2, 164, 26), 1u);
  EXPECT_EQ(px(d, 0, 166, 26), 0u);
  EXPECT_EQ(px(d, 1, 416, 26), 2u);
  EXPECT_EQ(px(d, 1, 451, 27), 4u);
  EXPECT_EQ(px(d, 1, 494, 27), 010u);
  // The final modes (lines 216-223) and the position after the 21 characters of
  // "480 X 512  RESOLUTION" (109 + 21 x 14; lines 204-215 give two spaces before RESOLUTION).
  const auto& r = d.registers();
  EXPECT_EQ(r.Ea, 403u);
  EXPECT_EQ(r.La, 165u);
  EXPECT_EQ(r.LDC, 0u);
  EXPECT_EQ(r.LSM, 0u);
  EXPECT_EQ(r.LWM, unsigned(lwm::VCURSOR));
  EXPECT_EQ(r.LUM, 0u);
  EXPECT_EQ(r.SPD, unsigned(spd::ITESTS));  // the host's selection is kept
  EXPECT_EQ(d.counters().totalEvents(), 0u);
  EXPECT_EQ(d.counters().executedOf(grinnell::protocol::Opcode::WAC),
            0u);  // internal words uncounted
}

// Test 4 is it4.c's screen (sys/it4.c lines 7-164): bar k (x 16 + 30k to 45 + 30k, lines 66-388)
// holds k x 0421; band n (lines 66 + 47n to 106 + 47n) clears its LSM's bits under LIGHT.
TEST(SelfTest, TestFourDrawsIt4sBarsAndBands) {
  Device d(Config::maryland());
  run(d, {enc::SPD(spd::ITESTS), enc::LPA(3), enc::SPD(0)});
  for (unsigned k = 0; k < 16; ++k) {
    EXPECT_EQ(px(d, 0, 16 + 30 * k, 80), k * 021u) << k;  // band 0: LSM 0 clears nothing
    EXPECT_EQ(px(d, 1, 45 + 30 * k, 106), k) << k;
  }
  // Bar 7 (x 226-255) in bands 1-6: 0167 / 7 without blue, green, blue+green, red, ...
  const unsigned low[7] = {0167, 0167, 07, 07, 0160, 0160, 0};
  const unsigned high[7] = {7, 0, 7, 0, 7, 0, 7};
  for (unsigned n = 0; n < 7; ++n) {
    EXPECT_EQ(px(d, 0, 240, 66 + 47 * n + 20), low[n]) << n;
    EXPECT_EQ(px(d, 1, 240, 66 + 47 * n + 20), high[n]) << n;
  }
  EXPECT_EQ(px(d, 0, 12, 109), 0377u);  // a white line (lines 109-116), La - 1 and La
  EXPECT_EQ(px(d, 0, 100, 108), 0u);    // black beside it (lines 117-132)
  EXPECT_EQ(px(d, 0, 100, 111), 0u);
  EXPECT_EQ(px(d, 0, 12, 200), 0377u);  // the verticals at 12 and 499 (lines 133-139)
  EXPECT_EQ(px(d, 0, 499, 300), 0377u);
  EXPECT_EQ(px(d, 2, 240, 80), 0u);  // the bars go to channels 0 and 1 only (LDC 3)
  const auto& r = d.registers();
  EXPECT_EQ(r.LSM, 0u);
  EXPECT_EQ(r.LDC, 0u);
  EXPECT_EQ(r.LWM, unsigned(lwm::LIGHT));
  EXPECT_EQ(r.La, 395u);  // 66 + 7 x 47
}

TEST(SelfTest, TheDefaultUnitGetsTheSameWords) {
  // LDC 3 names the default unit's red and green channels; it1.c's WID 04000 (data bit 11, which
  // no 8-bit channel stores) is the card's own word and no event.
  Device d;
  run(d, {enc::SPD(spd::ITESTS), enc::LPA(3)});
  EXPECT_EQ(px(d, 0, 46, 80), 021u);
  EXPECT_EQ(px(d, 1, 46, 80), 021u);
  EXPECT_EQ(px(d, 2, 46, 80), 0u);
  run(d, {enc::LPA(0)});
  EXPECT_EQ(px(d, 3, 0, 240), 1u);  // the frame in the overlay (LDC bit 3)
  EXPECT_EQ(px(d, 2, 0, 479), 0377u);
  EXPECT_EQ(px(d, 0, 0, 480), 0u);  // the 480-line layout on the 512-line unit
  EXPECT_EQ(d.counters().totalEvents(), 0u);
}

TEST(SelfTest, TestsTwoAndThreeOnlyInitialise) {
  Device d;
  run(d, {enc::LDC(1), enc::WID(5), enc::SPD(spd::ITESTS), enc::LPA(1)});
  EXPECT_EQ(px(d, 0, 0, 0), 0u);
  EXPECT_EQ(d.counters().eventsOf(EventKind::SelfTest), 1u);
  run(d, {enc::LPA(4)});
  EXPECT_EQ(d.counters().eventsOf(EventKind::PeripheralAddress), 1u);
}

}  // namespace
