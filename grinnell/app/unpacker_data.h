#pragma once
// Telling byte-unpacker data from commands in a listing. After an LPR that reaches the unpacker
// (while SPD selects it), the next N words are data whatever their bits, as the device executes
// them (docs/reference/gmr27-sources.md, "Byte unpacker"); a disassembler that showed them as
// commands would list it1.c's 'RG' as LER ... instead of the characters G and R.
#include <cstdint>
#include <string>

#include <grinnell/device/byte_unpacker.h>
#include <grinnell/device/config.h>
#include <grinnell/protocol/word.h>

namespace gmr27 {

class UnpackerData {
 public:
  // The unpacker card's SPD bit is taken from `config` (01000 in both configurations).
  explicit UnpackerData(const grinnell::device::Config& config);

  // Follows one word of the stream. Returns true when it is unpacker data, with `comment` saying
  // what it holds in the order the device executes it: the bytes in octal, and for character
  // data the characters ("characters 'G' 'R' (0107 0122)").
  bool next(grinnell::protocol::Word w, std::string& comment);

 private:
  unsigned m_unpackBit;
  unsigned m_spd = 0;
  grinnell::device::ByteUnpacker m_unpacker;
};

}  // namespace gmr27
