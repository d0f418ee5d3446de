#pragma once
// The device server: one GMR-27 behind a UNIX stream socket, serving host programs one at a
// time while its refresh memory and registers persist from one to the next, as the 1984 frame
// buffer held its picture while programs came and went (docs/live.md).
//
// Models: a device shared by programs that take turns on its link (UMD gr.4: the state is
// global, every program re-establishes what it needs).
// Sources: docs/reference/gmr27-sources.md, "Host interface" (the DR11-B link: words written by
// DMA) and "Readback" (after RPD).
// Not emulated: the link's timing and its quirks (the Utah note of a "2nd word" eaten).
// FIDELITY: the 1984 link had one owner and needed no guard; the deadlines, the cap on
// connections, the drain on a stop and the socket's permissions are this re-creation's, for a
// device that many programs share (docs/conformance.md, "Grinnell GMR-27": the host link).
//
// Behaviour:
// - Each connection says HELLO. With no client being served it gets READY and is served; else
//   it waits in a queue (WAITING, then READY when its turn comes) or, if it asked not to wait or
//   the queue is full, gets BUSY and is closed.
// - The served client's words are executed as they arrive, word by word, also inside a WORDS
//   message that has not arrived whole; a READ is answered with the device's readback words.
// - A client that closes, dies or sends anything malformed (a bad header, a message type or a
//   length it may not send, a connection closed inside a message) is logged and dropped; every
//   word it sent before stays executed. The next client in the queue is served.
// - Nobody holds it: a connection that has not said HELLO within helloTimeout, or a served
//   client that sends nothing for idleTimeout, is dropped; a client that has not taken one whole
//   reply within replyTimeout is dropped. Connections past maxConnecting that have not said
//   HELLO, and connections past the descriptor limit, are told BUSY at once and closed: the
//   served client goes on being served. The deadlines run on a ServerClock, which a window may
//   pause: paused time counts toward none of them.
// - The server itself never stops for a client: only stop() (or a signal handler calling it).
//   Then drain() executes every byte already in a client's socket, the served client's
//   first, then the queue's in their turn, then connections not yet greeted.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <sys/types.h>

#include <grinnell/device/device.h>
#include <grinnell/link/link_format.h>
#include <grinnell/link/server_clock.h>
#include <grinnell/protocol/word_sink.h>

namespace grinnell::link {

struct ServerOptions {
  // Clients that arrive while one is served wait in a queue (true), or are told the device is
  // busy at once (false).
  bool queue = true;
  std::size_t maxWaiting = 16;  // longer queues are answered BUSY
  // Deadlines, in seconds of the clock below (docs/live.md lists the defaults of gmr27 serve).
  double helloTimeout = 5.0;   // from connecting to a whole HELLO
  double idleTimeout = 60.0;   // the served client sends nothing for this long: the next is served
  double replyTimeout = 10.0;  // to take one whole reply (READY, WAITING, READBACK, ...)
  std::size_t maxConnecting = 64;  // connections that have not said HELLO; more are told BUSY
  // The socket file's permission bits (set before the server listens, whatever the umask) and
  // its group (-1: the server's own).
  mode_t socketMode = 0600;
  gid_t socketGroup = gid_t(-1);
  // The clock of the deadlines; none: the server makes its own (clock() gives it).
  std::shared_ptr<ServerClock> clock;
  // Every event worth a line ("client 2: connected", "client 2: malformed message ..."), without
  // a trailing newline.
  std::function<void(const std::string&)> log;
  // Each box mark a client sends, when the words before it have been executed.
  std::function<void(const protocol::BoxMark&)> onMark;
};

class DeviceServer {
 public:
  DeviceServer(device::Device& device, ServerOptions options);
  ~DeviceServer();  // closes every connection and removes the socket it created
  DeviceServer(const DeviceServer&) = delete;
  DeviceServer& operator=(const DeviceServer&) = delete;

  // Creates the socket at `path` with the options' mode and group, and listens. A stale socket
  // of this user's (nobody listening) is replaced; a live one, a socket of another user's, or a
  // file that is not a socket, is an error.
  bool listen(const std::string& path, std::string& error);

  // Waits up to `timeoutMs` (-1: until something happens or stop() is called) and handles what
  // arrived: new connections, messages, departures. Executes at most one chunk (64 KiB) of the
  // served client's bytes, so a caller can show the picture between chunks.
  void poll(int timeoutMs);

  // Ends the serving loop at the next poll (drain() then). Async-signal-safe: a SIGINT/SIGTERM
  // handler may call it.
  void stop();
  bool stopped() const { return m_stop.load(); }

  // Executes everything clients have already sent, without waiting for more: the served
  // client's readable bytes, then each waiting client's in its turn, then the connections that
  // sent their HELLO but were not greeted yet (still in the listening socket's backlog too).
  // Each is dropped when its socket would block. The owner of the loop calls it once the loop
  // has ended (stopped, or the window closed), before it writes the picture.
  void drain();

  // The clock of the deadlines (a window pauses it while it holds the picture). While it is
  // paused no deadline passes, a reply's included: a loop that pauses it on its own thread
  // should not poll() until it resumes it, or a client that takes no reply holds that poll.
  ServerClock& clock() { return *m_clock; }

  // A client is being served (its words may still be in flight).
  bool serving() const;
  std::size_t waiting() const { return m_waiting.size(); }
  std::uint64_t clientsServed() const { return m_served; }
  const std::string& path() const { return m_path; }

 private:
  struct Client;

  void accept();
  void refuse(int fd, const std::string& why);
  void expire();
  int waitMs(int timeoutMs) const;
  bool reply(Client& c, MessageType type, const void* payload, std::size_t length);
  void handshake(Client& c);
  void admit(std::unique_ptr<Client> c);
  void promote();
  bool receive(Client& c);
  bool handle(Client& c, const std::uint8_t* data, std::size_t size);
  bool finishMessage(Client& c);
  void drop(Client& c, const std::string& why, bool tellClient);
  void log(const std::string& line) const;
  std::string describe(const Client& c) const;

  device::Device& m_device;
  ServerOptions m_options;
  std::string m_path;
  bool m_ownsPath = false;
  int m_listen = -1;
  int m_wakeRead = -1;
  int m_wakeWrite = -1;
  int m_reserve = -1;           // a spare descriptor, given up to refuse a connection at the limit
  bool m_listenPaused = false;  // at the limit with no spare: the listening socket is not polled
  std::shared_ptr<ServerClock> m_clock;
  std::atomic<bool> m_stop{false};
  std::vector<std::unique_ptr<Client>> m_greeting;  // connected, HELLO not yet received
  std::deque<std::unique_ptr<Client>> m_waiting;
  std::unique_ptr<Client> m_active;
  std::uint64_t m_nextId = 1;
  std::uint64_t m_served = 0;
  std::vector<std::uint8_t> m_chunk;
};

}  // namespace grinnell::link
