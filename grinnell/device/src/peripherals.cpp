// The peripheral bus: SPD selects cards (several at once), LPA, LPR and LPD go to every selected
// card that has such a register, RPD switches the host to reading from the selected readable card.
//
// Models: SPD, LPA, LPR, LPD and RPD, readback with the address stepping, the peripheral map.
// Sources: docs/reference/gmr27-sources.md, "Peripheral map" (it1.c's `SPD|ITESTS|UNPACK`: a
// command one selected card lacks is not an error when another takes it), "Readback" (UMD gr.4:
// "All words following the first RPD in the buffer receive data words"), "Video control",
// "Interrupt reads" and "Digitizer".
// Not emulated: the TV digitizer (its LPR and LPD are accepted and do nothing).
#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>

#include <grinnell/device/device.h>
#include <grinnell/protocol/disassembler.h>

namespace grinnell::device {
namespace {

enum Command : unsigned { CMD_LPA = 1, CMD_LPR = 2, CMD_LPD = 4, CMD_RPD = 8 };

// Which commands each card has registers for.
unsigned commandsOf(Peripheral p) {
  switch (p) {
    case Peripheral::ColourMaps: return CMD_LPA | CMD_LPR | CMD_LPD | CMD_RPD;
    case Peripheral::Cursors: return CMD_LPA | CMD_LPR | CMD_LPD | CMD_RPD;
    case Peripheral::ZoomPan: return CMD_LPA | CMD_LPR | CMD_LPD;
    case Peripheral::VideoControl: return CMD_LPR;
    case Peripheral::MemoryReadback: return CMD_RPD;
    case Peripheral::ByteUnpacker: return CMD_LPR;
    case Peripheral::Interrupts: return CMD_LPR | CMD_RPD;
    case Peripheral::SelfTest: return CMD_LPA;
    case Peripheral::Digitizer: return CMD_LPR | CMD_LPD;
    case Peripheral::None: return 0;
  }
  return 0;
}

}  // namespace

void Device::SPD(unsigned mask) {
  m_reg.SPD = mask;
  for (int b = 0; b < MAX_CHANNELS; ++b) {
    if ((mask & (1u << b)) && m_config.peripherals[std::size_t(b)] == Peripheral::None) {
      report(EventKind::AbsentPeripheral, "SPD bit " + protocol::octal(1u << b) +
                                              " selects no card in the " + m_config.name +
                                              " configuration");
    }
  }
}

// Calls fn(card) for each selected card that has the command; reports when none has it.
template <typename Fn>
static bool forEachTaker(const Config& config, unsigned spd, unsigned command, Fn&& fn) {
  bool taken = false;
  for (int b = 0; b < MAX_CHANNELS; ++b) {
    if ((spd & (1u << b)) == 0) continue;
    const Peripheral p = config.peripherals[std::size_t(b)];
    if (commandsOf(p) & command) {
      taken = true;
      fn(p);
    }
  }
  return taken;
}

// UNVERIFIED: each card latches its own address (the colour maps, cursors and zoom/pan keep
// theirs apart); no source says whether the device has one peripheral address or several.
void Device::LPA(unsigned v) {
  if (m_reg.SPD == 0) return report(EventKind::NoPeripheral, "LPA with no peripheral selected");
  auto card = [&](Peripheral p) {
    const char* fault = nullptr;
    switch (p) {
      case Peripheral::ColourMaps: fault = m_maps.LPA(v); break;
      case Peripheral::Cursors: fault = m_cursors.LPA(v); break;
      case Peripheral::ZoomPan: fault = m_zoom.LPA(v); break;
      case Peripheral::SelfTest: selfTest(v); break;
      default: break;
    }
    if (fault) report(EventKind::PeripheralAddress, fault);
  };
  if (!forEachTaker(m_config, m_reg.SPD, CMD_LPA, card)) {
    report(EventKind::PeripheralAddress, "no selected card has an address register");
  }
}

void Device::LPR(unsigned reg, unsigned data) {
  if (m_reg.SPD == 0) return report(EventKind::NoPeripheral, "LPR with no peripheral selected");
  auto card = [&](Peripheral p) {
    const char* fault = nullptr;
    switch (p) {
      case Peripheral::ColourMaps:
        fault = m_maps.LPR(reg, data);
        rebuildPackedVideo();
        break;
      case Peripheral::Cursors: fault = m_cursors.LPR(reg, data); break;
      case Peripheral::ZoomPan: fault = m_zoom.LPR(reg, data); break;
      case Peripheral::VideoControl:
        // UMD gray.c / color.c: LPR 1 grey (bits 11-4), LPR 0 colour.
        if (reg == 0) {
          m_grey = (data & 1u) != 0;
          if (data & ~1u) fault = "video control register 0 uses only bit 0 (grey)";
          rebuildPackedVideo();
        } else if (reg == 1) {
          // UNVERIFIED: no GMR-27 source switches the overlay's display. Register 1 bit 0 shows
          // it (1, the power-on value) or hides it (0), by analogy with the GR273's video
          // driver, whose LPR 1 (0xC20F) enables "overlays, cursors"; the overlay's memory is
          // kept either way.
          m_overlayShown = (data & 1u) != 0;
          if (data & ~1u) fault = "video control register 1 uses only bit 0 (overlay shown)";
        } else {
          fault = "the video control has registers 0 (grey) and 1 (overlay shown) only";
        }
        break;
      case Peripheral::ByteUnpacker: m_unpacker.LPR(reg, data); break;
      case Peripheral::Interrupts:
        if (reg != 0) fault = "the interrupt card has only register 0";
        break;
      default: break;
    }
    if (fault) report(EventKind::PeripheralRegister, fault);
  };
  if (!forEachTaker(m_config, m_reg.SPD, CMD_LPR, card)) {
    report(EventKind::PeripheralRegister, "no selected card has peripheral registers");
  }
}

void Device::LPD(unsigned v) {
  if (m_reg.SPD == 0) return report(EventKind::NoPeripheral, "LPD with no peripheral selected");
  auto card = [&](Peripheral p) {
    const char* fault = nullptr;
    switch (p) {
      case Peripheral::ColourMaps: {
        const unsigned index = m_maps.index();
        const std::string wide = m_maps.LPD(v);
        refreshPackedEntry(index);
        if (!wide.empty()) report(EventKind::PeripheralData, wide);
        break;
      }
      case Peripheral::Cursors: fault = m_cursors.LPD(v); break;
      case Peripheral::ZoomPan: fault = m_zoom.LPD(v); break;
      default: break;
    }
    if (fault) report(EventKind::PeripheralData, fault);
  };
  if (!forEachTaker(m_config, m_reg.SPD, CMD_LPD, card)) {
    report(EventKind::PeripheralData, "no selected card takes peripheral data");
  }
}

void Device::RPD() {
  if (m_reg.SPD == 0) return report(EventKind::NoPeripheral, "RPD with no peripheral selected");
  // When several readable cards are selected, one answers: memory, then the colour maps, then
  // the cursors, then the interrupt card (UNVERIFIED: the hardware's choice is not known).
  Source chosen = Source::None;
  int readable = 0;
  forEachTaker(m_config, m_reg.SPD, CMD_RPD, [&](Peripheral p) {
    ++readable;
    const Source s = p == Peripheral::MemoryReadback ? Source::Memory
                     : p == Peripheral::ColourMaps   ? Source::ColourMaps
                     : p == Peripheral::Cursors      ? Source::Cursors
                                                     : Source::Interrupts;
    if (chosen == Source::None || s < chosen) chosen = s;
  });
  if (readable == 0) {
    report(EventKind::ReadbackUnavailable, "RPD with no readable card selected");
  } else if (readable > 1) {
    report(EventKind::ReadbackConflict, "RPD with several readable cards selected");
  }
  m_source = chosen;
}

std::size_t Device::read(std::span<Word> out) {
  if (out.empty()) return 0;
  if (m_source == Source::None) {
    report(EventKind::ReadbackUnavailable,
           "the host read " + std::to_string(out.size()) + " words with no RPD pending");
  }
  for (Word& w : out) w = m_halt ? Word(0) : readOne();
  m_counters.readbackWords += out.size();
  if (m_onReadback) m_onReadback(out);
  return out.size();
}

Word Device::readOne() {
  switch (m_source) {
    case Source::Memory: return readMemory();
    case Source::ColourMaps: return m_maps.readback();
    case Source::Cursors: return m_cursors.readback();
    case Source::Interrupts:
      if (m_interrupt) {
        m_interrupt = false;
        return Word(04);  // "Cursor interrupt word"
      }
      // Not emulated: the stalled read itself (UMD's driver times out after RTIME); the host gets 0.
      report(EventKind::StalledRead, "the read waits for ENTER or the trackball");
      return 0;
    case Source::None: break;
  }
  return 0;
}

Word Device::readMemory() {
  // `00dddd`: the pixel at (Ea, La) of the enabled channels, masked by LSM; then LUM applies.
  const std::size_t index = std::size_t(m_reg.La) * MEMORY_SIZE + m_reg.Ea;
  unsigned value = 0;
  for (int ch = 0; ch < m_memory.channelCount(); ++ch) {
    if ((m_reg.LDC & (1u << ch)) == 0) continue;
    value |= m_memory.dataValue(ch, index);
    // UNVERIFIED: readback with several channels enabled (switch readback-merge).
    if (!m_config.readbackOr) break;
  }
  update(m_reg.LUM);
  return Word(value & m_reg.LSM & 07777u);
}

}  // namespace grinnell::device
