// The internal self-test card (SPD 04000): LPA n runs internal test n + 1. Each test loads the
// lookup table, resets the registers and initialises the memory; tests 1 and 4 then draw their
// screens, which the device draws with its own command words.
//
// Models: fact sheet section 5.4 "Internal self-test" (gtest.6: "performs the four internal
// hardware tests ... to load the lookup table, reset the device registers and initialize the
// device memory"; test 1 and test 4 screens as UMD's it1.c and it4.c re-create them).
// Sources: fact sheet sections 5.4 and 8 (it1.c frame chain and text, it4.c grey bars).
// Not emulated: tests 2 and 3 (no source describes them: they only initialise); the exact layout
// of the real screens. UNVERIFIED: the layouts below follow the descriptions, not the hardware.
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

void text(std::vector<Word>& w, unsigned x, unsigned y, std::string_view s) {
  w.push_back(enc::LEA(x));
  w.push_back(enc::LLA(y));
  for (char c : s) w.push_back(enc::WAC(unsigned(static_cast<unsigned char>(c))));
}

unsigned allChannels(const Config& c) { return (1u << c.channels.size()) - 1u; }

unsigned imageChannels(const Config& c) {
  unsigned m = 0;
  for (std::size_t i = 0; i < c.channels.size(); ++i) {
    if (c.channels[i].role != ChannelRole::Overlay) m |= 1u << i;
  }
  return m;
}

// The frame round the displayed screen, drawn with it1.c's chain of rectangles under LUM
// LBA|EBA (fact sheet section 4.3), with the right edge's Lb chosen so that its end wraps to 1.
void frame(std::vector<Word>& w, unsigned lines) {
  w.insert(w.end(), {enc::LWM(0), enc::LUM(lum::LBA | lum::EBA), enc::LEA(0), enc::LLA(0),
                     enc::LEB(0), enc::LLB(lines - 1, true), enc::LLB(0777), enc::LEB(0777, true),
                     enc::LEB(0), enc::LLB((3u - lines) & 0777u, true), enc::LLB(0777),
                     enc::LEB(1, true)});
}

std::vector<Word> screen1(const Config& c) {
  const unsigned lines = unsigned(c.displayedLines);
  const unsigned top = lines - 1;
  std::vector<Word> w{enc::LDC(allChannels(c)), enc::LSM(07777)};
  frame(w, lines);
  // Titles, double size, advancing 14 per character.
  w.insert(w.end(), {enc::LWM(lwm::H | lwm::W), enc::LUM(lum::EBA), enc::LEB(14)});
  text(w, 60, top - 32, "GRINNELL SYSTEMS CORPORATION");
  text(w, 88, top - 56, "GMR-27 DISPLAY GENERATOR");
  text(w, 144, top - 80, "INTERNAL TEST #1");
  // Separator rules: ERL with LIGHT lights whole lines.
  w.insert(w.end(), {enc::LWM(lwm::LIGHT), enc::LLA(top - 90), enc::ERL(), enc::LLA(55), enc::ERL()});
  // One label per subchannel (drawn with that bit plane) and per channel (drawn in it).
  w.insert(w.end(), {enc::LWM(0), enc::LEB(7)});
  for (unsigned n = 0; n < 12; ++n) {
    const std::string label = "SUBCHANNEL " + std::to_string(n);
    w.push_back(enc::LSM(1u << n));
    text(w, 40, top - 120 - 20 * n, label);
  }
  w.push_back(enc::LSM(07777));
  for (unsigned n = 0; n < 12; ++n) {
    const std::string label = "CHANNEL " + std::to_string(n);
    w.push_back(enc::LDC(1u << n));
    text(w, 300, top - 120 - 20 * n, label);
  }
  w.push_back(enc::LDC(allChannels(c)));
  const std::string config = "CONFIGURATION " + std::to_string(lines) + " X 512 RESOLUTION";
  w.push_back(enc::LWM(lwm::H | lwm::W));
  w.push_back(enc::LEB(14));
  text(w, 18, 20, config);
  return w;
}

std::vector<Word> screen4(const Config& c) {
  const unsigned lines = unsigned(c.displayedLines);
  const unsigned top = lines - 1;
  const unsigned image = imageChannels(c);
  std::vector<Word> w{enc::LDC(allChannels(c)), enc::LSM(07777)};
  frame(w, lines);
  w.insert(w.end(), {enc::LDC(image), enc::LWM(lwm::H | lwm::W), enc::LUM(lum::EBA), enc::LEB(14)});
  text(w, 144, top - 32, "INTERNAL TEST #4");
  text(w, 116, top - 56, "COLOR -- GREYSCALE");
  // Sixteen grey bars, LSM = k x 0421, 30 elements apart (LUM ECA, Ec = 30), drawn without Z.
  w.insert(w.end(), {enc::LWM(0), enc::LUM(lum::ECA), enc::LEC(30), enc::LEA(16), enc::LLA(top - 300),
                     enc::LEB(23), enc::LLB(200)});
  for (unsigned k = 0; k < 16; ++k) {
    w.push_back(enc::LSM(k * 0421u));
    w.push_back(enc::EGW());
  }
  // White horizontal lines every 47 lines (LUM LCA), then black lines just under and over them.
  w.insert(w.end(), {enc::LSM(07777), enc::LUM(lum::LCA), enc::LLC(47), enc::LEA(0), enc::LEB(0777),
                     enc::LLB(0)});
  for (unsigned start : {80u, 79u, 81u}) {
    w.push_back(enc::LWM(start == 80u ? lwm::V : lwm::V | lwm::LIGHT));
    w.push_back(enc::LLA(start));
    for (int k = 0; k < 3; ++k) w.push_back(enc::EGW());
  }
  // Primary-colour bars: it4.c's LSM values on the 4:4:4 unit; channel selections on the
  // three-channel unit.
  w.insert(w.end(), {enc::LWM(lwm::Z), enc::LUM(lum::ECA), enc::LEC(64), enc::LEA(32),
                     enc::LLA(top - 360), enc::LEB(55), enc::LLB(40)});
  if (c.video == VideoPath::Packed444) {
    for (unsigned lsm : {0u, 07400u, 00360u, 07760u, 00017u, 07417u, 00377u}) {
      w.push_back(enc::LSM(lsm));
      w.push_back(enc::EGW());
    }
  } else {
    for (unsigned ldc : {0u, 4u, 2u, 6u, 1u, 5u, 3u}) {
      w.insert(w.end(), {enc::LUM(0), enc::LDC(image), enc::LSM(0), enc::EGW(), enc::LUM(lum::ECA),
                         enc::LDC(ldc), enc::LSM(07777), enc::EGW()});
    }
  }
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
  auto initialise = [&] {
    m_reg = Registers{};
    m_reg.LSM = 07777;
    m_reg.SPD = spd;
    m_widPlan.valid = m_graphicPlan.valid = false;
  };
  initialise();
  m_maps.reset();
  m_grey = false;
  m_memory.clear();
  rebuildPackedVideo();
  if (v == 1 || v == 2) {
    report(EventKind::SelfTest, "internal test " + std::to_string(v + 1) + " is shown as its initial screen only");
    return;
  }
  const std::vector<Word> words = v == 0 ? screen1(m_config) : screen4(m_config);
  m_internal = true;
  for (Word w : words) executeCommand(w);
  m_internal = false;
  initialise();
}

}  // namespace grinnell::device
