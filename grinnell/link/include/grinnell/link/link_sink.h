#pragma once
// The host's side of the link: a WordSink whose words, box marks and readback requests travel to
// a device server (`gmr27 serve --socket PATH`) over a UNIX stream socket.
//
// Words are sent in WORDS messages as they accumulate (at most 16,384 words wait here), and at
// every mark, read and flush, so the server shows the picture as it grows. A read after an RPD
// sends what is waiting, asks for the words and blocks until the device's answer arrives.
//
// Errors are clear and say where: a missing socket, a refused connection, a busy device, a
// server that went away (with the number of words that were sent). After an error the sink
// drops further words, returns zeros for reads, and ok() is false; finish() reports the error.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <grinnell/protocol/word_sink.h>

namespace grinnell::link {

// "unix:PATH" names a device server's socket.
bool isLinkAddress(std::string_view address);
// The PATH of "unix:PATH", or nothing with `error` set.
bool parseLinkAddress(std::string_view address, std::string& path, std::string& error);

struct LinkOptions {
  // Wait while another client is served (true), or fail at once with "device busy" (false).
  bool wait = true;
  // Called when the server says this client is queued behind another (its WAITING text).
  std::function<void(const std::string&)> onWaiting;
};

class LinkSink : public protocol::WordSink {
 public:
  // Connects, says HELLO and waits for READY (or BUSY). Nothing, with `error` set, on failure.
  static std::unique_ptr<LinkSink> connect(std::string_view address, const LinkOptions& options,
                                           std::string& error);
  ~LinkSink() override;  // sends what is waiting and closes

  using protocol::WordSink::write;
  void write(std::span<const protocol::Word> words) override;
  void mark(const protocol::BoxMark& box) override;
  std::size_t read(std::span<protocol::Word> out) override;

  // Sends the words waiting here. False after an error.
  bool flush();
  // Sends what is waiting and closes the connection; false with the first error of the session.
  bool finish(std::string& error);

  bool ok() const { return m_error.empty(); }
  const std::string& error() const { return m_error; }
  // The configuration spec of the server's device, as READY gave it ("default", "maryland", ...).
  const std::string& deviceConfig() const { return m_config; }
  const std::string& path() const { return m_path; }

 private:
  LinkSink(int fd, std::string path, std::string config);
  bool sendMessage(std::uint8_t type, const std::uint8_t* payload, std::size_t length);
  void fail(const std::string& what);
  void failFromServer(const std::string& what);

  int m_fd = -1;
  std::string m_path;
  std::string m_config;
  std::string m_error;
  std::vector<protocol::Word> m_pending;
  std::vector<std::uint8_t> m_buffer;
  std::uint64_t m_sent = 0;
};

}  // namespace grinnell::link
