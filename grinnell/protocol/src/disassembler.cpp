// The disassembler: each word as its mnemonic and octal operands.
//
// Sources: docs/reference/gmr27-sources.md, "Word format" and "The W bit". The forms are those the
// sources write: "LLB W 0777" for a register load with the GWRITE bit (PGPLOT '7400'X), "LPR 4 017"
// for register 4, data 017.
#include <grinnell/protocol/disassembler.h>

#include <grinnell/protocol/instruction.h>

namespace grinnell::protocol {

std::string octal(unsigned value) {
  if (value == 0) return "0";
  char digits[16];
  int n = 0;
  while (value != 0) {
    digits[n++] = char('0' + (value & 7u));
    value >>= 3;
  }
  std::string s = "0";
  while (n > 0) s += digits[--n];
  return s;
}

std::string disassemble(Word w) {
  const Instruction in = decode(w);
  const OpcodeLayout& l = in.layout();
  std::string s(l.mnemonic);
  if (isRegisterLoad(in.opcode)) {
    if (in.w) s += " W";
    s += ' ';
    s += octal(in.operand);
  } else if (in.opcode == Opcode::LPR) {
    s += ' ';
    s += char('0' + in.reg);
    s += ' ';
    s += octal(in.operand);
  } else if (l.operandMask != 0) {
    s += ' ';
    s += octal(in.operand);
  }
  if (in.dontCare != 0) {
    s += " +";
    s += octal(in.dontCare);
  }
  return s;
}

}  // namespace grinnell::protocol
