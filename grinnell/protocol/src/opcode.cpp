// The opcode layout table: the one place that says where each opcode's fields lie.
//
// Sources: docs/reference/gmr27-sources.md, "Word format" (the bit layouts of UMD's grdefs.7
// command summary: "0 010 10x xBA ZVH WCC" for LWM, "0 010 11x xxx SSL LEE" for LUM, "0 011 10x xxI
// SSL LEE" for SLU, "0 100 0Wx AAA AAA AAA" for the register loads, and the base words).
#include <grinnell/protocol/opcode.h>

#include <cctype>
#include <cstddef>
#include <string>

namespace grinnell::protocol {
namespace {

// clang-format off
constexpr std::array<OpcodeLayout, OPCODE_COUNT> LAYOUTS{{
  //  opcode       name   base      operand  W        reg      don't care  reserved
  {Opcode::WID, "WID", 0000000, 0007777, 0,       0,       0,       0},
  {Opcode::LSM, "LSM", 0010000, 0007777, 0,       0,       0,       0},
  {Opcode::WGD, "WGD", 0020000, 0000377, 0,       0,       0001400, 0001400},
  {Opcode::WAC, "WAC", 0022000, 0000177, 0,       0,       0001600, 0001600},
  {Opcode::LWM, "LWM", 0024000, 0000377, 0,       0,       0001400, 0001400},
  {Opcode::LUM, "LUM", 0026000, 0000077, 0,       0,       0001700, 0001700},
  {Opcode::ERS, "ERS", 0030000, 0,       0,       0,       0001777, 0001777},
  {Opcode::ERL, "ERL", 0032000, 0,       0,       0,       0001777, 0001777},
  {Opcode::SLU, "SLU", 0034000, 0000177, 0,       0,       0001600, 0001600},
  {Opcode::EGW, "EGW", 0036000, 0,       0,       0,       0001777, 0001777},
  {Opcode::LER, "LER", 0040000, 0000777, 0002000, 0,       0001000, 0001000},
  {Opcode::LEA, "LEA", 0044000, 0000777, 0002000, 0,       0001000, 0001000},
  {Opcode::LEB, "LEB", 0050000, 0000777, 0002000, 0,       0001000, 0001000},
  {Opcode::LEC, "LEC", 0054000, 0000777, 0002000, 0,       0001000, 0001000},
  {Opcode::LLR, "LLR", 0060000, 0000777, 0002000, 0,       0001000, 0001000},
  {Opcode::LLA, "LLA", 0064000, 0000777, 0002000, 0,       0001000, 0001000},
  {Opcode::LLB, "LLB", 0070000, 0000777, 0002000, 0,       0001000, 0001000},
  {Opcode::LLC, "LLC", 0074000, 0000777, 0002000, 0,       0001000, 0001000},
  {Opcode::LDC, "LDC", 0100000, 0007777, 0,       0,       0,       0},
  {Opcode::NOP, "NOP", 0110000, 0,       0,       0,       0007777, 0},
  {Opcode::SPD, "SPD", 0120000, 0007777, 0,       0,       0,       0},
  {Opcode::LPA, "LPA", 0130000, 0007777, 0,       0,       0,       0},
  {Opcode::LPR, "LPR", 0140000, 0000777, 0,       0007000, 0,       0},
  {Opcode::LPD, "LPD", 0150000, 0007777, 0,       0,       0,       0},
  {Opcode::RPD, "RPD", 0160000, 0,       0,       0,       0007777, 0},
  {Opcode::NON, "NON", 0170000, 0,       0,       0,       0007777, 0},
}};
// clang-format on

// Each layout must cover its opcode's 16 bits exactly once: the fixed bits of the base and the
// operand, W, register and don't-care fields are disjoint and together make all 16 bits.
constexpr bool layoutsPartitionTheWord() {
  for (std::size_t i = 0; i < LAYOUTS.size(); ++i) {
    const OpcodeLayout& l = LAYOUTS[i];
    if (std::size_t(l.opcode) != i) return false;
    const unsigned free = unsigned(l.operandMask) | l.wBit | l.regMask | l.dontCareMask;
    const unsigned sum = unsigned(l.operandMask) + l.wBit + l.regMask + l.dontCareMask;
    if (free != sum || (free & l.base) != 0 || (l.reservedMask & ~l.dontCareMask) != 0)
      return false;
    if (opcodeOf(l.base) != l.opcode || opcodeOf(Word(l.base | free)) != l.opcode) return false;
  }
  return true;
}
static_assert(layoutsPartitionTheWord());

}  // namespace

const OpcodeLayout& layout(Opcode op) { return LAYOUTS[std::size_t(op)]; }

std::string_view mnemonic(Opcode op) { return LAYOUTS[std::size_t(op)].mnemonic; }

std::optional<Opcode> opcodeNamed(std::string_view name) {
  if (name.size() != 3) return std::nullopt;
  char upper[3];
  for (int i = 0; i < 3; ++i) upper[i] = char(std::toupper(static_cast<unsigned char>(name[i])));
  const std::string_view key(upper, 3);
  for (const OpcodeLayout& l : LAYOUTS) {
    if (l.mnemonic == key) return l.opcode;
  }
  return std::nullopt;
}

}  // namespace grinnell::protocol
