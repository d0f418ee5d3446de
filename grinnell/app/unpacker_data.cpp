#include "unpacker_data.h"

#include <cstdint>
#include <string_view>

#include <grinnell/protocol/disassembler.h>
#include <grinnell/protocol/opcode.h>

namespace gmr27 {

namespace dev = grinnell::device;
namespace proto = grinnell::protocol;

namespace {

std::string_view kindName(dev::ByteUnpacker::Kind kind) {
  switch (kind) {
    case dev::ByteUnpacker::Kind::Image: return "image bytes";
    case dev::ByteUnpacker::Kind::Graphic: return "graphic bytes";
    case dev::ByteUnpacker::Kind::Alpha: return "characters";
  }
  return "bytes";
}

// A byte as a character in quotes when it is printable ASCII, else in octal.
std::string character(std::uint8_t b) {
  if (b >= 040 && b < 0177 && b != '\'' && b != '\\') return std::string("'") + char(b) + "'";
  return proto::octal(b);
}

}  // namespace

UnpackerData::UnpackerData(const dev::Config& config) {
  const int bit = config.peripheralBit(dev::Peripheral::ByteUnpacker);
  m_unpackBit = bit < 0 ? 0u : 1u << bit;
}

bool UnpackerData::next(proto::Word w, std::string& comment) {
  if (m_unpacker.active()) {
    std::uint8_t bytes[2];
    const std::uint8_t lo = std::uint8_t(w & 0377u), hi = std::uint8_t(w >> 8);
    const int count = m_unpacker.take(w, bytes);
    comment = std::string(kindName(m_unpacker.kind()));
    std::string octal;
    for (int k = 0; k < count; ++k) {
      if (m_unpacker.kind() == dev::ByteUnpacker::Kind::Alpha) comment += " " + character(bytes[k]);
      octal += (k ? " " : "") + proto::octal(bytes[k]);
    }
    if (count == 1)
      octal += ", " + proto::octal(m_unpacker.lowFirst() ? hi : lo) + " dropped by ODDBYT";
    comment +=
        m_unpacker.kind() == dev::ByteUnpacker::Kind::Alpha ? " (" + octal + ")" : " " + octal;
    return true;
  }
  switch (proto::opcodeOf(w)) {
    case proto::Opcode::SPD: m_spd = proto::field<11, 0>(w); break;
    case proto::Opcode::LPR:
      if (m_spd & m_unpackBit) m_unpacker.LPR(proto::field<11, 9>(w), proto::field<8, 0>(w));
      break;
    default: break;
  }
  return false;
}

}  // namespace gmr27
