#pragma once
// POSIX socket helpers the client and the server share: addresses, whole sends without SIGPIPE,
// whole receives, and one message (header and payload) at a time.
#include <cstddef>
#include <string>

#include <sys/socket.h>
#include <sys/un.h>

#include <grinnell/link/link_format.h>

namespace grinnell::link::detail {

// Fills a sockaddr_un for `path`; false with `error` when the path is empty or too long.
bool unixAddress(const std::string& path, sockaddr_un& address, socklen_t& size,
                 std::string& error);

// Sends every byte (retrying after signals); false with errno set on failure. Never raises
// SIGPIPE.
bool sendAll(int fd, const void* data, std::size_t size);

// Sends one message: the header and the payload.
bool sendMessage(int fd, MessageType type, const void* payload, std::size_t length);

// Receives exactly `size` bytes: 1 when done, 0 when the peer closed first, -1 on an error
// (errno set).
int recvAll(int fd, void* data, std::size_t size);

// A message read whole (the client's replies are small enough to hold).
struct Message {
  MessageType type = MessageType::Error;
  std::string payload;
};
// 1 with `out` filled, 0 when the peer closed before a header, -1 with `error` set (a broken
// or malformed message).
int receiveMessage(int fd, Message& out, std::string& error);

std::string errnoText(int error);

}  // namespace grinnell::link::detail
