// The display processor's registers: loads, modulo-512 arithmetic, the LUM/SLU update modes,
// scroll, the W bit (gmr27-sources.md, "Update mode", "The W bit" and "Register loads").
#include <gtest/gtest.h>

#include "device_helpers.h"

namespace {

using namespace grinnell_test;

TEST(Registers, PowerOnState) {
  Device d;
  const auto& r = d.registers();
  EXPECT_EQ(r.Ea, 0u);
  EXPECT_EQ(r.La, 0u);
  EXPECT_EQ(r.LWM, 0u);
  EXPECT_EQ(r.LUM, 0u);
  EXPECT_EQ(r.LDC, 0u);
  EXPECT_EQ(r.LSM, 07777u);
  EXPECT_EQ(r.SPD, 0u);
  EXPECT_EQ(r.scroll, 0u);
}

TEST(Registers, LoadsAreNineBits) {
  Device d;
  run(d,
      {enc::LEA(0), enc::LEB(0777), enc::LEC(0123), enc::LLA(0777), enc::LLB(1), enc::LLC(0456)});
  const auto& r = d.registers();
  EXPECT_EQ(r.Ea, 0u);
  EXPECT_EQ(r.Eb, 0777u);
  EXPECT_EQ(r.Ec, 0123u);
  EXPECT_EQ(r.La, 0777u);
  EXPECT_EQ(r.Lb, 1u);
  EXPECT_EQ(r.Lc, 0456u);
}

TEST(Registers, RelativeLoadsWrapModulo512) {
  Device d;
  run(d, {enc::LEA(0500), enc::LER(0400), enc::LLA(1), enc::LLR(0777)});
  EXPECT_EQ(d.registers().Ea, 0100u);  // 0500 + 0400 = 01100 -> 0100
  EXPECT_EQ(d.registers().La, 0u);     // 1 + (-1)
  run(d, {enc::LER(0777), enc::LLR(0777)});
  EXPECT_EQ(d.registers().Ea, 077u);
  EXPECT_EQ(d.registers().La, 0777u);
}

TEST(Registers, It1CarriageReturnAndLineFeed) {
  // it1.c: SLU|LBA|EC with La 456, Lb -18, Ec 88 gives La 438 and Ea 88.
  Device d;
  run(d, {enc::LLA(456), enc::LLB(0777 & unsigned(-18)), enc::LEC(88), enc::LEA(300),
          enc::SLU(lum::LBA | lum::EC)});
  EXPECT_EQ(d.registers().La, 438u);
  EXPECT_EQ(d.registers().Ea, 88u);
  // it1.c: LEC|(ALL9 & -280), SLU|LC|ECA moves Ea from 424 to 144; La := Lc.
  run(d,
      {enc::LEA(424), enc::LEC(0777 & unsigned(-280)), enc::LLC(77), enc::SLU(lum::LC | lum::ECA)});
  EXPECT_EQ(d.registers().Ea, 144u);
  EXPECT_EQ(d.registers().La, 77u);
}

TEST(Registers, EveryUpdateModeField) {
  struct Case {
    unsigned bits, ea, la;
  };
  // Start: Ea 500, Eb 20, Ec 7; La 3, Lb 510 (-2), Lc 9.
  const Case cases[] = {
      {0, 500, 3},
      {lum::EC, 7, 3},
      {lum::EBA, (500 + 20) & 511, 3},
      {lum::ECA, 507, 3},
      {lum::LC, 500, 9},
      {lum::LBA, 500, 1},
      {lum::LCA, 500, 12},
      {lum::EBA | lum::LBA, 8, 1},
  };
  for (const Case& c : cases) {
    Device d;
    run(d, {enc::LEA(500), enc::LEB(20), enc::LEC(7), enc::LLA(3), enc::LLB(510), enc::LLC(9),
            enc::SLU(c.bits)});
    EXPECT_EQ(d.registers().Ea, c.ea) << c.bits;
    EXPECT_EQ(d.registers().La, c.la) << c.bits;
  }
}

TEST(Registers, ScrollHomeDownUpWrap) {
  Device d;
  run(d, {enc::SLU(lum::SUP)});
  EXPECT_EQ(d.registers().scroll, 511u);
  run(d, {enc::SLU(lum::SDOWN), enc::SLU(lum::SDOWN), enc::SLU(lum::SINHBT | lum::SDOWN)});
  EXPECT_EQ(d.registers().scroll, 2u);
  run(d, {enc::SLU(lum::SHOME)});
  EXPECT_EQ(d.registers().scroll, 0u);
}

TEST(Registers, LumAppliesAfterEachWidNotAfterLoads) {
  Device d;
  run(d, {enc::LDC(1), enc::LUM(lum::EBA | lum::LBA), enc::LEB(2), enc::LLB(3), enc::LEA(10),
          enc::LLA(20)});
  EXPECT_EQ(d.registers().Ea, 10u);
  run(d, {enc::WID(1), enc::WID(2)});
  EXPECT_EQ(d.registers().Ea, 14u);
  EXPECT_EQ(d.registers().La, 26u);
  EXPECT_EQ(px(d, 0, 10, 20), 1u);
  EXPECT_EQ(px(d, 0, 12, 23), 2u);
}

TEST(Registers, WBitLoadsThenWrites) {
  // PGPLOT's line: LEA x0, LEB dx, LLA y0, LLB|W dy draws with EGW after loading Lb.
  Device d;
  run(d, {enc::LDC(1), enc::LSM(5), enc::LWM(lwm::Z), enc::LEA(10), enc::LEB(2), enc::LLA(30),
          enc::LLB(1, true)});
  EXPECT_EQ(d.registers().Lb, 1u);
  EXPECT_EQ(count(d, 0, 5), 6);  // the box 10..12 x 30..31
  EXPECT_EQ(px(d, 0, 12, 31), 5u);
  EXPECT_EQ(d.counters().executedOf(grinnell::protocol::Opcode::EGW), 0u);
  EXPECT_EQ(d.counters().executedOf(grinnell::protocol::Opcode::LLB), 1u);
}

TEST(Registers, ResetRestoresPowerOn) {
  Device d;
  run(d, {enc::LDC(1), enc::LEA(5), enc::WID(9), enc::SLU(lum::SUP)});
  d.reset();
  EXPECT_EQ(d.registers().Ea, 0u);
  EXPECT_EQ(d.registers().scroll, 0u);
  EXPECT_EQ(px(d, 0, 5, 0), 0u);
  EXPECT_EQ(d.counters().words, 0u);
}

TEST(Device, ACopyWritesIntoItsOwnMemory) {
  Device a;
  run(a, {enc::LDC(1), enc::WID(1)});  // a's write plan now points into a's planes
  Device b = a;
  run(b, {enc::LEA(5), enc::WID(2)});
  EXPECT_EQ(px(b, 0, 5, 0), 2u);
  EXPECT_EQ(px(a, 0, 5, 0), 0u);
  EXPECT_EQ(px(b, 0, 0, 0), 1u);
}

}  // namespace
