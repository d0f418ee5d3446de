// The word-script lexer and operand names.
//
// Sources: docs/reference/gmr27-sources.md, "Write mode", "Update mode", "Peripheral map", "Lookup
// table", "Independent cursors", "Zoom and pan" and "Byte unpacker" for the names (UMD grdefs.c,
// gparam, Utah fb.h).
#include "script_lexer.h"

#include <cctype>
#include <cstddef>

#include <grinnell/protocol/disassembler.h>
#include <grinnell/protocol/mode_bits.h>

namespace grinnell::protocol::script {
namespace {

bool isNameStart(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '.';
}
bool isNameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-';
}

// Names a program may use instead of numbers in the operand of these opcodes.
constexpr Symbol LWM_SYMBOLS[] = {
    {"R", lwm::R},           {"LIGHT", lwm::LIGHT},    {"A", lwm::A}, {"ADDITV", lwm::A},
    {"Z", lwm::Z},           {"ZEROW", lwm::Z},        {"V", lwm::V}, {"VECTOR", lwm::V},
    {"H", lwm::H},           {"DHGHT", lwm::H},        {"W", lwm::W}, {"DWDTH", lwm::W},
    {"CURPOS", lwm::CURPOS}, {"VCURSOR", lwm::VCURSOR}};
constexpr Symbol LUM_SYMBOLS[] = {{"EC", lum::EC},        {"EBA", lum::EBA},     {"ECA", lum::ECA},
                                  {"LC", lum::LC},        {"LBA", lum::LBA},     {"LCA", lum::LCA},
                                  {"SHOME", lum::SHOME},  {"SDOWN", lum::SDOWN}, {"SUP", lum::SUP},
                                  {"SINHBT", lum::SINHBT}};
constexpr Symbol SPD_SYMBOLS[] = {
    {"DIGITIZER", spd::DIGITIZER}, {"CURSOR", spd::CURSOR}, {"VCNTRL", spd::VCNTRL},
    {"LOOKUP", spd::LOOKUP},       {"ZOOM", spd::ZOOM},     {"MEMORY", spd::MEMORY},
    {"UNPACK", spd::UNPACK},       {"INTRP", spd::INTRP},   {"ITESTS", spd::ITESTS}};
constexpr Symbol LPA_SYMBOLS[] = {
    {"RED", lut::RED}, {"GREEN", lut::GREEN}, {"BLUE", lut::BLUE}, {"ALL", lut::ALL}};
constexpr Symbol LPR_SYMBOLS[] = {{"IBYTES", unpack::IBYTES}, {"GBYTES", unpack::GBYTES},
                                  {"ABYTES", unpack::ABYTES}, {"SWTBYT", unpack::SWTBYT},
                                  {"ODDBYT", unpack::ODDBYT}, {"CWHITE", 04000},
                                  {"ZWRAP", zoom::ZWRAP},     {"ZOOMON", zoom::ZOOMON},
                                  {"ZCBLINK", zoom::ZCBLINK}, {"ZCURSON", zoom::ZCURSON}};
constexpr Symbol LPD_SYMBOLS[] = {{"ABSMOV", cursor::ABSMOV}};

}  // namespace

std::span<const Symbol> symbolsOf(Opcode op) {
  switch (op) {
    case Opcode::LWM: return LWM_SYMBOLS;
    case Opcode::LUM: return std::span<const Symbol>(LUM_SYMBOLS).first(9);
    case Opcode::SLU: return LUM_SYMBOLS;
    case Opcode::SPD: return SPD_SYMBOLS;
    case Opcode::LPA: return LPA_SYMBOLS;
    case Opcode::LPR: return LPR_SYMBOLS;
    case Opcode::LPD: return LPD_SYMBOLS;
    default: return {};
  }
}

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::toupper(static_cast<unsigned char>(a[i])) !=
        std::toupper(static_cast<unsigned char>(b[i])))
      return false;
  }
  return true;
}

std::optional<LexError> lexLine(std::string_view text, std::vector<Tok>& toks) {
  std::size_t i = 0;
  const std::size_t n = text.size();
  while (i < n) {
    const char c = text[i];
    const int column = int(i) + 1;
    if (c == ';') break;
    if (c == ' ' || c == '\t' || c == ',') {
      ++i;
    } else if (c == '|' || c == '+') {
      toks.push_back({c == '|' ? TokKind::Pipe : TokKind::Plus, text.substr(i, 1), column});
      ++i;
    } else if (c == '\'' || (c == '-' && i + 1 < n && text[i + 1] == '\'')) {
      const std::size_t q = c == '-' ? i + 1 : i;
      if (q + 2 >= n || text[q + 2] != '\'') {
        return LexError{column, "a character literal is one character in single quotes, like 'A'"};
      }
      toks.push_back({TokKind::Number, text.substr(i, q + 3 - i), column});
      i = q + 3;
    } else if (std::isdigit(static_cast<unsigned char>(c)) ||
               (c == '-' && i + 1 < n && std::isdigit(static_cast<unsigned char>(text[i + 1])))) {
      std::size_t j = i + 1;
      while (j < n && std::isalnum(static_cast<unsigned char>(text[j]))) ++j;
      toks.push_back({TokKind::Number, text.substr(i, j - i), column});
      i = j;
    } else if (isNameStart(c)) {
      std::size_t j = i + 1;
      while (j < n && isNameChar(text[j])) ++j;
      toks.push_back({TokKind::Name, text.substr(i, j - i), column});
      i = j;
    } else {
      const unsigned char u = static_cast<unsigned char>(c);
      return LexError{column, u >= 040 && u < 0177 ? std::string("unexpected character '") + c + "'"
                                                   : "unexpected byte " + octal(u)};
    }
  }
  return std::nullopt;
}

}  // namespace grinnell::protocol::script
