// The internal self-test card (SPD 04000): LPA n runs internal test n + 1. Each test loads the
// lookup table, resets the registers and initialises the memory; tests 1 and 4 then draw their
// screens, which the device draws with its own command words.
//
// Models: the card as gtest.6 describes it, and the screens of tests 1 and 4 word for word as
// UMD's it1.c and it4.c re-create them on the host; the registers are left as those words leave
// them (LDC 0 and LSM 0 at the end of both).
// Sources: docs/reference/gmr27-sources.md, "Internal self-test" (gtest.6; sys/it1.c lines 8-223;
// sys/it4.c lines 7-164; sys/f1.c to f5.c); "Byte unpacker" (it1.c's character words).
// Not emulated: tests 2 and 3 (no source describes their screens: they show the initial screen
// only, and a note says so); the real tests' repetition (it1.c and it4.c write their screens
// again and again until stopped: the device draws each once).
// UNVERIFIED: the screens are UMD's re-creations for their 480-line 4:4:4 unit; every unit gets
// the same words (on the default unit the channel bits name its own channels).
#include <string>
#include <string_view>
#include <vector>

#include <grinnell/device/device.h>
#include <grinnell/protocol/encode.h>
#include <grinnell/protocol/mode_bits.h>

namespace grinnell::device {
namespace {

namespace enc = protocol::encode;
namespace lwm = protocol::lwm;
namespace lum = protocol::lum;

constexpr unsigned ALL12 = 07777u;
constexpr unsigned ALL9 = 0777u;
constexpr unsigned minus(unsigned v) { return (512u - v) & ALL9; }  // a 9-bit negative operand

// Characters at the position the registers hold, each advancing by the update mode. it1.c sends
// its titles as byte-unpacker pairs; the card draws the same characters directly.
void text(std::vector<Word>& w, std::string_view s) {
  for (char c : s) w.push_back(enc::WAC(unsigned(static_cast<unsigned char>(c))));
}

// it1.c lines 8-63: set-up, erase, and the three title lines at 456, 438 and 420.
void it1Titles(std::vector<Word>& w) {
  w.insert(w.end(),
           {enc::LDC(ALL12), enc::LSM(ALL12), enc::LWM(lwm::H | lwm::W), enc::LUM(lum::EBA),
            enc::ERS(), enc::SLU(lum::SHOME), enc::LEA(60), enc::LEB(14), enc::LEC(88),
            enc::LLA(456), enc::LLB(minus(18)), enc::LLC(420)});
  text(w, "GRINNELL SYSTEMS CORPORATION");
  w.push_back(enc::SLU(lum::LBA | lum::EC));
  text(w, "GMR-27 DISPLAY GENERATOR");
  w.insert(w.end(),
           {enc::LEC(minus(280)), enc::SLU(lum::LC | lum::ECA), enc::LUM(lum::ECA), enc::LEC(14)});
  text(w, "INTERNAL TEST #1");
}

// it1.c lines 64-148: "SUBCHANNEL 0".."11" at line 4, each digit drawn with LSM selecting that
// bit plane, and "CHANNEL 0".."11" at line 32, each drawn with LDC selecting that channel.
void it1Rows(std::vector<Word>& w) {
  w.insert(w.end(),
           {enc::LEA(4), enc::LLA(4), enc::LLC(28), enc::LWM(lwm::LIGHT | lwm::H | lwm::W)});
  text(w, "SUBCHANNEL");
  w.insert(w.end(), {enc::LER(14), enc::LWM(lwm::H | lwm::W), enc::LEC(28)});
  for (unsigned n = 0; n < 10; ++n) w.insert(w.end(), {enc::LSM(1u << n), enc::WAC('0' + n)});
  w.insert(w.end(), {enc::LEC(14), enc::LSM(02000), enc::WAC('1'), enc::WAC('0'),
                     enc::SLU(lum::EBA), enc::LSM(04000), enc::WAC('1'), enc::WAC('1')});
  w.insert(w.end(), {enc::LEA(46), enc::SLU(lum::LCA), enc::LSM(ALL12), enc::LEC(14),
                     enc::LWM(lwm::LIGHT | lwm::H | lwm::W)});
  text(w, "CHANNEL");
  w.insert(w.end(), {enc::LER(14), enc::LWM(lwm::H | lwm::W), enc::LEC(28)});
  for (unsigned n = 0; n < 10; ++n) w.insert(w.end(), {enc::LDC(1u << n), enc::WAC('0' + n)});
  w.insert(w.end(), {enc::LDC(02000), enc::LEC(14), enc::WAC('1'), enc::WAC('0'), enc::LER(14),
                     enc::LDC(04000), enc::WAC('1'), enc::WAC('1')});
}

// it1.c lines 149-170: light rules at lines 56, 55, 418 and 419, and the frame: one chain of
// rectangles under LUM LBA|EBA whose end points wrap modulo 512.
void it1Frame(std::vector<Word>& w) {
  w.insert(w.end(),
           {enc::LLR(24), enc::LWM(lwm::LIGHT | lwm::W | lwm::H), enc::LDC(ALL9), enc::ERL(),
            enc::LLA(55), enc::ERL(), enc::LLA(418), enc::ERL(), enc::LLA(419), enc::ERL()});
  w.insert(w.end(),
           {enc::LWM(lwm::W | lwm::H), enc::LEA(0), enc::LLA(0), enc::LEB(0),
            enc::LUM(lum::LBA | lum::EBA), enc::LLB(479, true), enc::LLB(ALL9), enc::LEB(511, true),
            enc::LEB(0), enc::LLB(35, true), enc::LLB(ALL9), enc::LEB(1, true)});
}

// it1.c lines 171-223: one double-size WID dot per bit plane at line 26, the configuration text,
// and the final modes.
void it1Dots(std::vector<Word>& w) {
  w.insert(w.end(), {enc::LUM(lum::ECA), enc::LEC(28), enc::LEA(0244), enc::LLA(032)});
  for (unsigned n = 0; n < 10; ++n) w.push_back(enc::WID(1u << n));
  w.insert(w.end(), {enc::LER(7), enc::LEC(42), enc::WID(02000), enc::WID(04000)});
  w.insert(w.end(), {enc::LEA(165), enc::LLA(294), enc::LEC(14)});
  text(w, "CONFIGURATION");
  w.insert(w.end(), {enc::LEA(109), enc::LLA(165)});
  text(w, "480 X 512  RESOLUTION");  // two spaces: the pairs '2 ' and 'R '
  // Lines 218-221 select the lookup table and send two NON words, then SPD ITESTS again: the card
  // leaves the host's selection as it was.
  w.insert(w.end(), {enc::LUM(0), enc::LWM(lwm::VCURSOR), enc::LDC(0), enc::LSM(0)});
}

std::vector<Word> screen1() {
  std::vector<Word> w;
  it1Titles(w);
  it1Rows(w);
  it1Frame(w);
  it1Dots(w);
  return w;
}

// it4.c lines 7-60: the panel cleared by a LIGHT rectangle without Z, then the two titles.
void it4Titles(std::vector<Word>& w) {
  w.insert(w.end(), {enc::LDC(ALL12), enc::LSM(ALL12), enc::LWM(lwm::LIGHT),
                     enc::LUM(lum::LC | lum::EC), enc::SLU(lum::SHOME), enc::LEA(1), enc::LEB(509),
                     enc::LLA(57), enc::LLB(360), enc::LEC(143), enc::LLC(420, true),
                     enc::LWM(lwm::H | lwm::W), enc::LUM(lum::ECA), enc::LEC(14)});
  text(w, "INTERNAL TEST #4");
  w.insert(w.end(), {enc::LDC(ALL12), enc::LWM(lwm::LIGHT | lwm::H | lwm::W), enc::LUM(lum::ECA),
                     enc::LEA(130), enc::LLA(397)});
  text(w, "COLOR -- GREYSCALE");
}

// it4.c lines 61-139: sixteen grey bars LSM k x 0421 side by side (30 wide, 30 apart, Z clear),
// white lines every 47 lines with black ones beside six of them, and two white verticals.
void it4Bars(std::vector<Word>& w) {
  w.insert(w.end(), {enc::LEA(16), enc::LEB(29), enc::LEC(30), enc::LLA(66), enc::LLB(322),
                     enc::LWM(0), enc::LDC(3)});
  for (unsigned k = 0; k < 16; ++k) w.insert(w.end(), {enc::LSM(k * 0421u), enc::EGW()});
  w.insert(w.end(), {enc::LWM(0), enc::LUM(lum::LCA), enc::LEA(12), enc::LEB(487), enc::LLA(63),
                     enc::LLB(ALL9), enc::LLC(47)});
  w.insert(w.end(), 8, enc::EGW());
  w.insert(w.end(), {enc::LWM(lwm::LIGHT), enc::NOP(), enc::LLA(112)});
  w.insert(w.end(), 6, enc::EGW());
  w.push_back(enc::LLA(108));
  w.insert(w.end(), 6, enc::EGW());
  w.insert(w.end(), {enc::LWM(0), enc::LUM(lum::ECA), enc::LEB(0), enc::LEC(487),
                     enc::LLB(184, true), enc::EGW()});
}

// it4.c lines 140-164: seven bands 47 lines apart over the bars, each a LIGHT rectangle whose
// LSM clears those bit planes, so band n is the grey ramp without one colour combination.
void it4Bands(std::vector<Word>& w) {
  w.insert(w.end(), {enc::LDC(3), enc::LEA(14), enc::LEB(482), enc::LEC(0), enc::LLA(66),
                     enc::LLB(40), enc::LLC(47), enc::LWM(lwm::LIGHT), enc::LUM(lum::LCA)});
  for (unsigned lsm : {00000u, 07400u, 00360u, 07760u, 00017u, 07417u, 00377u}) {
    w.insert(w.end(), {enc::LSM(lsm), enc::EGW()});
  }
  w.insert(w.end(), {enc::LSM(0), enc::LDC(0)});
}

std::vector<Word> screen4() {
  std::vector<Word> w;
  it4Titles(w);
  it4Bars(w);
  it4Bands(w);
  return w;
}

}  // namespace

void Device::selfTest(unsigned v) {
  if (v > 3) {
    report(EventKind::PeripheralAddress, "the internal tests are LPA 0-3");
    return;
  }
  if (m_internal) return;  // the test screens never start a test
  const unsigned spd = m_reg.SPD;
  m_reg = Registers{};
  m_reg.LSM = 07777;
  m_reg.SPD = spd;
  m_widPlan.valid = m_graphicPlan.valid = false;
  m_maps.reset();
  m_grey = false;
  m_memory.clear();
  rebuildPackedVideo();
  if (v == 1 || v == 2) {
    report(EventKind::SelfTest,
           "internal test " + std::to_string(v + 1) + " is shown as its initial screen only");
    return;
  }
  // The card's own words are not the host's: they are not counted and cause no events.
  const std::vector<Word> words = v == 0 ? screen1() : screen4();
  m_internal = true;
  for (Word w : words) executeCommand(w);
  m_internal = false;
}

}  // namespace grinnell::device
