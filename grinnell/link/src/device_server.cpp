// The device server (see device_server.h and docs/live.md).
//
// Models: one device, many programs in turn (gmr27-sources.md, "Host interface").
// Sources: docs/reference/gmr27-sources.md, "Host interface" (DMA words, the state is global) and
// "Readback" (after RPD).
// Not emulated: the link's timing.
#include <grinnell/link/device_server.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string_view>
#include <utility>

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <grinnell/link/link_format.h>

#include "socket_io.h"

namespace grinnell::link {

using protocol::Word;

namespace {

constexpr std::size_t CHUNK = 65536;  // bytes received from the served client per poll
constexpr int CLOCK_SLICE_MS = 50;    // a wait this long at most between looks at the clock

std::string plural(std::uint64_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", s);
  return text;
}

// One attempt at the bytes a socket takes now: the bytes sent, or -1 (errno set; EAGAIN: full).
ssize_t sendSome(int fd, const std::uint8_t* p, std::size_t size) {
  for (;;) {
    const ssize_t n = ::send(fd, p, size, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n < 0 && errno == EINTR) continue;
    return n;
  }
}

}  // namespace

struct DeviceServer::Client {
  int fd = -1;
  std::uint64_t id = 0;
  bool noWait = false;
  // The message being received.
  std::array<std::uint8_t, HEADER_SIZE> header{};
  std::size_t headerHave = 0;
  bool inMessage = false;
  Header current;
  std::uint32_t remaining = 0;        // payload bytes still to come
  std::vector<std::uint8_t> payload;  // the payload of a message other than WORDS
  std::uint8_t oddByte = 0;           // the low byte of a word split between two receives
  bool haveOdd = false;
  std::uint64_t messageStart = 0;  // byte offset of the current message in this connection
  double deadline = 0.0;           // on the server's clock: HELLO (greeting) or idle (served)
  // What the connection carried.
  std::uint64_t bytes = 0;
  std::uint64_t words = 0;
  std::uint64_t marks = 0;
  std::uint64_t readback = 0;

  ~Client() {
    if (fd >= 0) ::close(fd);
  }
};

DeviceServer::DeviceServer(device::Device& device, ServerOptions options)
    : m_device(device), m_options(std::move(options)), m_chunk(CHUNK) {
  m_clock = m_options.clock ? m_options.clock : std::make_shared<ServerClock>();
  int fds[2];
  if (::pipe2(fds, O_NONBLOCK | O_CLOEXEC) == 0) {
    m_wakeRead = fds[0];
    m_wakeWrite = fds[1];
    m_reserve = ::fcntl(m_wakeRead, F_DUPFD_CLOEXEC, 0);
  }
}

DeviceServer::~DeviceServer() {
  m_active.reset();
  m_waiting.clear();
  m_greeting.clear();
  if (m_listen >= 0) ::close(m_listen);
  if (m_ownsPath) ::unlink(m_path.c_str());
  if (m_wakeRead >= 0) ::close(m_wakeRead);
  if (m_wakeWrite >= 0) ::close(m_wakeWrite);
  if (m_reserve >= 0) ::close(m_reserve);
}

void DeviceServer::log(const std::string& line) const {
  if (m_options.log) m_options.log(line);
}

std::string DeviceServer::describe(const Client& c) const {
  return "client " + std::to_string(c.id);
}

bool DeviceServer::serving() const { return m_active != nullptr; }

void DeviceServer::stop() {
  m_stop.store(true);
  if (m_wakeWrite >= 0) {
    const char byte = 1;
    const ssize_t ignored = ::write(m_wakeWrite, &byte, 1);
    static_cast<void>(ignored);  // a full pipe already wakes the poll
  }
}

bool DeviceServer::listen(const std::string& path, std::string& error) {
  sockaddr_un sa{};
  socklen_t size = 0;
  if (!detail::unixAddress(path, sa, size, error)) return false;
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0) {
    if (!S_ISSOCK(st.st_mode)) {
      error = "'" + path + "' exists and is not a socket; choose another --socket path";
      return false;
    }
    if (st.st_uid != ::geteuid()) {
      error = "'" + path + "' is a socket of another user's (uid " + std::to_string(st.st_uid) +
              "; this server runs as uid " + std::to_string(::geteuid()) +
              "); choose another --socket path";
      return false;
    }
    // A socket file: a live server, or one left by a server that was killed.
    const int probe = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    const bool live =
        probe >= 0 && ::connect(probe, reinterpret_cast<const sockaddr*>(&sa), size) == 0;
    if (probe >= 0) ::close(probe);
    if (live) {
      error = "a device server already listens at '" + path + "'";
      return false;
    }
    ::unlink(path.c_str());
  }
  m_listen = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (m_listen < 0) {
    error = "cannot create a socket: " + detail::errnoText(errno);
    return false;
  }
  if (::bind(m_listen, reinterpret_cast<const sockaddr*>(&sa), size) != 0) {
    error = "cannot create the socket '" + path + "': " + detail::errnoText(errno);
    ::close(m_listen);
    m_listen = -1;
    return false;
  }
  m_path = path;
  m_ownsPath = true;
  // Before listen(): until then nobody can connect, whatever mode bind() gave the file.
  if (::chmod(path.c_str(), m_options.socketMode) != 0) {
    error = "cannot set the mode of the socket '" + path + "': " + detail::errnoText(errno);
    return false;
  }
  if (m_options.socketGroup != gid_t(-1) &&
      ::chown(path.c_str(), uid_t(-1), m_options.socketGroup) != 0) {
    error = "cannot give the socket '" + path + "' to group " +
            std::to_string(m_options.socketGroup) + ": " + detail::errnoText(errno);
    return false;
  }
  if (::listen(m_listen, 16) != 0) {
    error = "cannot listen at '" + path + "': " + detail::errnoText(errno);
    return false;
  }
  return true;
}

// The caller's timeout, shortened to the nearest deadline. While the clock is paused no deadline
// comes, but the wait is cut into slices so that the deadlines count again soon after a resume.
int DeviceServer::waitMs(int timeoutMs) const {
  if (m_clock->paused())
    return timeoutMs < 0 ? CLOCK_SLICE_MS : std::min(timeoutMs, CLOCK_SLICE_MS);
  double next = -1.0;
  auto consider = [&](const Client& c) {
    if (next < 0.0 || c.deadline < next) next = c.deadline;
  };
  for (const auto& c : m_greeting) consider(*c);
  if (m_active) consider(*m_active);
  if (next < 0.0) return timeoutMs;
  const double left = next - m_clock->now();
  const int ms = left <= 0.0 ? 0 : int(std::min(std::ceil(left * 1000.0), 3.6e6));
  return timeoutMs < 0 ? ms : std::min(ms, timeoutMs);
}

// Drops the connections whose deadline passed.
void DeviceServer::expire() {
  const double now = m_clock->now();
  for (std::size_t i = m_greeting.size(); i-- > 0;) {
    if (m_greeting[i]->deadline > now) continue;
    std::unique_ptr<Client> c = std::move(m_greeting[i]);
    m_greeting.erase(m_greeting.begin() + std::ptrdiff_t(i));
    drop(*c, "said no HELLO within " + seconds(m_options.helloTimeout), true);
  }
  if (m_active && m_active->deadline <= now) {
    drop(*m_active,
         "sent nothing for " + seconds(m_options.idleTimeout) +
             "; the device goes to the next client",
         true);
  }
}

void DeviceServer::poll(int timeoutMs) {
  if (m_stop.load()) return;
  if (m_reserve < 0) m_reserve = ::fcntl(m_wakeRead, F_DUPFD_CLOEXEC, 0);
  if (m_reserve >= 0) m_listenPaused = false;  // a descriptor was freed: listen again
  std::vector<pollfd> fds;
  fds.push_back({m_wakeRead, POLLIN, 0});
  fds.push_back({m_listen, short(m_listenPaused ? 0 : POLLIN), 0});
  const std::size_t greetingAt = fds.size();
  for (const auto& c : m_greeting) fds.push_back({c->fd, POLLIN, 0});
  const std::size_t waitingAt = fds.size();
  // A waiting client is watched only for leaving: its words stay in the socket until its turn.
  for (const auto& c : m_waiting) fds.push_back({c->fd, POLLRDHUP, 0});
  const std::size_t activeAt = fds.size();
  if (m_active) fds.push_back({m_active->fd, POLLIN, 0});

  int n;
  do {
    n = ::poll(fds.data(), nfds_t(fds.size()), waitMs(timeoutMs));
  } while (n < 0 && errno == EINTR && !m_stop.load());
  if (m_stop.load()) return;
  if (n <= 0) {
    expire();
    promote();
    return;
  }

  if (fds[0].revents) {
    char drain[64];
    while (::read(m_wakeRead, drain, sizeof drain) > 0) {}
  }
  // The served client first, so a departure makes room for the queue below.
  if (m_active && activeAt < fds.size() && fds[activeAt].revents) receive(*m_active);

  // Departures from the queue, newest first so the indices stay valid.
  for (std::size_t i = m_waiting.size(); i-- > 0;) {
    if (fds[waitingAt + i].revents & (POLLRDHUP | POLLHUP | POLLERR)) {
      log(describe(*m_waiting[i]) + ": left the queue before its turn");
      m_waiting.erase(m_waiting.begin() + std::ptrdiff_t(i));
    }
  }
  promote();  // the queue goes before clients greeted now
  std::vector<Client*> greeting;
  for (std::size_t i = 0; i < m_greeting.size(); ++i) {
    if (fds[greetingAt + i].revents) greeting.push_back(m_greeting[i].get());
  }
  for (Client* c : greeting) handshake(*c);
  if (fds[1].revents & POLLIN) accept();
  expire();
  promote();
}

void DeviceServer::drain() {
  accept();  // connections made before the stop, still in the backlog
  promote();
  std::vector<Client*> greeting;
  for (const auto& c : m_greeting) greeting.push_back(c.get());
  for (Client* c : greeting) handshake(*c);  // a whole HELLO queues it; else it stays
  for (;;) {
    promote();
    if (!m_active) break;
    Client* c = m_active.get();
    while (m_active.get() == c) {
      const std::uint64_t before = c->bytes;
      if (!receive(*c)) break;        // it closed, or was dropped
      if (c->bytes == before) break;  // its socket would block: all it sent is executed
    }
    if (m_active.get() == c) drop(*c, "the server stops; everything it sent was executed", false);
  }
}

void DeviceServer::accept() {
  if (m_listen < 0) return;
  for (;;) {
    const int fd = ::accept4(m_listen, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
    if (fd < 0) {
      if (errno == EINTR) continue;
      if ((errno == EMFILE || errno == ENFILE) && m_reserve >= 0) {
        // At the descriptor limit: the spare makes room to take the connection and refuse it, so
        // that it does not stay in the backlog and wake every poll.
        ::close(m_reserve);
        m_reserve = -1;
        const int late = ::accept4(m_listen, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
        if (late >= 0) refuse(late, "has no file descriptor left for another connection");
        m_reserve = ::fcntl(m_wakeRead, F_DUPFD_CLOEXEC, 0);
        if (late >= 0) continue;
      }
      if ((errno == EMFILE || errno == ENFILE) && m_reserve < 0) {
        m_listenPaused = true;  // polled again when a connection closes
        log("no file descriptor left: new connections wait until one closes");
      }
      return;  // EAGAIN: no more; other errors: the peer went before we took it
    }
    if (m_greeting.size() >= m_options.maxConnecting) {
      refuse(fd,
             "has " + std::to_string(m_greeting.size()) + " connections that have not said HELLO");
      continue;
    }
    auto c = std::make_unique<Client>();
    c->fd = fd;
    c->id = m_nextId++;
    c->deadline = m_clock->now() + m_options.helloTimeout;
    log(describe(*c) + ": connected");
    m_greeting.push_back(std::move(c));
  }
}

// BUSY at once (one attempt, never waiting) and closed; the connection is counted, not kept.
void DeviceServer::refuse(int fd, const std::string& why) {
  const std::uint64_t id = m_nextId++;
  const auto header = encodeHeader(MessageType::Busy, std::uint32_t(why.size()));
  std::vector<std::uint8_t> bytes(header.begin(), header.end());
  bytes.insert(bytes.end(), why.begin(), why.end());
  const ssize_t ignored = sendSome(fd, bytes.data(), bytes.size());
  static_cast<void>(ignored);  // a client that cannot take even this learns it from the close
  ::close(fd);
  log("client " + std::to_string(id) + ": refused at once: the server " + why);
}

// One whole message within the reply deadline, or false (errno ETIMEDOUT when it ran out).
bool DeviceServer::reply(Client& c, MessageType type, const void* payload, std::size_t length) {
  const auto header = encodeHeader(type, std::uint32_t(length));
  std::vector<std::uint8_t> bytes(header.begin(), header.end());
  const auto* p = static_cast<const std::uint8_t*>(payload);
  bytes.insert(bytes.end(), p, p + length);
  const double deadline = m_clock->now() + m_options.replyTimeout;
  std::size_t at = 0;
  while (at < bytes.size()) {
    const ssize_t n = sendSome(c.fd, bytes.data() + at, bytes.size() - at);
    if (n > 0) {
      at += std::size_t(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) return false;
    const double left = deadline - m_clock->now();
    if (left <= 0.0) {
      errno = ETIMEDOUT;
      return false;
    }
    pollfd pfd{c.fd, POLLOUT, 0};
    const int ms = int(std::min<double>(std::ceil(left * 1000.0), CLOCK_SLICE_MS));
    if (::poll(&pfd, 1, ms) < 0 && errno != EINTR) return false;
  }
  return true;
}

// Reads the HELLO, and no byte past it: words a client sends early stay in its socket. The bytes
// of a HELLO that arrives in pieces are kept in the client's payload buffer.
void DeviceServer::handshake(Client& c) {
  constexpr std::size_t HELLO_BYTES = HEADER_SIZE + 4;
  const std::size_t have = c.headerHave;
  c.payload.resize(HELLO_BYTES);
  const ssize_t n = ::recv(c.fd, c.payload.data() + have, HELLO_BYTES - have, 0);
  if (n < 0 && (errno == EINTR || errno == EAGAIN)) return;
  std::unique_ptr<Client> owned;
  for (auto it = m_greeting.begin(); it != m_greeting.end(); ++it) {
    if (it->get() == &c) {
      owned = std::move(*it);
      m_greeting.erase(it);
      break;
    }
  }
  if (n <= 0) {
    log(describe(c) + ": closed before saying HELLO");
    return;
  }
  c.headerHave = have + std::size_t(n);
  c.bytes = c.headerHave;
  std::string error;
  if (c.headerHave >= HEADER_SIZE) {
    const std::optional<Header> h = decodeHeader(c.payload.data(), error);
    if (h && h->type != MessageType::Hello) {
      error = "the first message is " + std::string(messageName(h->type)) + ", not HELLO";
    }
    if (error.empty() && c.headerHave == HELLO_BYTES) {
      const std::uint32_t flags = getU32(c.payload.data() + HEADER_SIZE);
      if (flags & ~HELLO_NO_WAIT)
        error = "HELLO flags " + std::to_string(flags) + " name unknown options";
    }
  }
  if (!error.empty()) {
    drop(c, "malformed message at byte 0: " + error, true);
    return;
  }
  if (c.headerHave < HELLO_BYTES) {
    m_greeting.push_back(std::move(owned));  // the rest of the HELLO comes later
    return;
  }
  c.noWait = (getU32(c.payload.data() + HEADER_SIZE) & HELLO_NO_WAIT) != 0;
  c.headerHave = 0;
  c.payload.clear();
  admit(std::move(owned));
}

void DeviceServer::admit(std::unique_ptr<Client> c) {
  const std::string spec = m_device.config().spec();
  if (!m_active) {
    if (!reply(*c, MessageType::Ready, spec.data(), spec.size())) {
      log(describe(*c) + ": went away before READY");
      return;
    }
    ++m_served;
    c->deadline = m_clock->now() + m_options.idleTimeout;
    log(describe(*c) + ": served");
    m_active = std::move(c);
    return;
  }
  std::string busy;
  if (c->noWait) {
    busy = "is serving " + describe(*m_active) + " (this client asked not to wait)";
  } else if (!m_options.queue) {
    busy = "is serving " + describe(*m_active) + " and does not queue clients";
  } else if (m_waiting.size() >= m_options.maxWaiting) {
    busy = "is serving " + describe(*m_active) + " with " + std::to_string(m_waiting.size()) +
           " clients waiting already";
  }
  if (!busy.empty()) {
    reply(*c, MessageType::Busy, busy.data(), busy.size());
    log(describe(*c) + ": told the device is busy: the server " + busy);
    return;
  }
  const std::string text = describe(*c) + " waits behind " + describe(*m_active) + " (position " +
                           std::to_string(m_waiting.size() + 1) + ")";
  if (!reply(*c, MessageType::Waiting, text.data(), text.size())) {
    log(describe(*c) + ": went away before its turn");
    return;
  }
  log(describe(*c) + ": waiting (position " + std::to_string(m_waiting.size() + 1) + ")");
  m_waiting.push_back(std::move(c));
}

void DeviceServer::promote() {
  while (!m_active && !m_waiting.empty()) {
    std::unique_ptr<Client> next = std::move(m_waiting.front());
    m_waiting.pop_front();
    admit(std::move(next));
  }
}

bool DeviceServer::receive(Client& c) {
  const ssize_t n = ::recv(c.fd, m_chunk.data(), m_chunk.size(), 0);
  if (n < 0 && (errno == EINTR || errno == EAGAIN)) return true;
  if (n <= 0) {
    const std::string cause = n == 0 ? "closed" : "broke (" + detail::errnoText(errno) + ")";
    if (c.inMessage || c.headerHave > 0) {
      std::string what = "the connection " + cause + " inside a ";
      if (c.inMessage) {
        what += std::string(messageName(c.current.type)) + " message at byte " +
                std::to_string(c.messageStart);
        if (c.current.type == MessageType::Words) {
          const std::uint32_t words = c.current.length / 2;
          const std::uint32_t got = (c.current.length - c.remaining) / 2;
          what += ": " + std::to_string(got) + " of its " + std::to_string(words) +
                  " words arrived and were executed";
        }
      } else {
        what += "message header at byte " + std::to_string(c.messageStart);
      }
      drop(c, what, false);
    } else {
      drop(c, "done", false);
    }
    return false;
  }
  c.bytes += std::uint64_t(n);
  c.deadline = m_clock->now() + m_options.idleTimeout;
  return handle(c, m_chunk.data(), std::size_t(n));
}

bool DeviceServer::handle(Client& c, const std::uint8_t* data, std::size_t size) {
  std::vector<Word> words;
  const std::uint64_t start = c.bytes - size;  // offset of data[0] in the connection
  std::size_t i = 0;
  while (i < size) {
    if (!c.inMessage) {
      if (c.headerHave == 0) c.messageStart = start + i;
      const std::size_t take = std::min(HEADER_SIZE - c.headerHave, size - i);
      std::memcpy(c.header.data() + c.headerHave, data + i, take);
      c.headerHave += take;
      i += take;
      if (c.headerHave < HEADER_SIZE) break;
      c.headerHave = 0;
      std::string error;
      const std::optional<Header> h = decodeHeader(c.header.data(), error);
      if (h && !sentByClient(h->type)) {
        error = std::string(messageName(h->type)) + " is a message only the server sends";
      } else if (h && h->type == MessageType::Hello) {
        error = "a second HELLO";
      }
      if (!error.empty()) {
        drop(c, "malformed message at byte " + std::to_string(c.messageStart) + ": " + error, true);
        return false;
      }
      c.current = *h;
      c.remaining = h->length;
      c.inMessage = true;
      c.payload.clear();
      c.haveOdd = false;
      continue;
    }
    const std::size_t take = std::min<std::size_t>(c.remaining, size - i);
    if (c.current.type == MessageType::Words) {
      // Every whole word that has arrived is executed now, before the rest of the message.
      words.clear();
      std::size_t k = i;
      if (c.haveOdd && k < i + take) {
        words.push_back(Word(c.oddByte | data[k] << 8));
        c.haveOdd = false;
        ++k;
      }
      for (; k + 1 < i + take; k += 2) words.push_back(Word(data[k] | data[k + 1] << 8));
      if (k < i + take) {
        c.oddByte = data[k];
        c.haveOdd = true;
      }
      m_device.execute(words);
      c.words += words.size();
    } else {
      c.payload.insert(c.payload.end(), data + i, data + i + take);
    }
    i += take;
    c.remaining -= std::uint32_t(take);
    if (c.remaining == 0) {
      c.inMessage = false;
      if (!finishMessage(c)) return false;
    }
  }
  return true;
}

bool DeviceServer::finishMessage(Client& c) {
  switch (c.current.type) {
    case MessageType::Words: return true;
    case MessageType::Mark: {
      protocol::BoxMark box;
      int* fields[5] = {&box.index, &box.x, &box.y, &box.w, &box.h};
      for (int k = 0; k < 5; ++k) *fields[k] = int(std::int32_t(getU32(c.payload.data() + 4 * k)));
      ++c.marks;
      if (m_options.onMark) m_options.onMark(box);
      return true;
    }
    case MessageType::Read: {
      const std::uint32_t count = getU32(c.payload.data());
      if (count == 0 || count > MAX_WORDS) {
        drop(c,
             "malformed message at byte " + std::to_string(c.messageStart) + ": READ of " +
                 std::to_string(count) + " words (1 to 65,536 allowed)",
             true);
        return false;
      }
      std::vector<Word> out(count);
      m_device.read(out);
      std::vector<std::uint8_t> bytes(2 * std::size_t(count));
      for (std::size_t k = 0; k < out.size(); ++k) {
        bytes[2 * k] = std::uint8_t(out[k] & 0377u);
        bytes[2 * k + 1] = std::uint8_t(out[k] >> 8);
      }
      c.readback += count;
      if (!reply(c, MessageType::Readback, bytes.data(), bytes.size())) {
        const std::string why = errno == ETIMEDOUT
                                    ? "not taken within " + seconds(m_options.replyTimeout)
                                    : detail::errnoText(errno);
        drop(c,
             "did not take its " + plural(count, "readback word", "readback words") + " (" + why +
                 ")",
             false);
        return false;
      }
      c.deadline = m_clock->now() + m_options.idleTimeout;  // the time it took is not idleness
      return true;
    }
    default: return true;  // the header check admits no other type from a client
  }
}

void DeviceServer::drop(Client& c, const std::string& why, bool tellClient) {
  if (tellClient) {
    // One attempt, never waiting: a client being dropped for taking nothing would only stall
    // the server again.
    const auto header = encodeHeader(MessageType::Error, std::uint32_t(why.size()));
    std::vector<std::uint8_t> bytes(header.begin(), header.end());
    bytes.insert(bytes.end(), why.begin(), why.end());
    const ssize_t ignored = sendSome(c.fd, bytes.data(), bytes.size());
    static_cast<void>(ignored);
  }

  log(describe(c) + ": " + why + "; " + plural(c.words, "word", "words") + ", " +
      plural(c.marks, "box mark", "box marks") + ", " +
      plural(c.readback, "readback word", "readback words"));
  if (m_active.get() == &c) m_active.reset();
}

}  // namespace grinnell::link
