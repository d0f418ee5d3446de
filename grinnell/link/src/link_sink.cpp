// The host's side of the link (see link_sink.h and docs/live.md).
#include <grinnell/link/link_sink.h>

#include <algorithm>
#include <cerrno>
#include <utility>

#include <fcntl.h>
#include <sys/socket.h>
#include <unistd.h>

#include "socket_io.h"

namespace grinnell::link {

using protocol::Word;

namespace {

constexpr std::size_t PENDING_LIMIT = 16384;  // words held before a WORDS message goes out

}  // namespace

bool isLinkAddress(std::string_view address) { return address.substr(0, 5) == "unix:"; }

bool parseLinkAddress(std::string_view address, std::string& path, std::string& error) {
  if (!isLinkAddress(address)) {
    error = "'" + std::string(address) + "' is not a device address (expected unix:PATH)";
    return false;
  }
  path = std::string(address.substr(5));
  if (path.empty()) {
    error = "'" + std::string(address) + "' names no socket (expected unix:PATH)";
    return false;
  }
  return true;
}

namespace {

// Connects the socket to the server's at `path` (again when a signal interrupts it): "" or why it
// cannot, with what to do.
std::string connectSocket(int fd, const sockaddr_un& sa, socklen_t size, const std::string& path) {
  int rc;
  do {
    rc = ::connect(fd, reinterpret_cast<const sockaddr*>(&sa), size);
  } while (rc != 0 && errno == EINTR);
  if (rc == 0) return {};
  const int e = errno;
  if (e == ENOENT) {
    return "no device server at '" + path +
           "': the socket does not exist (start one with: gmr27 serve --socket " + path + ")";
  }
  if (e == ECONNREFUSED) {
    return "no device server listens at '" + path +
           "': connection refused (a server that stopped, or not a socket)";
  }
  return "cannot connect to '" + path + "': " + detail::errnoText(e);
}

}  // namespace

std::unique_ptr<LinkSink> LinkSink::connect(std::string_view address, const LinkOptions& options,
                                            std::string& error) {
  std::string path;
  if (!parseLinkAddress(address, path, error)) return nullptr;
  sockaddr_un sa{};
  socklen_t size = 0;
  if (!detail::unixAddress(path, sa, size, error)) return nullptr;
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    error = "cannot create a socket: " + detail::errnoText(errno);
    return nullptr;
  }
  auto closeWith = [&](std::string message) -> std::unique_ptr<LinkSink> {
    ::close(fd);
    error = std::move(message);
    return nullptr;
  };
  if (std::string why = connectSocket(fd, sa, size, path); !why.empty())
    return closeWith(std::move(why));

  std::uint8_t flags[4];
  putU32(flags, options.wait ? 0u : HELLO_NO_WAIT);
  // A server that refuses a connection at once (BUSY) may close it before the HELLO arrives: the
  // reply is read all the same.
  std::string sendError;
  if (!detail::sendMessage(fd, MessageType::Hello, flags, sizeof flags)) {
    sendError =
        "the device server at '" + path + "' closed the connection: " + detail::errnoText(errno);
    if (errno != EPIPE && errno != ECONNRESET) return closeWith(sendError);
  }
  for (;;) {
    detail::Message m;
    std::string why;
    const int r = detail::receiveMessage(fd, m, why);
    if (r != 1 && !sendError.empty()) return closeWith(sendError);
    if (r == 0)
      return closeWith("the device server at '" + path +
                       "' closed the connection before it was ready");
    if (r < 0) return closeWith("the device server at '" + path + "' sent a broken reply: " + why);
    switch (m.type) {
      case MessageType::Ready: return std::unique_ptr<LinkSink>(new LinkSink(fd, path, m.payload));
      case MessageType::Waiting:
        if (options.onWaiting) options.onWaiting(m.payload);
        continue;
      case MessageType::Busy:
        return closeWith("device busy: the server at '" + path + "' " + m.payload);
      case MessageType::Error:
        return closeWith("the device server at '" + path +
                         "' refused the connection: " + m.payload);
      default:
        return closeWith("the device server at '" + path + "' sent " +
                         std::string(messageName(m.type)) + " before READY");
    }
  }
}

LinkSink::LinkSink(int fd, std::string path, std::string config)
    : m_fd(fd), m_path(std::move(path)), m_config(std::move(config)) {}

LinkSink::~LinkSink() {
  std::string ignored;
  finish(ignored);
}

void LinkSink::fail(const std::string& what) {
  if (m_error.empty()) m_error = what;
  m_pending.clear();
}

// The connection broke while sending: the server may have said why before it closed.
void LinkSink::failFromServer(const std::string& what) {
  std::string reason;
  if (m_fd >= 0) {
    const int fl = ::fcntl(m_fd, F_GETFL);
    ::fcntl(m_fd, F_SETFL, fl | O_NONBLOCK);
    detail::Message m;
    std::string ignored;
    while (detail::receiveMessage(m_fd, m, ignored) == 1) {
      if (m.type == MessageType::Error) reason = m.payload;
    }
  }
  fail("the device server at '" + m_path + "' " +
       (reason.empty() ? "went away" : "dropped this client: " + reason) + " (" + what +
       ", after " + std::to_string(m_sent) + " words)");
}

bool LinkSink::sendMessage(std::uint8_t type, const std::uint8_t* payload, std::size_t length) {
  if (!ok() || m_fd < 0) return false;
  if (!detail::sendMessage(m_fd, MessageType(type), payload, length)) {
    failFromServer(detail::errnoText(errno));
    return false;
  }
  return true;
}

bool LinkSink::flush() {
  std::size_t at = 0;
  while (ok() && at < m_pending.size()) {
    const std::size_t n = std::min<std::size_t>(MAX_WORDS, m_pending.size() - at);
    m_buffer.resize(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
      const Word w = m_pending[at + i];
      m_buffer[2 * i] = std::uint8_t(w & 0377u);
      m_buffer[2 * i + 1] = std::uint8_t(w >> 8);
    }
    if (!sendMessage(std::uint8_t(MessageType::Words), m_buffer.data(), m_buffer.size())) break;
    m_sent += n;
    at += n;
  }
  m_pending.clear();
  return ok();
}

void LinkSink::write(std::span<const Word> words) {
  if (!ok()) return;
  m_pending.insert(m_pending.end(), words.begin(), words.end());
  if (m_pending.size() >= PENDING_LIMIT) flush();
}

void LinkSink::mark(const protocol::BoxMark& box) {
  if (!flush()) return;
  std::uint8_t payload[MARK_SIZE];
  const int fields[5] = {box.index, box.x, box.y, box.w, box.h};
  for (int i = 0; i < 5; ++i) putU32(payload + 4 * i, std::uint32_t(fields[i]));
  sendMessage(std::uint8_t(MessageType::Mark), payload, sizeof payload);
}

std::size_t LinkSink::read(std::span<Word> out) {
  std::fill(out.begin(), out.end(), Word(0));
  if (out.empty() || !flush()) return 0;
  std::size_t done = 0;
  while (done < out.size()) {
    const std::size_t n = std::min<std::size_t>(MAX_WORDS, out.size() - done);
    std::uint8_t count[4];
    putU32(count, std::uint32_t(n));
    if (!sendMessage(std::uint8_t(MessageType::Read), count, sizeof count)) return 0;
    detail::Message m;
    std::string why;
    const int r = detail::receiveMessage(m_fd, m, why);
    if (r <= 0) {
      fail("the device server at '" + m_path + "' " +
           (r == 0 ? std::string("went away") : "sent a broken reply: " + why) +
           " while the host waited for " + std::to_string(n) + " readback words");
      return 0;
    }
    if (m.type == MessageType::Error) {
      fail("the device server at '" + m_path + "' dropped this client: " + m.payload);
      return 0;
    }
    if (m.type != MessageType::Readback || m.payload.size() != 2 * n) {
      fail("the device server at '" + m_path + "' answered a read of " + std::to_string(n) +
           " words with " + std::string(messageName(m.type)) + " of " +
           std::to_string(m.payload.size()) + " bytes");
      return 0;
    }
    for (std::size_t i = 0; i < n; ++i) {
      out[done + i] =
          Word(std::uint8_t(m.payload[2 * i]) | std::uint8_t(m.payload[2 * i + 1]) << 8);
    }
    done += n;
  }
  return done;
}

bool LinkSink::finish(std::string& error) {
  if (m_fd >= 0) {
    flush();
    ::close(m_fd);
    m_fd = -1;
  }
  error = m_error;
  return ok();
}

}  // namespace grinnell::link
