// grinnell::protocol: field access, the opcode map, encoders against the words the sources send,
// decode, the disassembler and the assembler (round trip of all 65,536 words, errors).
#include <gtest/gtest.h>

#include <grinnell/protocol/disassembler.h>
#include <grinnell/protocol/encode.h>
#include <grinnell/protocol/instruction.h>
#include <grinnell/protocol/mode_bits.h>
#include <grinnell/protocol/number.h>
#include <grinnell/protocol/opcode.h>
#include <grinnell/protocol/word_script.h>
#include <grinnell/protocol/word_sink.h>

namespace {

using namespace grinnell::protocol;
namespace enc = grinnell::protocol::encode;

TEST(Field, QuotesDocumentedBitPositions) {
  EXPECT_EQ((field<15, 12>)(0172345), 017u);
  EXPECT_EQ((field<11, 0>)(0172345), 02345u);
  EXPECT_EQ((field<11, 9>)(0144017), 4u);
  EXPECT_EQ((field<8, 0>)(0144017), 017u);
  EXPECT_EQ((field<10, 10>)(072777), 1u);
  EXPECT_EQ((field<0, 0>)(1), 1u);
  EXPECT_EQ((fieldMask<11, 10>()), 06000);
  EXPECT_EQ((place<8, 0>)(01777), 0777);
}

// The opcode of every word, from the opcode map (gmr27-sources.md, "Word format") written out
// independently.
Opcode expectedOpcode(unsigned w) {
  const unsigned top = w >> 12, b1110 = (w >> 10) & 3, b11 = (w >> 11) & 1;
  switch (top) {
    case 0: return Opcode::WID;
    case 1: return Opcode::LSM;
    case 2:
      return b1110 == 0   ? Opcode::WGD
             : b1110 == 1 ? Opcode::WAC
             : b1110 == 2 ? Opcode::LWM
                          : Opcode::LUM;
    case 3:
      return b1110 == 0   ? Opcode::ERS
             : b1110 == 1 ? Opcode::ERL
             : b1110 == 2 ? Opcode::SLU
                          : Opcode::EGW;
    case 4: return b11 ? Opcode::LEA : Opcode::LER;
    case 5: return b11 ? Opcode::LEC : Opcode::LEB;
    case 6: return b11 ? Opcode::LLA : Opcode::LLR;
    case 7: return b11 ? Opcode::LLC : Opcode::LLB;
    case 8: return Opcode::LDC;
    case 9: return Opcode::NOP;
    case 10: return Opcode::SPD;
    case 11: return Opcode::LPA;
    case 12: return Opcode::LPR;
    case 13: return Opcode::LPD;
    case 14: return Opcode::RPD;
    default: return Opcode::NON;
  }
}

TEST(Opcode, MapMatchesFactSheetForEveryWord) {
  for (unsigned w = 0; w < 65536; ++w) ASSERT_EQ(opcodeOf(Word(w)), expectedOpcode(w)) << octal(w);
}

TEST(Opcode, MnemonicsAndNames) {
  EXPECT_EQ(mnemonic(Opcode::SLU), "SLU");
  EXPECT_EQ(opcodeNamed("lea"), Opcode::LEA);
  EXPECT_EQ(opcodeNamed("NON"), Opcode::NON);
  EXPECT_FALSE(opcodeNamed("XYZ").has_value());
  EXPECT_FALSE(opcodeNamed("LEAX").has_value());
}

TEST(Encode, BaseWordsOfTheCommandTable) {
  // The base words of UMD's sys/grdefs.c (octal).
  EXPECT_EQ(enc::WID(0), 0000000);
  EXPECT_EQ(enc::LSM(0), 0010000);
  EXPECT_EQ(enc::WGD(0), 0020000);
  EXPECT_EQ(enc::WAC(0), 0022000);
  EXPECT_EQ(enc::LWM(0), 0024000);
  EXPECT_EQ(enc::LUM(0), 0026000);
  EXPECT_EQ(enc::ERS(), 0030000);
  EXPECT_EQ(enc::ERL(), 0032000);
  EXPECT_EQ(enc::SLU(0), 0034000);
  EXPECT_EQ(enc::EGW(), 0036000);
  EXPECT_EQ(enc::LER(0), 0040000);
  EXPECT_EQ(enc::LEA(0), 0044000);
  EXPECT_EQ(enc::LEB(0), 0050000);
  EXPECT_EQ(enc::LEC(0), 0054000);
  EXPECT_EQ(enc::LLR(0), 0060000);
  EXPECT_EQ(enc::LLA(0), 0064000);
  EXPECT_EQ(enc::LLB(0), 0070000);
  EXPECT_EQ(enc::LLC(0), 0074000);
  EXPECT_EQ(enc::LDC(0), 0100000);
  EXPECT_EQ(enc::NOP(), 0110000);
  EXPECT_EQ(enc::SPD(0), 0120000);
  EXPECT_EQ(enc::LPA(0), 0130000);
  EXPECT_EQ(enc::LPR(0, 0), 0140000);
  EXPECT_EQ(enc::LPD(0), 0150000);
  EXPECT_EQ(enc::RPD(), 0160000);
  EXPECT_EQ(enc::NON(), 0170000);
}

TEST(Encode, WordsTheSourcesSend) {
  // PGPLOT grdriv.f (hex).
  EXPECT_EQ(enc::LWM(lwm::Z | lwm::V), 0x2830);
  EXPECT_EQ(enc::LSM(1), 0x1001);
  EXPECT_EQ(enc::LDC(0xFFF), 0x8FFF);
  EXPECT_EQ(enc::LDC(0x00D), 0x800D);
  EXPECT_EQ(enc::LLB(0, true), 0x7400);
  EXPECT_EQ(enc::LEA(0x1FF), 0x49FF);
  EXPECT_EQ(enc::LPR(1, 0x0F), 0xC20F);
  EXPECT_EQ(enc::LPR(2, 0x0F), 0xC40F);
  EXPECT_EQ(enc::LPR(4, 0x24), 0xC824);
  EXPECT_EQ(enc::LPR(5, 0), 0xCA00);
  EXPECT_EQ(enc::LPA(lut::GREEN | 3), 0xB403);
  EXPECT_EQ(enc::LPA(lut::BLUE), 0xB800);
  EXPECT_EQ(enc::SPD(0x008), 0xA008);
  // ULISP it.lsp (octal).
  EXPECT_EQ(enc::LWM(lwm::Z | lwm::VCURSOR), 024041);
  EXPECT_EQ(enc::LUM(lum::EBA), 026002);
  EXPECT_EQ(enc::SLU(lum::LBA | lum::EC), 034011);
  EXPECT_EQ(enc::SLU(lum::EC | lum::LC), 034005);
  EXPECT_EQ(enc::LEA(0777), 044777);
  EXPECT_EQ(enc::LEB(-1u), 050777);
  EXPECT_EQ(enc::LLB(1), 070001);
  EXPECT_EQ(enc::SPD(spd::MEMORY), 0120400);
  EXPECT_EQ(enc::SPD(spd::CURSOR), 0120004);
  EXPECT_EQ(enc::LPD(cursor::ABSMOV | 037), 0154037);
  EXPECT_EQ(enc::LPR(0, 017), 0140017);
  EXPECT_EQ(enc::LPR(cursor::COLOUR_REGISTER, 017), 0144017);
  // UMD grdefs / it1.c / it4.c.
  EXPECT_EQ(enc::LPR(unpack::IBYTES >> 9, 0), 0141000);
  EXPECT_EQ(enc::LPR(unpack::GBYTES >> 9, 0), 0145000);
  EXPECT_EQ(enc::LPR(unpack::ABYTES >> 9, 0), 0147000);
  EXPECT_EQ(enc::SPD(spd::ITESTS | spd::UNPACK), 0125000);
  EXPECT_EQ(enc::LLC(420, true), 074000 | 02000 | 420);
  EXPECT_EQ(enc::LEC(0777 & unsigned(-280)), 054000 | 232);
  EXPECT_EQ(enc::SLU(lum::SINHBT | lum::SUP), 034160);
  EXPECT_EQ(enc::LWM(lwm::LIGHT | lwm::H | lwm::W), 024214);
}

TEST(Encode, OperandsAreCutToTheirField) {
  EXPECT_EQ(enc::WID(0177777), 007777);
  EXPECT_EQ(enc::LEA(01777), 044777);
  EXPECT_EQ(enc::WGD(0777), 020377);
  EXPECT_EQ(enc::WAC(0377), 022177);
  EXPECT_EQ(enc::LPR(9, 01777), 0141777);  // register 9 keeps its low 3 bits
}

TEST(Decode, FieldsOfEachKind) {
  const Instruction a = decode(072777);
  EXPECT_EQ(a.opcode, Opcode::LLB);
  EXPECT_TRUE(a.w);
  EXPECT_EQ(a.operand, 0777u);
  const Instruction b = decode(0144017);
  EXPECT_EQ(b.opcode, Opcode::LPR);
  EXPECT_EQ(b.reg, 4u);
  EXPECT_EQ(b.operand, 017u);
  const Instruction c = decode(021777);
  EXPECT_EQ(c.opcode, Opcode::WGD);
  EXPECT_EQ(c.operand, 0377u);
  EXPECT_EQ(c.dontCare, 01400);
  EXPECT_EQ(c.reserved, 01400);
  const Instruction d = decode(0177777);
  EXPECT_EQ(d.opcode, Opcode::NON);
  EXPECT_EQ(d.dontCare, 07777);
  EXPECT_EQ(d.reserved, 0);  // NON's operand is ignored by definition (it1.c sends -1)
}

TEST(Decode, EncodesBackToEveryWord) {
  for (unsigned w = 0; w < 65536; ++w) ASSERT_EQ(encodeInstruction(decode(Word(w))), w) << octal(w);
}

TEST(Disassembler, Forms) {
  EXPECT_EQ(disassemble(044123), "LEA 0123");
  EXPECT_EQ(disassemble(072777), "LLB W 0777");
  EXPECT_EQ(disassemble(007777), "WID 07777");
  EXPECT_EQ(disassemble(000000), "WID 0");
  EXPECT_EQ(disassemble(0144017), "LPR 4 017");
  EXPECT_EQ(disassemble(030000), "ERS");
  EXPECT_EQ(disassemble(031234), "ERS +01234");
  EXPECT_EQ(disassemble(021777), "WGD 0377 +01400");
  EXPECT_EQ(disassemble(045123), "LEA 0123 +01000");
  EXPECT_EQ(disassemble(0177777), "NON +07777");
  EXPECT_EQ(disassemble(0160000), "RPD");
  EXPECT_EQ(disassemble(034011), "SLU 011");
}

TEST(Assembler, RoundTripsAll65536Words) {
  for (unsigned w = 0; w < 65536; ++w) {
    Word out = 0;
    std::string error;
    const std::string text = disassemble(Word(w));
    ASSERT_TRUE(assembleLine(text, out, error)) << text << ": " << error;
    ASSERT_EQ(out, w) << text;
  }
}

TEST(Assembler, WholeListingRoundTrips) {
  std::string text;
  for (unsigned w = 0; w < 65536; ++w) text += disassemble(Word(w)) + "\n";
  Script s;
  std::vector<ScriptDiagnostic> errors;
  ASSERT_TRUE(assemble(text, "all.gws", s, errors));
  ASSERT_EQ(s.words.size(), 65536u);
  for (unsigned w = 0; w < 65536; ++w) ASSERT_EQ(s.words[w], w);
  EXPECT_EQ(s.wordPos[10].line, 11);
  EXPECT_EQ(s.wordPos[10].column, 1);
}

Word one(const std::string& line) {
  Word w = 0;
  std::string error;
  EXPECT_TRUE(assembleLine(line, w, error)) << line << ": " << error;
  return w;
}

TEST(Assembler, SymbolsNumbersAndForms) {
  EXPECT_EQ(one("LWM Z|V"), 0x2830);
  EXPECT_EQ(one("lwm z | v"), 0x2830);
  EXPECT_EQ(one("LWM LIGHT|DHGHT|DWDTH"), 024214);
  EXPECT_EQ(one("LUM EBA"), 026002);
  EXPECT_EQ(one("SLU LBA|EC"), 034011);
  EXPECT_EQ(one("SLU SINHBT|SUP"), 034160);
  EXPECT_EQ(one("LEB -1"), 050777);
  EXPECT_EQ(one("LEC -280"), 054000 | 232);
  EXPECT_EQ(one("LLB W -18"), 070000 | 02000 | (0777 & unsigned(-18)));
  EXPECT_EQ(one("LLA 418"), 064000 | 418);
  EXPECT_EQ(one("LLA 0x1A2"), 064000 | 0x1A2);
  EXPECT_EQ(one("WAC 'A'"), 022101);
  EXPECT_EQ(one("SPD ITESTS|UNPACK"), 0125000);
  EXPECT_EQ(one("SPD 0x008"), 0xA008);
  EXPECT_EQ(one("LPA GREEN|5"), 0132005);
  EXPECT_EQ(one("LPR 4, 017"), 0144017);
  EXPECT_EQ(one("LPR ABYTES|SWTBYT|12"), 0147014);
  EXPECT_EQ(one("LPR CWHITE|017"), 0144017);
  EXPECT_EQ(one("LPD ABSMOV|037"), 0154037);
  EXPECT_EQ(one("NON +07777"), 0177777);
  EXPECT_EQ(one(".word 0177777"), 0177777);
  EXPECT_EQ(one(".word -1"), 0177777);
  EXPECT_EQ(one("  EGW   ; a comment"), 036000);
}

struct Bad {
  const char* text;
  int line, column;
  const char* message;
};

TEST(Assembler, ErrorsSayWhereAndWhat) {
  const Bad cases[] = {
      {"FOO 1", 1, 1, "unknown mnemonic 'FOO'"},
      {"LDC 1\nLEA 01000", 2, 5, "LEA operand 01000 does not fit in 9 bits"},
      {"LEA", 1, 1, "LEA needs an operand"},
      {"ERS 1", 1, 5, "ERS takes no operand"},
      {"LWM Q", 1, 5, "unknown name 'Q' in the operand of LWM"},
      {"LEA 12 34", 1, 8, "unexpected '34' after the operand of LEA"},
      {"LEA 08", 1, 5, "'08' is not a number"},
      {"WGD 1 +1", 1, 8, "bits 01 are not don't-care bits of WGD"},
      {"LSM 1 +01000", 1, 8, "LSM has no don't-care bits"},
      {"LPR 8 0", 1, 5, "LPR register 8 does not fit in 3 bits"},
      {"LUM EBA|-1", 1, 9, "a negative number cannot be combined"},
      {"WAC 'AB'", 1, 5, "a character literal is one character"},
      {"LEA 1 @", 1, 7, "unexpected character '@'"},
      {".repeat 2\nWID 1", 1, 1, ".repeat without a matching .end"},
      {".end", 1, 1, ".end without a .repeat"},
      {".foo", 1, 1, "unknown directive '.foo'"},
      {".read 0", 1, 7, ".read needs a word count from 1 to 65536"},
      {"WID 1\n.config maryland", 2, 1, ".config must come before the first command word"},
      {".set x", 1, 1, ".set needs an option name and a value"},
      {".expect", 1, 1, ".expect needs what to check"},
      {".box 1 2 3", 1, 1, ".box needs five numbers"},
      {"1 LEA", 1, 1, "expected a mnemonic or a directive"},
  };
  for (const Bad& b : cases) {
    Script s;
    std::vector<ScriptDiagnostic> errors;
    EXPECT_FALSE(assemble(b.text, "bad.gws", s, errors)) << b.text;
    ASSERT_FALSE(errors.empty()) << b.text;
    EXPECT_EQ(errors[0].pos.line, b.line) << b.text;
    EXPECT_EQ(errors[0].pos.column, b.column) << b.text;
    EXPECT_NE(errors[0].message.find(b.message), std::string::npos)
        << b.text << " -> " << errors[0].message;
    EXPECT_EQ(
        errors[0].str().rfind(
            "bad.gws:" + std::to_string(b.line) + ":" + std::to_string(b.column) + ": error: ", 0),
        0u);
    EXPECT_TRUE(s.words.empty());
  }
}

TEST(Assembler, ReportsEveryErrorAndNoWords) {
  Script s;
  std::vector<ScriptDiagnostic> errors;
  EXPECT_FALSE(assemble("FOO\nLDC 1\nBAR\nLEA 99999\n", "x.gws", s, errors));
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_EQ(errors[0].pos.line, 1);
  EXPECT_EQ(errors[1].pos.line, 3);
  EXPECT_EQ(errors[2].pos.line, 4);
  EXPECT_TRUE(s.words.empty());
}

TEST(Assembler, RepeatExpandsWordsAndDirectives) {
  Script s;
  std::vector<ScriptDiagnostic> errors;
  const char* text =
      "LDC 1\n"
      ".repeat 3\n"
      "  WID 1\n"
      "  .repeat 2\n"
      "    WID 2\n"
      "  .end\n"
      "  .expect Ea 0\n"
      ".end\n"
      ".repeat 0\n"
      "WID 7\n"
      ".end\n"
      ".read 2\n";
  ASSERT_TRUE(assemble(text, "r.gws", s, errors)) << errors[0].str();
  const std::vector<Word> want{0100001, 1, 2, 2, 1, 2, 2, 1, 2, 2};
  EXPECT_EQ(s.words, want);
  ASSERT_EQ(s.directives.size(), 4u);
  EXPECT_EQ(s.directives[0].wordOffset, 4u);
  EXPECT_EQ(s.directives[1].wordOffset, 7u);
  EXPECT_EQ(s.directives[2].wordOffset, 10u);
  EXPECT_EQ(s.directives[3].name, "read");
  EXPECT_EQ(s.directives[3].count, 2u);
  EXPECT_EQ(s.wordPos[5].line, 5);  // the second copy's inner WID 2
}

TEST(Assembler, ExpansionIsBounded) {
  Script s;
  std::vector<ScriptDiagnostic> errors;
  AssembleOptions small;
  small.maxWords = 1000;
  EXPECT_FALSE(assemble(".repeat 1000000\n.repeat 1000000\nWID 1\n.end\n.end\n", "big.gws", s,
                        errors, small));
  ASSERT_FALSE(errors.empty());
  EXPECT_NE(errors[0].message.find("more than 1000 words"), std::string::npos);
}

TEST(Number, Forms) {
  EXPECT_EQ(parseNumber("0"), 0);
  EXPECT_EQ(parseNumber("0777"), 511);
  EXPECT_EQ(parseNumber("511"), 511);
  EXPECT_EQ(parseNumber("0x1ff"), 511);
  EXPECT_EQ(parseNumber("-1"), -1);
  EXPECT_EQ(parseNumber("'A'"), 65);
  EXPECT_FALSE(parseNumber("09").has_value());
  EXPECT_FALSE(parseNumber("").has_value());
  EXPECT_FALSE(parseNumber("-").has_value());
  EXPECT_FALSE(parseNumber("99999999999").has_value());
}

TEST(WordBuffer, KeepsWordsAndMarks) {
  WordBuffer b;
  b.write(enc::LDC(1));
  b.mark({3, 64, 0, 64, 64});
  const Word two[] = {enc::WID(1), enc::WID(2)};
  b.write(two);
  EXPECT_EQ(b.words.size(), 3u);
  ASSERT_EQ(b.marks.size(), 1u);
  EXPECT_EQ(b.marks[0].wordOffset, 1u);
  EXPECT_EQ(b.marks[0].box, (BoxMark{3, 64, 0, 64, 64}));
  Word out[2] = {7, 7};
  EXPECT_EQ(b.read(out), 0u);
}

}  // namespace
