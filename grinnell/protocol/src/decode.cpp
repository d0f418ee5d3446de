// Decoding a word into its instruction, and encoding it back.
//
// Sources: docs/reference/gmr27-sources.md, "Word format"; the field positions come from the layout
// table (opcode.cpp).
#include <grinnell/protocol/instruction.h>

namespace grinnell::protocol {

Instruction decode(Word w) {
  Instruction in;
  in.word = w;
  in.opcode = opcodeOf(w);
  const OpcodeLayout& l = layout(in.opcode);
  in.operand = unsigned(w & l.operandMask);
  in.w = (w & l.wBit) != 0;
  in.reg = l.regMask ? field<11, 9>(w) : 0;
  in.dontCare = Word(w & l.dontCareMask);
  in.reserved = Word(w & l.reservedMask);
  return in;
}

Word encodeInstruction(const Instruction& in) {
  const OpcodeLayout& l = layout(in.opcode);
  unsigned w = l.base | (in.operand & l.operandMask) | (in.w ? l.wBit : 0u) |
               (l.regMask ? place<11, 9>(in.reg) : 0u) | (in.dontCare & l.dontCareMask);
  return Word(w);
}

}  // namespace grinnell::protocol
