#pragma once
// The one way a program reads a whole input file: a regular file or standard input, never more
// than a stated bound. A directory, a device, a FIFO or a socket named where a file is expected
// is bad input (never opened for reading, so a FIFO nobody writes cannot block the program), and
// so is a file larger than the bound; a file that cannot be opened or read is the environment.
#include <cstddef>
#include <istream>
#include <memory>
#include <streambuf>
#include <string>

namespace fileio {

enum class InputStatus { Ok, BadInput, Environment };

struct InputText {
  InputStatus status = InputStatus::Ok;
  std::string text;   // the whole input when Ok
  std::string error;  // "cannot read 'PATH': why" otherwise
};

// What a path names, for the messages: "a directory", "a FIFO", "a character device", "a block
// device", "a socket", or "a regular file".
std::string describeFileType(unsigned mode);

// Reads all of `path` ("-" is standard input, which may be a pipe). `maxBytes` bounds what is
// held; `what` names the bound in the message ("the most gmr27 holds of one input").
InputText readInputFile(const std::string& path, std::size_t maxBytes, const std::string& what);

// An input read as it arrives, for formats that need not be held whole.
class InputStream : public std::istream {
 public:
  InputStream(int fd, bool owned);
  ~InputStream() override;
  InputStream(const InputStream&) = delete;
  InputStream& operator=(const InputStream&) = delete;
  // The errno value of a failed read (the stream then ends early), or 0.
  int readError() const { return m_buf.err; }

 private:
  struct FdBuf : std::streambuf {
    int fd = -1;
    int err = 0;
    char buffer[65536];
    int_type underflow() override;
  };
  FdBuf m_buf;
  bool m_owned;
};

struct OpenedInput {
  InputStatus status = InputStatus::Ok;
  std::string error;                    // as readInputFile's
  std::unique_ptr<InputStream> stream;  // when Ok
};

// Opens `path` ("-" is standard input) with readInputFile's checks, for reading as a stream.
OpenedInput openInputFile(const std::string& path);

// "N bytes (M MiB)" for a limit in messages.
std::string describeBytes(std::size_t bytes);

}  // namespace fileio
