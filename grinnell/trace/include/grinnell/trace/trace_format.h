#pragma once
// The trace file format, version 1 (docs/gmr27.md, "Trace files"). All numbers little-endian.
//
//   header:  "GMR27TRC" (8 bytes), u16 version = 1, u16 width, u16 height, u16 n,
//            n bytes of configuration spec ("default", "maryland", "default:switch=value,..."),
//            u32 CRC-32 of the header's bytes before it
//   records: u8 type, payload, u32 CRC-32 of the type byte and the payload
//     'W' words:  u32 count (1-65536), count x u16 words
//     'M' mark:   i32 index, x, y, w, h (the box in image coordinates, y from the top)
//     'R' read:   u32 count (the host read this many readback words here)
//     'E' end:    u64 words, u64 marks (the totals; nothing may follow)
//
// Words travel in blocks so that a mark needs no escaping and a damaged block is found by its
// checksum before any of its words is delivered. A trace without its end record is truncated.
#include <cstdint>
#include <string>
#include <string_view>

namespace grinnell::trace {

inline constexpr std::string_view TRACE_MAGIC = "GMR27TRC";
inline constexpr int TRACE_VERSION = 1;
inline constexpr std::size_t MAX_BLOCK_WORDS = 65536;
inline constexpr std::size_t MAX_CONFIG_BYTES = 1024;

inline constexpr std::uint8_t RECORD_WORDS = 'W';
inline constexpr std::uint8_t RECORD_MARK = 'M';
inline constexpr std::uint8_t RECORD_READ = 'R';
inline constexpr std::uint8_t RECORD_END = 'E';

struct TraceHeader {
  int version = TRACE_VERSION;
  std::string config = "default";  // a grinnell::device::Config spec
  int width = 512;                 // the image the words draw (its bottom-left is device (0, 0))
  int height = 512;
};

// True when `bytes` begins like a trace (the magic), so a reader of raw words can tell them apart.
inline bool looksLikeTrace(std::string_view bytes) {
  return bytes.substr(0, TRACE_MAGIC.size()) == TRACE_MAGIC;
}

// CRC-32 (IEEE 802.3, reflected, as zlib computes it), continued from `crc`.
std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace grinnell::trace
