// POSIX socket helpers for the link (see socket_io.h).
#include "socket_io.h"

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string_view>

namespace grinnell::link::detail {

bool unixAddress(const std::string& path, sockaddr_un& address, socklen_t& size,
                 std::string& error) {
  std::memset(&address, 0, sizeof address);
  address.sun_family = AF_UNIX;
  if (path.empty()) {
    error = "the socket path is empty";
    return false;
  }
  if (path.size() >= sizeof address.sun_path) {
    error = "the socket path '" + path + "' is " + std::to_string(path.size()) +
            " bytes; a UNIX socket path holds at most " +
            std::to_string(sizeof address.sun_path - 1);
    return false;
  }
  std::memcpy(address.sun_path, path.data(), path.size());
  size = socklen_t(offsetof(sockaddr_un, sun_path) + path.size() + 1);
  return true;
}

bool sendAll(int fd, const void* data, std::size_t size) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  while (size > 0) {
    const ssize_t n = ::send(fd, p, size, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    size -= std::size_t(n);
  }
  return true;
}

bool sendMessage(int fd, MessageType type, const void* payload, std::size_t length) {
  const auto header = encodeHeader(type, std::uint32_t(length));
  return sendAll(fd, header.data(), header.size()) && (length == 0 || sendAll(fd, payload, length));
}

int recvAll(int fd, void* data, std::size_t size) {
  auto* p = static_cast<std::uint8_t*>(data);
  std::size_t got = 0;
  while (got < size) {
    const ssize_t n = ::recv(fd, p + got, size - got, 0);
    if (n < 0) {
      if (errno == EINTR) continue;
      return -1;
    }
    if (n == 0) return 0;
    got += std::size_t(n);
  }
  return 1;
}

int receiveMessage(int fd, Message& out, std::string& error) {
  std::uint8_t header[HEADER_SIZE];
  const int r = recvAll(fd, header, sizeof header);
  if (r == 0) return 0;
  if (r < 0) {
    error = errnoText(errno);
    return -1;
  }
  const std::optional<Header> h = decodeHeader(header, error);
  if (!h) return -1;
  if (sentByClient(h->type)) {
    error = "a " + std::string(messageName(h->type)) + " message, which only clients send";
    return -1;
  }
  out.type = h->type;
  out.payload.resize(h->length);
  if (h->length > 0) {
    const int p = recvAll(fd, out.payload.data(), h->length);
    if (p <= 0) {
      error = p == 0 ? "the connection closed inside a " + std::string(messageName(h->type)) +
                           " message"
                     : errnoText(errno);
      return -1;
    }
  }
  return 1;
}

std::string errnoText(int error) { return std::strerror(error); }

}  // namespace grinnell::link::detail
