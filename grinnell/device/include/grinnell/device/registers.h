#pragma once
// The display processor's registers, as the host sees them.
//
// Sources: docs/reference/gmr27-sources.md, "Register loads" (six 9-bit address registers, all
// arithmetic modulo 512), "Write mode", "Update mode", "Channels and subchannels" and "Peripheral
// map".
#include <cstdint>

namespace grinnell::device {

struct Registers {
  unsigned Ea = 0, Eb = 0, Ec = 0;  // element (x) registers, 9 bits
  unsigned La = 0, Lb = 0, Lc = 0;  // line (y) registers, 9 bits
  unsigned LWM = 0;                 // write mode, 8 bits (B A Z V H W C C)
  unsigned LUM = 0;                 // update mode, 6 bits (SS LL EE)
  unsigned LDC = 0;                 // display-channel mask, 12 bits
  unsigned LSM = 0;                 // subchannel mask, 12 bits
  unsigned SPD = 0;                 // selected peripherals, 12 bits
  unsigned scroll = 0;              // memory line shown at the bottom of the screen, 9 bits
};

}  // namespace grinnell::device
