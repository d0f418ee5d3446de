#pragma once
// A decoded command word: its opcode and operands, as the command table names them.
//
// Sources: docs/reference/gmr27-sources.md, "Word format".
#include <grinnell/protocol/opcode.h>
#include <grinnell/protocol/word.h>

namespace grinnell::protocol {

struct Instruction {
  Word word = 0;
  Opcode opcode = Opcode::WID;
  unsigned operand = 0;  // the opcode's operand field (LPR: the 9-bit data, bits 8-0)
  unsigned reg = 0;      // LPR: the peripheral register number, bits 11-9
  bool w = false;        // register loads: the W (GWRITE) bit, bit 10
  Word dontCare = 0;     // the word's don't-care bits, in place
  Word reserved = 0;     // the part of them the sources mark as unused (x), in place

  const OpcodeLayout& layout() const { return protocol::layout(opcode); }
};

Instruction decode(Word w);

// The word an instruction stands for: decode(w) encodes back to w for every w.
Word encodeInstruction(const Instruction& in);

}  // namespace grinnell::protocol
