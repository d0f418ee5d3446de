#pragma once
// The link between a host program and a device server (`gmr27 serve`): framed messages on a
// UNIX stream socket (docs/live.md, "The link protocol").
//
// Every message is a 12-byte header and a payload, little-endian throughout:
//
//   bytes 0-3   magic "G27L"
//   byte  4     version (1)
//   byte  5     type (MessageType)
//   bytes 6-7   0 (reserved)
//   bytes 8-11  payload length in bytes (u32)
//
// A client says HELLO first and waits for READY (or BUSY); then it sends WORDS, MARK and READ
// in any order; the server answers each READ with one READBACK before it reads further. Either
// side may close at any time: the server keeps every word it received.
//
// Models: the DR11-B link of 1984, where each DMA write carried command words to the device and a
// read after an RPD brought readback words back (gmr27-sources.md, "Readback").
// FIDELITY: the 1984 link was a parallel DMA interface owned by one process; here a socket
// carries the same words, with box marks for the presenter, and the server lets programs take
// turns while the device keeps its picture.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace grinnell::link {

inline constexpr std::array<std::uint8_t, 4> MAGIC = {'G', '2', '7', 'L'};
inline constexpr std::uint8_t VERSION = 1;
inline constexpr std::size_t HEADER_SIZE = 12;

enum class MessageType : std::uint8_t {
  Hello = 1,     // client: u32 flags (HELLO_NO_WAIT); first, once
  Ready = 2,     // server: the device's configuration spec (text); the client may now send
  Busy = 3,      // server: why the client is not served (text); the server then closes
  Words = 4,     // client: 1-65,536 u16 words, executed word by word as they arrive
  Mark = 5,      // client: a box mark, five i32 (index, x, y, w, h; image coordinates)
  Read = 6,      // client: u32 count (1-65,536): the host reads that many readback words
  Readback = 7,  // server: the count words the device gave, the answer to one Read
  Error = 8,     // server: why it drops this client (text); the server then closes
  Waiting = 9,   // server: the client is queued behind another (text); READY follows later
};

inline constexpr std::uint32_t HELLO_NO_WAIT = 1;  // Hello flag: BUSY rather than waiting

inline constexpr std::uint32_t MAX_WORDS = 65536;  // words in one Words, Read or Readback
inline constexpr std::uint32_t MAX_TEXT = 4096;    // bytes of a text payload
inline constexpr std::uint32_t MARK_SIZE = 20;

struct Header {
  MessageType type = MessageType::Words;
  std::uint32_t length = 0;
};

std::string_view messageName(MessageType type);  // "HELLO", "WORDS", ...

// The 12 header bytes of a message.
std::array<std::uint8_t, HEADER_SIZE> encodeHeader(MessageType type, std::uint32_t length);

// Checks a received header: the magic, the version, the reserved bytes, a known type and a
// length that type allows. Returns the header, or nothing with `error` saying what is wrong.
std::optional<Header> decodeHeader(const std::uint8_t* bytes, std::string& error);

// Whether a type may travel from client to server (else from server to client).
bool sentByClient(MessageType type);

void putU32(std::uint8_t* out, std::uint32_t v);
std::uint32_t getU32(const std::uint8_t* in);

}  // namespace grinnell::link
