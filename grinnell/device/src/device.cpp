// The display processor: word dispatch, registers, write and update modes.
//
// Models: the command decoder, the registers, the LUM and SLU update, the W bit.
// Sources: docs/reference/gmr27-sources.md, "Word format", "Register loads", "Update mode", "The W
// bit", "Write mode", "Channels and subchannels" and "LSM and pixel writes".
// Not emulated: command timing; SLU's I bit (inhibit scroll timing) has nothing to inhibit.
#include <grinnell/device/device.h>

#include <cstring>

#include <grinnell/protocol/disassembler.h>

namespace grinnell::device {

using protocol::field;
using protocol::Opcode;

namespace {

// The length of the run of WID words from words[0] (opcode bits 15-12 zero), at most n, and the OR
// of their data bits in `outside`. Four words at a time as one 64-bit integer while all four are
// WID words, then one by one.
std::size_t widRunLength(const protocol::Word* words, std::size_t n, unsigned outside,
                         unsigned& bad) {
  constexpr std::uint64_t OPCODES = 0xF000F000F000F000ull;
  std::uint64_t seen = 0;
  std::size_t j = 0;
  for (; j + 4 <= n; j += 4) {
    std::uint64_t four;
    std::memcpy(&four, words + j, sizeof four);
    if ((four & OPCODES) != 0) break;
    seen |= four;
  }
  unsigned b = unsigned(seen | (seen >> 16) | (seen >> 32) | (seen >> 48)) & 0xFFFFu;
  while (j < n && protocol::field<15, 12>(words[j]) == 0) b |= words[j++];
  bad = b & outside;
  return j;
}

}  // namespace

Device::Device(Config config)
    : m_config(std::move(config)),
      m_memory(m_config),
      m_maps(m_config),
      m_packedRgb(m_config.video == VideoPath::Packed444 ? 4096 : 0) {
  reset();
}

void Device::reset() {
  m_reg = Registers{};
  // UNVERIFIED: the power-on registers are not documented; all subchannels selected so that a
  // program that never sends LSM still writes whole pixels.
  m_reg.LSM = 07777;
  m_memory.clear();
  m_maps.reset();
  m_cursors.reset();
  m_zoom.reset();
  m_unpacker.reset();
  m_grey = false;
  m_overlayShown = true;
  m_interrupt = false;
  m_source = Source::None;
  m_counters = Counters{};
  m_word = 0;
  m_wordOffset = 0;
  m_widPlan.valid = m_graphicPlan.valid = false;
  m_halt.reset();
  rebuildPackedVideo();
}

void Device::report(EventKind kind, std::string_view what) {
  if (m_internal) return;  // the self-test card's own words (it1.c's WID 04000 on an 8-bit unit)
  ++m_counters.events[std::size_t(kind)];
  if (!m_onEvent && !m_strict) return;  // build no message nobody reads
  Event e{kind, m_word, m_wordOffset, std::string(what)};
  if (m_onEvent) m_onEvent(e);
  if (m_strict && !m_halt && severityOf(kind) == Severity::Error) m_halt = std::move(e);
}

void Device::execute(Word w) {
  if (m_halt) return;
  m_wordOffset = m_counters.words++;
  m_word = w;
  if (m_unpacker.active()) {
    executeUnpacked(w);
  } else {
    executeCommand(w);
  }
}

void Device::execute(std::span<const Word> words) {
  const std::size_t n = words.size();
  std::size_t i = 0;
  while (i < n && !m_halt) {
    if (m_unpacker.active() || field<15, 12>(words[i]) != 0) {
      execute(words[i++]);
      continue;
    }
    // A run of WID words: check the data once, then write it in one pass.
    unsigned bad = 0;
    const std::size_t j = i + widRunLength(words.data() + i, n - i, widOutsideBits(), bad);
    if (bad != 0) {
      while (i < j && !m_halt) execute(words[i++]);
    } else {
      widRun(words.data() + i, j - i);
      i = j;
    }
  }
}

void Device::executeCommand(Word w) {
  const Opcode op = protocol::opcodeOf(w);
  if (!m_internal) ++m_counters.executed[std::size_t(op)];
  m_source = Source::None;  // any command word ends a readback
  const protocol::OpcodeLayout& l = protocol::layout(op);
  if ((w & l.reservedMask) != 0) {
    report(EventKind::ReservedBits, "bits " + protocol::octal(w & l.reservedMask) + " of " +
                                        std::string(l.mnemonic) + " are unused");
  }
  switch (op) {
    case Opcode::WID: WID(field<11, 0>(w)); break;
    case Opcode::LSM: LSM(field<11, 0>(w)); break;
    case Opcode::WGD: WGD(field<7, 0>(w)); break;
    case Opcode::WAC: WAC(field<6, 0>(w)); break;
    case Opcode::LWM: LWM(field<7, 0>(w)); break;
    case Opcode::LUM: LUM(field<5, 0>(w)); break;
    case Opcode::ERS: ERS(); break;
    case Opcode::ERL: ERL(); break;
    case Opcode::SLU: SLU(field<6, 0>(w)); break;
    case Opcode::EGW: EGW(); break;
    case Opcode::LER:
    case Opcode::LEA:
    case Opcode::LEB:
    case Opcode::LEC:
    case Opcode::LLR:
    case Opcode::LLA:
    case Opcode::LLB:
    case Opcode::LLC: loadRegister(op, field<8, 0>(w), field<10, 10>(w) != 0); break;
    case Opcode::LDC: LDC(field<11, 0>(w)); break;
    case Opcode::NOP: break;
    case Opcode::SPD: SPD(field<11, 0>(w)); break;
    case Opcode::LPA: LPA(field<11, 0>(w)); break;
    case Opcode::LPR: LPR(field<11, 9>(w), field<8, 0>(w)); break;
    case Opcode::LPD: LPD(field<11, 0>(w)); break;
    case Opcode::RPD: RPD(); break;
    case Opcode::NON: break;
  }
}

// UNVERIFIED: while a count is pending every word is data whatever its opcode bits, so PGPLOT's 256
// x NON "cancel byte mode" writes the pending bytes (0x00, 0xF0) as pixels (gmr27-sources.md, "Byte
// unpacker": what the unpacker does with them is unknown).
void Device::executeUnpacked(Word w) {
  ++m_counters.unpackerWords;
  m_source = Source::None;
  std::uint8_t bytes[2];
  const int count = m_unpacker.take(w, bytes);
  for (int k = 0; k < count; ++k) {
    ++m_counters.unpackedBytes;
    switch (m_unpacker.kind()) {
      case ByteUnpacker::Kind::Image: WID(bytes[k]); break;
      case ByteUnpacker::Kind::Graphic: WGD(bytes[k]); break;
      case ByteUnpacker::Kind::Alpha: WAC(bytes[k]); break;
    }
  }
}

void Device::update(unsigned bits) {
  Registers& r = m_reg;
  switch (bits & 3u) {  // EE
    case 1: r.Ea = r.Ec; break;
    case 2: r.Ea = (r.Ea + r.Eb) & 0777u; break;
    case 3: r.Ea = (r.Ea + r.Ec) & 0777u; break;
    default: break;
  }
  switch ((bits >> 2) & 3u) {  // LL
    case 1: r.La = r.Lc; break;
    case 2: r.La = (r.La + r.Lb) & 0777u; break;
    case 3: r.La = (r.La + r.Lc) & 0777u; break;
    default: break;
  }
  // UNVERIFIED: a scroll set in LUM acts after every write like EE and LL (gmr27-sources.md,
  // "Update mode": what it does per write is unknown); the scroll moves only the displayed window,
  // not the addresses writes use.
  switch ((bits >> 4) & 3u) {  // SS
    // UNVERIFIED: "down" moves the picture down one line, so the bottom of the screen shows the
    // next line up; "up" the reverse. The sources show only that gscrl sends one per line.
    case 1: r.scroll = 0; break;
    case 2: r.scroll = (r.scroll + 1u) & 0777u; break;
    case 3: r.scroll = (r.scroll - 1u) & 0777u; break;
    default: break;
  }
}

void Device::LSM(unsigned mask) {
  m_reg.LSM = mask;
  m_widPlan.valid = m_graphicPlan.valid = false;
}

void Device::LWM(unsigned bits) {
  m_reg.LWM = bits;
  m_widPlan.valid = m_graphicPlan.valid = false;
}

void Device::LUM(unsigned bits) { m_reg.LUM = bits; }

void Device::LDC(unsigned mask) {
  // PGPLOT sends LDC 0xFFF on a unit with fewer channels: bits with no channel behind them are
  // simply not written, and are not an event.
  m_reg.LDC = mask;
  m_widPlan.valid = m_graphicPlan.valid = false;
}

void Device::SLU(unsigned bits) { update(bits & 077u); }

void Device::loadRegister(Opcode op, unsigned v, bool w) {
  Registers& r = m_reg;
  switch (op) {
    case Opcode::LER: r.Ea = (r.Ea + v) & 0777u; break;  // modular add: signed or not alike
    case Opcode::LEA: r.Ea = v; break;
    case Opcode::LEB: r.Eb = v; break;
    case Opcode::LEC: r.Ec = v; break;
    case Opcode::LLR: r.La = (r.La + v) & 0777u; break;
    case Opcode::LLA: r.La = v; break;
    case Opcode::LLB: r.Lb = v; break;
    case Opcode::LLC: r.Lc = v; break;
    default: break;
  }
  if (w) EGW();  // GWRITE: "write after loading register"
}

const WritePlan& Device::widPlan() {
  if (!m_widPlan.valid) {
    // UNVERIFIED: LSM masking of WID (switch lsm-masks-wid).
    const unsigned mask = m_config.lsmMasksWid ? m_reg.LSM : 07777u;
    const WritePlan& p = m_widPlan.plan =
        m_memory.plan(m_reg.LDC, mask, m_reg.LWM, m_config.reverseZeroWritesOnes);
    // WID data bits that no image channel of the configuration stores are an event, unless the
    // data goes only to channels that use every bit (an "any bit" overlay).
    bool anyOverlay = false;
    for (int c = 0; c < p.count; ++c) anyOverlay |= p.channels[std::size_t(c)].any;
    m_widOutside = (p.count == 0 || anyOverlay) ? 0u : (~m_config.imageDataMask() & 07777u);
    m_widPlan.valid = true;
  }
  return m_widPlan.plan;
}

unsigned Device::widOutsideBits() {
  widPlan();
  return m_widOutside;
}

const WritePlan& Device::graphicPlan() {
  if (!m_graphicPlan.valid) {
    m_graphicPlan.plan =
        m_memory.plan(m_reg.LDC, m_reg.LSM, m_reg.LWM, m_config.reverseZeroWritesOnes);
    m_graphicPlan.valid = true;
  }
  return m_graphicPlan.plan;
}

void Device::pressEnter() {
  m_cursors.pressEnter();
  m_interrupt = true;
}

void Device::trackball(int dx, int dy) { m_cursors.trackball(dx, dy); }

}  // namespace grinnell::device
