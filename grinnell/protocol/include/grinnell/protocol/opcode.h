#pragma once
// The GMR-27 opcodes, named with the sources' mnemonics, and each one's word layout.
//
// Sources: docs/reference/gmr27-sources.md, "Word format" (opcode map and command summary). Every
// one of the 65,536 word values is exactly one of these opcodes: bits 15-12 choose a group, and in
// groups 02, 03 and 04-07 bits 11-10 or bit 11 choose within it.
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include <grinnell/protocol/word.h>

namespace grinnell::protocol {

enum class Opcode : std::uint8_t {
  WID,  // write image data
  LSM,  // load subchannel mask
  WGD,  // write graphic data
  WAC,  // write alphanumeric character
  LWM,  // load write mode
  LUM,  // load update mode
  ERS,  // erase (entire screen)
  ERL,  // erase line
  SLU,  // special location update
  EGW,  // execute graphic write
  LER,  // load Ea relative
  LEA,  // load Ea
  LEB,  // load Eb
  LEC,  // load Ec
  LLR,  // load La relative
  LLA,  // load La
  LLB,  // load Lb
  LLC,  // load Lc
  LDC,  // load display channels
  NOP,  // no operation
  SPD,  // select peripheral device
  LPA,  // load peripheral address
  LPR,  // load peripheral register
  LPD,  // load peripheral data
  RPD,  // readback peripheral data
  NON,  // no operation
};

inline constexpr int OPCODE_COUNT = 26;

// How one opcode's words are laid out. Every word of the opcode is
//   base | (W ? wBit : 0) | (reg << 9) | operand | dontCare-bits
// where the operand lies in `operandMask`, the register number (LPR only) in bits 11-9 and the
// don't-care bits in `dontCareMask`. `reservedMask` is the part of the don't-care bits that a
// program has no reason to set (the sources mark them x); the device counts a word that sets
// them. NOP, NON and RPD ignore their whole operand by definition, so it is don't-care but not
// reserved (it1.c sends NON as -1).
struct OpcodeLayout {
  Opcode opcode;
  std::string_view mnemonic;
  Word base;
  Word operandMask;
  Word wBit;     // 002000 for the register loads (GWRITE), else 0
  Word regMask;  // 007000 for LPR, else 0
  Word dontCareMask;
  Word reservedMask;
};

const OpcodeLayout& layout(Opcode op);
std::string_view mnemonic(Opcode op);
// The opcode of a mnemonic, upper or lower case; nothing for an unknown name.
std::optional<Opcode> opcodeNamed(std::string_view name);

// The opcode of any word (gmr27-sources.md, "Word format").
constexpr Opcode opcodeOf(Word w) {
  constexpr std::array<Opcode, 4> group02{Opcode::WGD, Opcode::WAC, Opcode::LWM, Opcode::LUM};
  constexpr std::array<Opcode, 4> group03{Opcode::ERS, Opcode::ERL, Opcode::SLU, Opcode::EGW};
  switch (field<15, 12>(w)) {
    case 000: return Opcode::WID;
    case 001: return Opcode::LSM;
    case 002: return group02[field<11, 10>(w)];
    case 003: return group03[field<11, 10>(w)];
    case 004: return field<11, 11>(w) ? Opcode::LEA : Opcode::LER;
    case 005: return field<11, 11>(w) ? Opcode::LEC : Opcode::LEB;
    case 006: return field<11, 11>(w) ? Opcode::LLA : Opcode::LLR;
    case 007: return field<11, 11>(w) ? Opcode::LLC : Opcode::LLB;
    case 010: return Opcode::LDC;
    case 011: return Opcode::NOP;
    case 012: return Opcode::SPD;
    case 013: return Opcode::LPA;
    case 014: return Opcode::LPR;
    case 015: return Opcode::LPD;
    case 016: return Opcode::RPD;
    default: return Opcode::NON;
  }
}

// True for LER, LEA, LEB, LEC, LLR, LLA, LLB, LLC: the loads that carry the W (GWRITE) bit.
constexpr bool isRegisterLoad(Opcode op) { return op >= Opcode::LER && op <= Opcode::LLC; }

}  // namespace grinnell::protocol
