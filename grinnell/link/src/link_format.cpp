// The link's message header: encode and check (docs/live.md, "The link protocol").
#include <grinnell/link/link_format.h>

namespace grinnell::link {

std::string_view messageName(MessageType type) {
  switch (type) {
    case MessageType::Hello: return "HELLO";
    case MessageType::Ready: return "READY";
    case MessageType::Busy: return "BUSY";
    case MessageType::Words: return "WORDS";
    case MessageType::Mark: return "MARK";
    case MessageType::Read: return "READ";
    case MessageType::Readback: return "READBACK";
    case MessageType::Error: return "ERROR";
    case MessageType::Waiting: return "WAITING";
  }
  return "?";
}

void putU32(std::uint8_t* out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out[i] = std::uint8_t(v >> (8 * i));
}

std::uint32_t getU32(const std::uint8_t* in) {
  return std::uint32_t(in[0]) | std::uint32_t(in[1]) << 8 | std::uint32_t(in[2]) << 16 |
         std::uint32_t(in[3]) << 24;
}

std::array<std::uint8_t, HEADER_SIZE> encodeHeader(MessageType type, std::uint32_t length) {
  std::array<std::uint8_t, HEADER_SIZE> h{};
  for (std::size_t i = 0; i < MAGIC.size(); ++i) h[i] = MAGIC[i];
  h[4] = VERSION;
  h[5] = std::uint8_t(type);
  putU32(h.data() + 8, length);
  return h;
}

bool sentByClient(MessageType type) {
  return type == MessageType::Hello || type == MessageType::Words || type == MessageType::Mark ||
         type == MessageType::Read;
}

namespace {

// The payload lengths each type allows, or an error.
const char* lengthFault(MessageType type, std::uint32_t length) {
  switch (type) {
    case MessageType::Hello:
    case MessageType::Read: return length == 4 ? nullptr : "its payload must be 4 bytes";
    case MessageType::Mark: return length == MARK_SIZE ? nullptr : "its payload must be 20 bytes";
    case MessageType::Words:
    case MessageType::Readback:
      if (length == 0 || length % 2 != 0)
        return "its payload must be a whole number of words, at least one";
      return length <= 2 * MAX_WORDS ? nullptr : "its payload exceeds 65,536 words";
    case MessageType::Ready:
    case MessageType::Busy:
    case MessageType::Error:
    case MessageType::Waiting: return length <= MAX_TEXT ? nullptr : "its text exceeds 4,096 bytes";
  }
  return "unknown type";
}

}  // namespace

std::optional<Header> decodeHeader(const std::uint8_t* b, std::string& error) {
  for (std::size_t i = 0; i < MAGIC.size(); ++i) {
    if (b[i] != MAGIC[i]) {
      error = "not a link message (the header does not start with \"G27L\")";
      return std::nullopt;
    }
  }
  if (b[4] != VERSION) {
    error = "link version " + std::to_string(b[4]) + " (this program speaks version 1)";
    return std::nullopt;
  }
  if (b[6] != 0 || b[7] != 0) {
    error = "header bytes 6-7 are reserved and must be 0";
    return std::nullopt;
  }
  if (b[5] < 1 || b[5] > 9) {
    error = "unknown message type " + std::to_string(b[5]);
    return std::nullopt;
  }
  Header h;
  h.type = MessageType(b[5]);
  h.length = getU32(b + 8);
  if (const char* fault = lengthFault(h.type, h.length)) {
    error = std::string(messageName(h.type)) + " message of " + std::to_string(h.length) +
            " bytes: " + fault;
    return std::nullopt;
  }
  return h;
}

}  // namespace grinnell::link
