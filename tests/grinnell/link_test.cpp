// The link and the device server over a real UNIX socket in a temporary folder: clients in
// turn (the second sees the first's picture, through readback), a waiting client and a busy
// one, a client killed in the middle of a WORDS message (everything it sent stays executed, the
// next client is served), garbage of many kinds (logged, that client dropped, the next served),
// and the errors a host sees (no socket, refused, server gone).
#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <thread>

#include <dirent.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <grinnell/link/device_server.h>
#include <grinnell/link/link_format.h>
#include <grinnell/link/link_sink.h>
#include <grinnell/link/server_clock.h>

#include "device_helpers.h"

namespace {

using namespace grinnell_test;
using grinnell::link::DeviceServer;
using grinnell::link::LinkOptions;
using grinnell::link::LinkSink;
using grinnell::link::MessageType;
using grinnell::protocol::BoxMark;
namespace link = grinnell::link;

// Raw bytes of one message, for the clients that misbehave on purpose.
std::vector<std::uint8_t> message(MessageType type, const std::vector<std::uint8_t>& payload) {
  const auto h = link::encodeHeader(type, std::uint32_t(payload.size()));
  std::vector<std::uint8_t> out(h.begin(), h.end());
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

std::vector<std::uint8_t> hello(std::uint32_t flags = 0) {
  std::vector<std::uint8_t> p(4);
  link::putU32(p.data(), flags);
  return message(MessageType::Hello, p);
}

std::vector<std::uint8_t> wordBytes(const std::vector<Word>& words) {
  std::vector<std::uint8_t> p;
  for (Word w : words) {
    p.push_back(std::uint8_t(w & 0377));
    p.push_back(std::uint8_t(w >> 8));
  }
  return p;
}

int rawConnect(const std::string& path) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un sa{};
  sa.sun_family = AF_UNIX;
  std::snprintf(sa.sun_path, sizeof sa.sun_path, "%s", path.c_str());
  if (::connect(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

void sendBytes(int fd, const std::vector<std::uint8_t>& bytes) {
  std::size_t at = 0;
  while (at < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + at, bytes.size() - at, MSG_NOSIGNAL);
    if (n <= 0) return;
    at += std::size_t(n);
  }
}

// A raw client that has said HELLO and read the server's first answer (READY or WAITING).
int helloClient(const std::string& path, MessageType& answer) {
  const int fd = rawConnect(path);
  if (fd < 0) return -1;
  sendBytes(fd, hello());
  std::uint8_t header[link::HEADER_SIZE];
  std::size_t got = 0;
  while (got < sizeof header) {
    const ssize_t n = ::recv(fd, header + got, sizeof header - got, 0);
    if (n <= 0) return fd;
    got += std::size_t(n);
  }
  answer = MessageType(header[5]);
  std::vector<std::uint8_t> text(link::getU32(header + 8));
  std::size_t have = 0;
  while (have < text.size()) {
    const ssize_t n = ::recv(fd, text.data() + have, text.size() - have, 0);
    if (n <= 0) break;
    have += std::size_t(n);
  }
  return fd;
}

// Reads exactly `size` bytes; false at the end of the stream or on an error.
bool readFully(int fd, std::uint8_t* data, std::size_t size) {
  std::size_t got = 0;
  while (got < size) {
    const ssize_t n = ::recv(fd, data + got, size - got, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    got += std::size_t(n);
  }
  return true;
}

// Everything the server sends until it closes: the messages' types.
std::vector<MessageType> drain(int fd) {
  std::vector<MessageType> types;
  std::uint8_t header[link::HEADER_SIZE];
  for (;;) {
    std::size_t got = 0;
    while (got < sizeof header) {
      const ssize_t n = ::recv(fd, header + got, sizeof header - got, 0);
      if (n <= 0) return types;
      got += std::size_t(n);
    }
    types.push_back(MessageType(header[5]));
    std::vector<std::uint8_t> skip(link::getU32(header + 8));
    std::size_t have = 0;
    while (have < skip.size()) {
      const ssize_t n = ::recv(fd, skip.data() + have, skip.size() - have, 0);
      if (n <= 0) return types;
      have += std::size_t(n);
    }
  }
}

// A picture: line `y`, elements 0..n-1 of channel 0 get (7 i + 1) mod 256.
std::vector<Word> lineWords(unsigned y, unsigned n) {
  std::vector<Word> w = {enc::LDC(1), enc::LSM(07777), enc::LWM(lwm::Z), enc::LUM(lum::EBA),
                         enc::LEB(1), enc::LEA(0),     enc::LLA(y)};
  for (unsigned i = 0; i < n; ++i) w.push_back(enc::WID((7 * i + 1) & 0377u));
  return w;
}

// Reads n pixels of channel `ch`'s line y from element 0 through the link (memory readback).
std::vector<Word> readLine(LinkSink& sink, unsigned ch, unsigned y, std::size_t n) {
  sink.write(std::vector<Word>{enc::LDC(1u << ch), enc::LSM(07777), enc::LUM(lum::EBA), enc::LEB(1),
                               enc::LEA(0), enc::LLA(y), enc::SPD(spd::MEMORY), enc::RPD()});
  std::vector<Word> out(n);
  EXPECT_EQ(sink.read(out), n) << sink.error();
  return out;
}

class LinkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char dir[] = "/tmp/gmr27-link-XXXXXX";
    ASSERT_NE(::mkdtemp(dir), nullptr);
    m_dir = dir;
    m_path = m_dir + "/gmr27.sock";
    m_address = "unix:" + m_path;
    link::ServerOptions options;
    tune(options);
    options.log = [this](const std::string& line) {
      std::lock_guard lock(m_mutex);
      m_log.push_back(line);
    };
    options.onMark = [this](const BoxMark& box) {
      std::lock_guard lock(m_mutex);
      m_marks.push_back(box);
    };
    m_server = std::make_unique<DeviceServer>(m_device, options);
    std::string error;
    ASSERT_TRUE(m_server->listen(m_path, error)) << error;
  }

  // A fixture that needs other options than the defaults sets them here.
  virtual void tune(link::ServerOptions&) {}

  void TearDown() override {
    stopServing();
    m_server.reset();
    std::filesystem::remove_all(m_dir);
  }

  void startServing() {
    m_thread = std::thread([this] {
      while (!m_server->stopped()) m_server->poll(-1);
    });
  }

  // After this the test may look at the device.
  void stopServing() {
    if (m_thread.joinable()) {
      m_server->stop();
      m_thread.join();
    }
  }

  std::unique_ptr<LinkSink> connect(bool wait = true) {
    std::string error;
    LinkOptions o;
    o.wait = wait;
    std::unique_ptr<LinkSink> s = LinkSink::connect(m_address, o, error);
    EXPECT_TRUE(s) << error;
    return s;
  }

  // Waits until the server has logged a line containing `text` (the server runs on its own
  // thread; this bounds the wait so a broken server fails the test instead of hanging it).
  bool logged(const std::string& text) {
    for (int i = 0; i < 20000; ++i) {
      {
        std::lock_guard lock(m_mutex);
        for (const std::string& l : m_log) {
          if (l.find(text) != std::string::npos) return true;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return false;
  }

  // Index of the first log line containing `text`, or -1.
  int logIndex(const std::string& text) {
    std::lock_guard lock(m_mutex);
    for (std::size_t i = 0; i < m_log.size(); ++i) {
      if (m_log[i].find(text) != std::string::npos) return int(i);
    }
    return -1;
  }

  std::string logText() {
    std::lock_guard lock(m_mutex);
    std::string all;
    for (const std::string& l : m_log) all += l + "\n";
    return all;
  }

  Device m_device;
  std::unique_ptr<DeviceServer> m_server;
  std::thread m_thread;
  std::string m_dir, m_path, m_address;
  std::mutex m_mutex;
  std::vector<std::string> m_log;
  std::vector<BoxMark> m_marks;
};

TEST_F(LinkTest, TwoClientsInTurnTheSecondSeesTheFirstsPicture) {
  startServing();
  {
    std::unique_ptr<LinkSink> a = connect();
    ASSERT_TRUE(a);
    EXPECT_EQ(a->deviceConfig(), "default");
    a->mark({3, 0, 0, 64, 64});
    a->write(lineWords(10, 100));
    std::string error;
    ASSERT_TRUE(a->finish(error)) << error;
  }
  std::unique_ptr<LinkSink> b = connect();
  ASSERT_TRUE(b);
  const std::vector<Word> got = readLine(*b, 0, 10, 120);
  for (unsigned i = 0; i < 120; ++i) {
    EXPECT_EQ(got[i], i < 100 ? Word((7 * i + 1) & 0377u) : Word(0)) << "element " << i;
  }
  std::string error;
  ASSERT_TRUE(b->finish(error)) << error;
  ASSERT_TRUE(logged("client 2: done"));
  stopServing();
  EXPECT_EQ(m_server->clientsServed(), 2u);
  EXPECT_EQ(m_device.counters().words, 107u + 8u);
  EXPECT_EQ(m_device.counters().readbackWords, 120u);
  ASSERT_EQ(m_marks.size(), 1u);
  EXPECT_EQ(m_marks[0], (BoxMark{3, 0, 0, 64, 64}));
  EXPECT_NE(logText().find("client 1: done; 107 words, 1 box mark, 0 readback words"),
            std::string::npos)
      << logText();
}

TEST_F(LinkTest, ReadbackOfARegionWrittenByTheFirstClient) {
  startServing();
  {
    std::unique_ptr<LinkSink> a = connect();
    ASSERT_TRUE(a);
    // A filled rectangle in green, elements 20-29 of lines 40-44, value 0123 (LSM is the colour).
    a->write(std::vector<Word>{enc::LDC(2), enc::LWM(lwm::Z), enc::LSM(0123), enc::LEA(20),
                               enc::LLA(40), enc::LEB(9), enc::LLB(4, true)});
  }
  std::unique_ptr<LinkSink> b = connect();
  ASSERT_TRUE(b);
  for (unsigned y = 38; y <= 46; ++y) {
    const std::vector<Word> got = readLine(*b, 1, y, 40);
    for (unsigned x = 0; x < 40; ++x) {
      const bool inside = x >= 20 && x <= 29 && y >= 40 && y <= 44;
      EXPECT_EQ(got[x], inside ? Word(0123) : Word(0)) << "(" << x << ", " << y << ")";
    }
  }
}

TEST_F(LinkTest, ASecondClientWaitsUntilTheFirstIsDone) {
  startServing();
  std::unique_ptr<LinkSink> a = connect();
  ASSERT_TRUE(a);
  std::atomic<bool> bReady{false};
  std::string waitingText;
  std::unique_ptr<LinkSink> b;
  std::thread other([&] {
    std::string error;
    LinkOptions o;
    o.onWaiting = [&](const std::string& text) { waitingText = text; };
    b = LinkSink::connect(m_address, o, error);
    bReady = true;
  });
  ASSERT_TRUE(logged("client 2: waiting (position 1)"));
  EXPECT_FALSE(bReady.load());
  a->write(lineWords(5, 30));
  std::string error;
  ASSERT_TRUE(a->finish(error)) << error;
  other.join();
  ASSERT_TRUE(b);
  EXPECT_EQ(waitingText, "client 2 waits behind client 1 (position 1)");
  const std::vector<Word> got = readLine(*b, 0, 5, 30);
  for (unsigned i = 0; i < 30; ++i) EXPECT_EQ(got[i], Word((7 * i + 1) & 0377u));
}

TEST_F(LinkTest, AClientThatWillNotWaitIsToldTheDeviceIsBusy) {
  startServing();
  std::unique_ptr<LinkSink> a = connect();
  ASSERT_TRUE(a);
  std::string error;
  LinkOptions o;
  o.wait = false;
  EXPECT_FALSE(LinkSink::connect(m_address, o, error));
  EXPECT_EQ(error, "device busy: the server at '" + m_path +
                       "' is serving client 1 (this client asked not to wait)");
  ASSERT_TRUE(a->finish(error)) << error;
  // Once the first is done the device is free again.
  EXPECT_TRUE(LinkSink::connect(m_address, o, error)) << error;
}

TEST_F(LinkTest, AClientKilledMidStreamLosesNothingItSent) {
  // The child is forked before the server's thread exists; it connects, says HELLO, announces a
  // WORDS message of 1000 words, sends 500 words and one byte of the next, and is killed.
  const std::vector<Word> words = lineWords(10, 993);
  ASSERT_EQ(words.size(), 1000u);
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const int fd = rawConnect(m_path);
    if (fd < 0) ::_exit(1);
    sendBytes(fd, hello());
    // READY, read whole (its header and payload may come in separate pieces): a byte left
    // unread when the client dies would make its end reset the connection instead of closing it.
    std::uint8_t header[link::HEADER_SIZE];
    std::string headerError;
    if (!readFully(fd, header, sizeof header)) ::_exit(2);
    const std::optional<link::Header> readyHeader = link::decodeHeader(header, headerError);
    if (!readyHeader || readyHeader->type != MessageType::Ready) ::_exit(2);
    std::vector<std::uint8_t> payload(readyHeader->length);
    if (!payload.empty() && !readFully(fd, payload.data(), payload.size())) ::_exit(2);
    std::vector<std::uint8_t> frame = message(MessageType::Words, wordBytes(words));
    frame.resize(link::HEADER_SIZE + 1001);  // 500 words and a half
    sendBytes(fd, frame);
    const char done = 1;
    if (::write(ready[1], &done, 1) != 1) ::_exit(3);
    for (;;) ::pause();
  }
  ::close(ready[1]);
  startServing();
  char done = 0;
  ASSERT_EQ(::read(ready[0], &done, 1), 1);
  ::close(ready[0]);
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));

  // A new client is served, and sees every word that arrived: 7 set-up words and 493 pixels.
  std::unique_ptr<LinkSink> b = connect();
  ASSERT_TRUE(b);
  const std::vector<Word> got = readLine(*b, 0, 10, 512);
  for (unsigned i = 0; i < 512; ++i) {
    EXPECT_EQ(got[i], i < 493 ? Word((7 * i + 1) & 0377u) : Word(0)) << "element " << i;
  }
  std::string error;
  ASSERT_TRUE(b->finish(error)) << error;
  ASSERT_TRUE(logged("client 2: done"));
  stopServing();
  EXPECT_EQ(m_device.counters().words, 500u + 8u);
  EXPECT_NE(
      logText().find("client 1: the connection closed inside a WORDS message at byte 16: 500 of "
                     "its 1000 words arrived and were executed; 500 words"),
      std::string::npos)
      << logText();
}

struct Garbage {
  const char* name;
  std::vector<std::uint8_t> bytes;
  const char* logged;   // what the server says about it
  std::uint64_t words;  // words of it the device executed
  bool errorReply;      // the server answers ERROR before closing
};

std::vector<Garbage> garbage() {
  std::vector<Garbage> g;
  std::vector<std::uint8_t> noise;
  std::uint32_t x = 12345;
  for (int i = 0; i < 3000; ++i) {
    x = x * 1103515245u + 12345u;
    noise.push_back(std::uint8_t(x >> 16));
  }
  g.push_back({"noise", noise, "malformed message at byte 0: not a link message", 0, true});
  auto h = hello();
  auto cat = [](std::vector<std::uint8_t> a, const std::vector<std::uint8_t>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  auto twoWords = message(MessageType::Words, wordBytes({enc::LDC(1), enc::WID(7)}));
  g.push_back({"words_before_hello", twoWords, "the first message is WORDS, not HELLO", 0, true});
  g.push_back({"unknown_flags", hello(6), "HELLO flags 6 name unknown options", 0, true});
  auto v2 = h;
  v2[4] = 2;
  g.push_back({"version_2", v2, "link version 2", 0, true});
  g.push_back({"server_type", cat(cat(h, twoWords), message(MessageType::Ready, {'x'})),
               "malformed message at byte 32: READY is a message only the server sends", 2, true});
  g.push_back({"odd_length", cat(h, message(MessageType::Words, {1, 2, 3})),
               "WORDS message of 3 bytes: its payload must be a whole number of words", 0, true});
  auto huge = link::encodeHeader(MessageType::Words, 200000);
  g.push_back({"too_long", cat(h, std::vector<std::uint8_t>(huge.begin(), huge.end())),
               "its payload exceeds 65,536 words", 0, true});
  g.push_back({"read_zero", cat(h, message(MessageType::Read, {0, 0, 0, 0})),
               "READ of 0 words (1 to 65,536 allowed)", 0, true});
  g.push_back({"second_hello", cat(cat(h, twoWords), h), "a second HELLO", 2, true});
  auto reserved = cat(h, twoWords);
  reserved[16 + 6] = 1;
  g.push_back({"reserved_bytes", reserved, "header bytes 6-7 are reserved", 0, true});
  auto half = cat(h, twoWords);
  half.resize(half.size() + 5);
  std::copy(h.begin(), h.begin() + 5, half.end() - 5);
  g.push_back({"truncated_header", half, "the connection closed inside a message header at byte 32",
               2, false});
  g.push_back({"closed_before_hello", {'G', '2'}, "closed before saying HELLO", 0, false});
  return g;
}

class LinkGarbageTest : public LinkTest, public ::testing::WithParamInterface<Garbage> {};

TEST_P(LinkGarbageTest, IsLoggedTheClientDroppedAndTheNextServed) {
  const Garbage& g = GetParam();
  startServing();
  const int fd = rawConnect(m_path);
  ASSERT_GE(fd, 0);
  sendBytes(fd, g.bytes);
  if (!g.errorReply) ::shutdown(fd, SHUT_WR);
  const std::vector<MessageType> replies = drain(fd);
  ::close(fd);
  EXPECT_EQ(!replies.empty() && replies.back() == MessageType::Error, g.errorReply);
  ASSERT_TRUE(logged(g.logged)) << logText();

  std::unique_ptr<LinkSink> next = connect();
  ASSERT_TRUE(next);
  const std::vector<Word> got = readLine(*next, 0, 0, 2);
  EXPECT_EQ(got[0], g.words == 2 ? Word(7) : Word(0));
  std::string error;
  ASSERT_TRUE(next->finish(error)) << error;
  ASSERT_TRUE(logged("client 2: done"));
  stopServing();
  EXPECT_EQ(m_device.counters().words, g.words + 8u);
}

INSTANTIATE_TEST_SUITE_P(Kinds, LinkGarbageTest, ::testing::ValuesIn(garbage()),
                         [](const auto& p) { return std::string(p.param.name); });

TEST_F(LinkTest, AHostSeesTheServerGo) {
  startServing();
  std::unique_ptr<LinkSink> a = connect();
  ASSERT_TRUE(a);
  stopServing();
  m_server.reset();  // closes the connection
  a->write(std::vector<Word>(40000, enc::NOP()));
  std::vector<Word> out(4);
  EXPECT_EQ(a->read(out), 0u);
  EXPECT_FALSE(a->ok());
  EXPECT_NE(a->error().find("the device server at '" + m_path + "' went away"), std::string::npos)
      << a->error();
  std::string error;
  EXPECT_FALSE(a->finish(error));
  EXPECT_EQ(error, a->error());
}

TEST_F(LinkTest, ErrorsForAMissingSocketARefusedOneAndBadAddresses) {
  std::string error;
  EXPECT_FALSE(LinkSink::connect("unix:" + m_dir + "/none.sock", {}, error));
  EXPECT_EQ(error, "no device server at '" + m_dir +
                       "/none.sock': the socket does not exist (start one "
                       "with: gmr27 serve --socket " +
                       m_dir + "/none.sock)");
  // A socket file nobody listens on (a server that was killed).
  const std::string stale = m_dir + "/stale.sock";
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un sa{};
  sa.sun_family = AF_UNIX;
  std::snprintf(sa.sun_path, sizeof sa.sun_path, "%s", stale.c_str());
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa), 0);
  ::close(fd);
  EXPECT_FALSE(LinkSink::connect("unix:" + stale, {}, error));
  EXPECT_NE(error.find("no device server listens at '" + stale + "': connection refused"),
            std::string::npos)
      << error;
  EXPECT_FALSE(LinkSink::connect("tcp:localhost", {}, error));
  EXPECT_EQ(error, "'tcp:localhost' is not a device address (expected unix:PATH)");
  EXPECT_FALSE(LinkSink::connect("unix:", {}, error));
  EXPECT_EQ(error, "'unix:' names no socket (expected unix:PATH)");
  EXPECT_FALSE(LinkSink::connect("unix:/" + std::string(200, 'x'), {}, error));
  EXPECT_NE(error.find("a UNIX socket path holds at most 107"), std::string::npos) << error;

  // A stale socket is replaced by a new server; a live one and a plain file are not.
  Device other;
  DeviceServer second(other, {});
  EXPECT_TRUE(second.listen(stale, error)) << error;
  DeviceServer third(other, {});
  EXPECT_FALSE(third.listen(m_path, error));
  EXPECT_EQ(error, "a device server already listens at '" + m_path + "'");
  const std::string plain = m_dir + "/plain";
  std::ofstream(plain) << "x";
  EXPECT_FALSE(third.listen(plain, error));
  EXPECT_EQ(error, "'" + plain + "' exists and is not a socket; choose another --socket path");
}

TEST_F(LinkTest, TheServerRemovesItsSocket) {
  EXPECT_TRUE(std::filesystem::exists(m_path));
  m_server.reset();
  EXPECT_FALSE(std::filesystem::exists(m_path));
}

}  // namespace

namespace {

// The clock of the deadlines, driven by a source the test sets.
TEST(ServerClockTest, PausedTimeCountsForNothing) {
  double t = 100.0;
  link::ServerClock clock([&] { return t; });
  EXPECT_EQ(clock.now(), 0.0);
  t = 102.5;
  EXPECT_EQ(clock.now(), 2.5);
  clock.pause();
  EXPECT_TRUE(clock.paused());
  t = 110.0;
  EXPECT_EQ(clock.now(), 2.5);
  clock.pause();  // a second pause does not move the start of the span
  t = 120.0;
  EXPECT_EQ(clock.now(), 2.5);
  clock.resume();
  EXPECT_FALSE(clock.paused());
  EXPECT_EQ(clock.now(), 2.5);
  t = 121.0;
  EXPECT_EQ(clock.now(), 3.5);
  clock.resume();  // a resume while running changes nothing
  t = 122.0;
  EXPECT_EQ(clock.now(), 4.5);
}

// Short deadlines, so that a test waits little; they assert what happens in which order.
class LinkDeadlineTest : public LinkTest {
 protected:
  void tune(link::ServerOptions& o) override {
    o.helloTimeout = 0.2;
    o.idleTimeout = 0.2;
    o.replyTimeout = 0.2;
    o.maxConnecting = 3;
  }
};

TEST_F(LinkDeadlineTest, AConnectionThatSaysNoHelloIsDroppedAndTheNextServed) {
  startServing();
  const int silent = rawConnect(m_path);
  ASSERT_GE(silent, 0);
  // It is told why, then closed; nobody had to wait for it.
  EXPECT_EQ(drain(silent), std::vector<MessageType>{MessageType::Error});
  ::close(silent);
  ASSERT_TRUE(logged("client 1: said no HELLO within 0.2 s"));
  std::unique_ptr<LinkSink> next = connect();
  ASSERT_TRUE(next);
  EXPECT_EQ(readLine(*next, 0, 0, 1)[0], Word(0));
}

TEST_F(LinkDeadlineTest, PastTheCapConnectionsAreRefusedAndTheHolderServed) {
  // Deadlines long enough that only the cap acts here.
  stopServing();
  m_server.reset();
  link::ServerOptions o;
  o.maxConnecting = 3;
  o.log = [this](const std::string& line) {
    std::lock_guard lock(m_mutex);
    m_log.push_back(line);
  };
  m_server = std::make_unique<DeviceServer>(m_device, o);
  std::string error;
  ASSERT_TRUE(m_server->listen(m_path, error)) << error;
  startServing();
  std::unique_ptr<LinkSink> holder = connect();
  ASSERT_TRUE(holder);
  std::vector<int> silent;
  for (int i = 0; i < 3; ++i) silent.push_back(rawConnect(m_path));
  ASSERT_TRUE(logged("client 4: connected"));
  for (int i = 0; i < 3; ++i) {
    const int late = rawConnect(m_path);
    ASSERT_GE(late, 0);
    EXPECT_EQ(drain(late), std::vector<MessageType>{MessageType::Busy});  // at once, then closed
    ::close(late);
  }
  ASSERT_TRUE(
      logged("client 7: refused at once: the server has 3 connections that have not said HELLO"));
  // A host is told why.
  LinkOptions wait;
  EXPECT_FALSE(LinkSink::connect(m_address, wait, error));
  EXPECT_EQ(error, "device busy: the server at '" + m_path +
                       "' has 3 connections that have not said HELLO");
  // The holder was served all along.
  holder->write(lineWords(3, 20));
  const std::vector<Word> got = readLine(*holder, 0, 3, 20);
  for (unsigned i = 0; i < 20; ++i) EXPECT_EQ(got[i], Word((7 * i + 1) & 0377u));
  ASSERT_TRUE(holder->finish(error)) << error;
  for (int fd : silent) ::close(fd);
}

TEST_F(LinkTest, AtTheDescriptorLimitConnectionsAreRefusedAndTheHolderServed) {
  startServing();
  std::unique_ptr<LinkSink> holder = connect();
  ASSERT_TRUE(holder);
  // Sockets made now and connected once no descriptor is left.
  std::vector<int> later;
  for (int i = 0; i < 4; ++i) later.push_back(::socket(AF_UNIX, SOCK_STREAM, 0));
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_NOFILE, &saved), 0);
  std::vector<int> filler;  // every free descriptor below the limit, taken
  int highest = 0;
  if (DIR* d = ::opendir("/proc/self/fd")) {
    while (const dirent* e = ::readdir(d)) highest = std::max(highest, std::atoi(e->d_name));
    ::closedir(d);
  }
  rlimit low = saved;
  low.rlim_cur = rlim_t(highest + 1);
  ASSERT_EQ(::setrlimit(RLIMIT_NOFILE, &low), 0);
  for (int fd; (fd = ::dup(later[0])) >= 0;) filler.push_back(fd);
  std::vector<std::vector<MessageType>> replies;
  for (int fd : later) {
    sockaddr_un sa{};
    sa.sun_family = AF_UNIX;
    std::snprintf(sa.sun_path, sizeof sa.sun_path, "%s", m_path.c_str());
    replies.push_back(::connect(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa) == 0
                          ? drain(fd)
                          : std::vector<MessageType>{});
  }
  // The holder is served while the server has no descriptor to spare.
  holder->write(lineWords(4, 20));
  const std::vector<Word> got = readLine(*holder, 0, 4, 20);
  for (int fd : filler) ::close(fd);
  ASSERT_EQ(::setrlimit(RLIMIT_NOFILE, &saved), 0);
  for (int fd : later) ::close(fd);
  for (const auto& r : replies) EXPECT_EQ(r, std::vector<MessageType>{MessageType::Busy});
  for (unsigned i = 0; i < 20; ++i) EXPECT_EQ(got[i], Word((7 * i + 1) & 0377u));
  EXPECT_TRUE(
      logged("refused at once: the server has no file descriptor left for another connection"))
      << logText();
  std::string error;
  ASSERT_TRUE(holder->finish(error)) << error;
}

TEST_F(LinkDeadlineTest, AnIdleHolderLosesTheDeviceToTheNextClient) {
  startServing();
  // HELLO and the words in one send, so that they are there when it is served, however slowly
  // this test runs; then it goes idle.
  const int a = rawConnect(m_path);
  ASSERT_GE(a, 0);
  std::vector<std::uint8_t> bytes = hello();
  const auto words = message(MessageType::Words, wordBytes(lineWords(6, 10)));
  bytes.insert(bytes.end(), words.begin(), words.end());
  sendBytes(a, bytes);
  std::unique_ptr<LinkSink> b;
  std::thread other([&] { b = connect(); });
  other.join();  // served once the idle holder is dropped
  ASSERT_TRUE(b);
  // READY reaches the client before the server logs the line, so wait for the line itself.
  ASSERT_TRUE(logged("client 2: served")) << logText();
  const int dropped =
      logIndex("client 1: sent nothing for 0.2 s; the device goes to the next client; 17 words");
  const int served = logIndex("client 2: served");
  ASSERT_GE(dropped, 0) << logText();
  EXPECT_LT(dropped, served) << logText();
  // The second sees what the first sent before it went idle.
  const std::vector<Word> got = readLine(*b, 0, 6, 10);
  for (unsigned i = 0; i < 10; ++i) EXPECT_EQ(got[i], Word((7 * i + 1) & 0377u));
  // The first was told why.
  EXPECT_EQ(drain(a), (std::vector<MessageType>{MessageType::Ready, MessageType::Error}));
  ::close(a);
}

TEST_F(LinkDeadlineTest, WhileTheClockIsPausedNoDeadlinePasses) {
  m_server->clock().pause();
  startServing();
  std::unique_ptr<LinkSink> a = connect();
  ASSERT_TRUE(a);
  const int silent = rawConnect(m_path);
  ASSERT_GE(silent, 0);
  ASSERT_TRUE(logged("client 2: connected"));
  // Many times the deadlines go by; paused, they count for nothing.
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  EXPECT_EQ(logIndex("said no HELLO"), -1) << logText();
  EXPECT_EQ(logIndex("sent nothing"), -1) << logText();
  EXPECT_EQ(readLine(*a, 0, 0, 1)[0], Word(0));  // still served
  m_server->clock().resume();
  EXPECT_TRUE(logged("client 2: said no HELLO within 0.2 s"));
  EXPECT_TRUE(logged("client 1: sent nothing for 0.2 s"));
  ::close(silent);
}

TEST_F(LinkDeadlineTest, AClientThatTakesItsRepliesSlowlyIsDroppedByTheWholeReplysDeadline) {
  startServing();
  // HELLO and eight READs of 65,536 words (a megabyte of replies, more than the socket holds),
  // in one send, so that no idle deadline can come first however slowly this test runs.
  std::vector<std::uint8_t> reads = hello();
  for (int i = 0; i < 8; ++i) {
    const auto r = message(MessageType::Read, {0, 0, 1, 0});
    reads.insert(reads.end(), r.begin(), r.end());
  }
  const int slow = rawConnect(m_path);
  ASSERT_GE(slow, 0);
  sendBytes(slow, reads);
  ASSERT_TRUE(logged("client 1: served"));
  std::unique_ptr<LinkSink> next;
  std::thread other([&] { next = connect(); });  // waits while the server tries to reply
  // It reads on, a kilobyte at a time: each send() of the server moves, no reply ends in time.
  std::vector<std::uint8_t> buffer(1024);
  for (;;) {
    const ssize_t n = ::recv(slow, buffer.data(), buffer.size(), 0);
    if (n <= 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::close(slow);
  other.join();
  ASSERT_TRUE(next);
  ASSERT_TRUE(logged("client 2: served")) << logText();
  const int dropped =
      logIndex("client 1: did not take its 65536 readback words (not taken within 0.2 s)");
  ASSERT_GE(dropped, 0) << logText();
  EXPECT_LT(dropped, logIndex("client 2: served")) << logText();
}

TEST_F(LinkTest, WhenStoppedEveryWordAlreadySentIsExecuted) {
  startServing();
  // The served client, a waiting one, and one whose HELLO and words the server has not read yet:
  // each has sent all its words (send() returned) before the stop.
  MessageType answer = MessageType::Error;
  const int a = helloClient(m_path, answer);
  ASSERT_EQ(answer, MessageType::Ready);
  const int b = helloClient(m_path, answer);
  ASSERT_EQ(answer, MessageType::Waiting);
  std::vector<std::uint8_t> words;
  for (int i = 0; i < 50; ++i) {
    const auto m = message(MessageType::Words, wordBytes(lineWords(unsigned(i), 93)));
    words.insert(words.end(), m.begin(), m.end());
  }
  sendBytes(a, words);
  sendBytes(b, words);
  const int c = rawConnect(m_path);
  sendBytes(c, hello());
  sendBytes(c, words);
  stopServing();  // as gmr27 serve does on SIGTERM: the loop ends, then the server drains
  m_server->drain();
  EXPECT_EQ(m_device.counters().words, 3u * 50u * 100u) << logText();
  const int aDone =
      logIndex("client 1: the server stops; everything it sent was executed; 5000 words");
  const int bDone =
      logIndex("client 2: the server stops; everything it sent was executed; 5000 words");
  const int cDone =
      logIndex("client 3: the server stops; everything it sent was executed; 5000 words");
  ASSERT_GE(aDone, 0) << logText();
  EXPECT_LT(aDone, bDone) << logText();
  EXPECT_LT(bDone, cDone) << logText();
  for (int fd : {a, b, c}) ::close(fd);
}

TEST_F(LinkTest, TheSocketIsTheOwnersAloneWhateverTheUmask) {
  const mode_t saved = ::umask(0);
  Device other;
  DeviceServer open(other, {});
  std::string error;
  const std::string path = m_dir + "/open.sock";
  const bool listening = open.listen(path, error);
  ::umask(saved);
  ASSERT_TRUE(listening) << error;
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  EXPECT_EQ(st.st_uid, ::geteuid());
  // Shared with a group, as asked.
  link::ServerOptions shared;
  shared.socketMode = 0660;
  shared.socketGroup = ::getegid();
  DeviceServer group(other, shared);
  const std::string groupPath = m_dir + "/group.sock";
  ASSERT_TRUE(group.listen(groupPath, error)) << error;
  ASSERT_EQ(::stat(groupPath.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0660u);
  EXPECT_EQ(st.st_gid, ::getegid());
}

TEST_F(LinkTest, ASocketOfAnotherUsersIsNotReplaced) {
  if (::geteuid() != 0) GTEST_SKIP() << "only root can make a socket of another user's";
  const std::string stale = m_dir + "/theirs.sock";
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un sa{};
  sa.sun_family = AF_UNIX;
  std::snprintf(sa.sun_path, sizeof sa.sun_path, "%s", stale.c_str());
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa), 0);
  ::close(fd);
  ASSERT_EQ(::chown(stale.c_str(), 65534, 65534), 0);
  Device other;
  DeviceServer server(other, {});
  std::string error;
  EXPECT_FALSE(server.listen(stale, error));
  EXPECT_EQ(error, "'" + stale +
                       "' is a socket of another user's (uid 65534; this server runs as uid 0); "
                       "choose another --socket path");
  EXPECT_TRUE(std::filesystem::exists(stale));
}

}  // namespace
