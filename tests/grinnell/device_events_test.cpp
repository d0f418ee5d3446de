// Any word stream is safe: events are counted and logged, strict mode halts at the first error
// and never at a note (docs/architecture.md, "Errors").
#include <gtest/gtest.h>

#include <random>

#include "device_helpers.h"

namespace {

using namespace grinnell_test;
using grinnell::device::Event;

TEST(Events, EachKindIsCounted) {
  struct Case {
    std::vector<Word> words;
    EventKind kind;
  };
  const std::vector<Case> cases = {
      {{021777}, EventKind::ReservedBits},  // WGD with bits 9-8
      {{045123}, EventKind::ReservedBits},  // LEA with bit 9
      {{enc::LDC(1), enc::WID(01000)}, EventKind::WidDataRange},
      {{enc::WAC(001)}, EventKind::CharacterOutsideSet},
      {{enc::LPA(0)}, EventKind::NoPeripheral},
      {{enc::SPD(01000 | 0100)}, EventKind::AbsentPeripheral},  // bit 6: no card
      {{enc::SPD(spd::VCNTRL), enc::LPR(3, 0)}, EventKind::PeripheralRegister},
      {{enc::SPD(spd::MEMORY), enc::LPR(0, 0)}, EventKind::PeripheralRegister},
      {{enc::SPD(spd::CURSOR), enc::LPA(9)}, EventKind::PeripheralAddress},
      {{enc::SPD(spd::ZOOM), enc::LPD(01000)}, EventKind::PeripheralData},
      {{enc::SPD(spd::MEMORY | spd::LOOKUP), enc::RPD()}, EventKind::ReadbackConflict},
      {{enc::SPD(spd::VCNTRL), enc::RPD()}, EventKind::ReadbackUnavailable},
      {{enc::SPD(spd::ITESTS), enc::LPA(2)}, EventKind::SelfTest},
  };
  for (const Case& c : cases) {
    Device d;
    std::vector<Event> seen;
    d.setEventHandler([&](const Event& e) { seen.push_back(e); });
    d.execute(c.words);
    EXPECT_EQ(d.counters().eventsOf(c.kind), 1u) << grinnell::device::eventName(c.kind);
    EXPECT_EQ(d.counters().totalEvents(), 1u) << grinnell::device::eventName(c.kind);
    ASSERT_EQ(seen.size(), 1u);
    EXPECT_EQ(seen[0].kind, c.kind);
    EXPECT_EQ(seen[0].wordOffset, c.words.size() - 1);
    EXPECT_EQ(seen[0].word, c.words.back());
    EXPECT_FALSE(seen[0].message.empty());
  }
}

TEST(Events, LegitimateProgramsCauseNone) {
  // NON as -1 (it1.c), LDC 0xFFF (PGPLOT), 256 x NON (PGPLOT's byte-mode cancel), LSM 07777.
  Device d;
  std::vector<Word> w{0177777, enc::LDC(0xFFF), enc::LSM(0xFFF), enc::LWM(lwm::Z | lwm::V)};
  for (int i = 0; i < 256; ++i) w.push_back(enc::NON());
  w.push_back(enc::SPD(0));
  d.execute(w);
  EXPECT_EQ(d.counters().totalEvents(), 0u);
}

TEST(Strict, HaltsAtTheFirstEventAndIgnoresTheRest) {
  Device d;
  d.setStrict(true);
  run(d, {enc::LDC(1), enc::WID(1), 021777, enc::LEA(5), enc::WID(2)});
  ASSERT_TRUE(d.halted());
  EXPECT_EQ(d.haltEvent()->wordOffset, 2u);
  EXPECT_EQ(d.haltEvent()->kind, EventKind::ReservedBits);
  EXPECT_NE(d.haltEvent()->str().find("word 2 (021777 WGD 0377 +01400)"), std::string::npos);
  EXPECT_EQ(d.registers().Ea, 0u);  // LEA 5 was not executed
  EXPECT_EQ(d.counters().words, 3u);
  d.reset();
  EXPECT_FALSE(d.halted());
}

TEST(Strict, HaltsInsideAWidRun) {
  Device d;
  d.setStrict(true);
  run(d, {enc::LDC(1), enc::LUM(lum::EBA), enc::LEB(1), enc::WID(1), enc::WID(2), enc::WID(0400),
          enc::WID(4)});
  ASSERT_TRUE(d.halted());
  EXPECT_EQ(d.haltEvent()->wordOffset, 5u);
  EXPECT_EQ(px(d, 0, 1, 0), 2u);
  EXPECT_EQ(px(d, 0, 3, 0), 0u);
}

TEST(Strict, NotesDoNotHalt) {
  // LPA 1 (internal test 2, UMD's f2.c) and a read of the interrupt card with nothing pending
  // (the driver's wait, gr.c) are valid words the device models only in part.
  Device d;
  d.setStrict(true);
  std::vector<Event> seen;
  d.setEventHandler([&](const Event& e) { seen.push_back(e); });
  run(d, {enc::SPD(spd::ITESTS), enc::LPA(1), enc::SPD(spd::INTRP), enc::RPD()});
  std::vector<Word> out(1);
  d.read(out);
  run(d, {enc::LDC(1), enc::WID(3)});
  EXPECT_FALSE(d.halted());
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].kind, EventKind::SelfTest);
  EXPECT_EQ(seen[0].message, "internal test 2 is shown as its initial screen only");
  EXPECT_EQ(seen[1].kind, EventKind::StalledRead);
  EXPECT_EQ(px(d, 0, 0, 0), 3u);
  for (int k = 0; k < grinnell::device::EVENT_KIND_COUNT; ++k) {
    const EventKind kind = EventKind(k);
    const bool note = kind == EventKind::SelfTest || kind == EventKind::StalledRead;
    EXPECT_EQ(grinnell::device::severityOf(kind),
              note ? grinnell::device::Severity::Note : grinnell::device::Severity::Error)
        << grinnell::device::eventName(kind);
  }
}

TEST(Events, MessagesNameTheirKindAndValues) {
  Device d;
  std::vector<Event> seen;
  d.setEventHandler([&](const Event& e) { seen.push_back(e); });
  // A character code in octal, like the set's range; LPD data too wide for an 8-bit map entry.
  run(d, {enc::WAC(0161), enc::SPD(spd::LOOKUP), enc::LPA(02005), enc::LPD(01777)});
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].str(),
            "word 0 (022161 WAC 0161): character code 0161 is outside the 64-character set "
            "040-0137 [character-outside-set]");
  EXPECT_EQ(seen[1].describe(),
            "LPD data 01777 is wider than the 8-bit colour-map entries: entry 5 of the "
            "green map keeps 0377 [peripheral-data]");
  EXPECT_EQ(d.colourMaps().entry(1, 5), 0377u);
}

TEST(Safety, RandomStreamsKeepInvariants) {
  std::mt19937 rng(27);
  for (int trial = 0; trial < 40; ++trial) {
    Device d(trial % 2 ? Config::maryland() : Config::standard());
    std::vector<Word> w(4000);
    for (Word& x : w) x = Word(rng());
    d.execute(w);
    std::vector<Word> out(5);
    d.read(out);
    const auto& r = d.registers();
    EXPECT_LT(r.Ea, 512u);
    EXPECT_LT(r.La, 512u);
    EXPECT_LT(r.scroll, 512u);
    for (int ch = 0; ch < d.memory().channelCount(); ++ch) {
      const unsigned limit = 1u << d.config().channels[std::size_t(ch)].bits;
      for (std::uint8_t p : d.memory().plane(ch)) ASSERT_LT(p, limit);
    }
    EXPECT_EQ(d.counters().words, 4000u);
    const auto f = d.video();
    EXPECT_EQ(f.rgb.size(), std::size_t(512) * std::size_t(d.displayedLines()) * 3);
  }
}

}  // namespace
