#include "fileio/input_file.h"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <streambuf>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fileio {

std::string describeFileType(unsigned mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISREG(mode)) return "a regular file";
  return "not a regular file";
}

std::string describeBytes(std::size_t bytes) {
  std::string text = std::to_string(bytes) + " bytes";
  if (bytes >= 1024u * 1024u && bytes % (1024u * 1024u) == 0) {
    text += " (" + std::to_string(bytes / (1024u * 1024u)) + " MiB)";
  }
  return text;
}

namespace {

std::string cannotRead(const std::string& path, const std::string& why) {
  return "cannot read '" + path + "': " + why;
}

// Reads `fd` to its end, or to one byte past `maxBytes`.
InputText readBounded(int fd, const std::string& name, std::size_t maxBytes,
                      const std::string& what) {
  InputText result;
  char chunk[65536];
  for (;;) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0) {
      if (errno == EINTR) continue;
      result.status = InputStatus::Environment;
      result.error = cannotRead(name, std::strerror(errno));
      result.text.clear();
      return result;
    }
    if (n == 0) break;
    if (result.text.size() + std::size_t(n) > maxBytes) {
      result.status = InputStatus::BadInput;
      result.error = cannotRead(name, "it is larger than " + describeBytes(maxBytes) + ", " + what);
      result.text.clear();
      return result;
    }
    result.text.append(chunk, std::size_t(n));
  }
  return result;
}

}  // namespace

namespace {

// Opens a regular file without waiting on a FIFO; -1 with `result` set otherwise.
int openRegular(const std::string& path, std::size_t maxBytes, const std::string& what,
                InputText& result) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; the type is checked before any read.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    const int err = errno;
    result.status = InputStatus::Environment;
    result.error = cannotRead(path, err == ENOENT ? "no such file" : std::strerror(err));
    return -1;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    result.status = InputStatus::Environment;
    result.error = cannotRead(path, std::strerror(errno));
  } else if (!S_ISREG(st.st_mode)) {
    result.status = InputStatus::BadInput;
    result.error =
        cannotRead(path, "it is " + describeFileType(unsigned(st.st_mode)) + ", not a file");
  } else if (std::uintmax_t(st.st_size) > maxBytes) {
    result.status = InputStatus::BadInput;
    result.error = cannotRead(path, "it is larger than " + describeBytes(maxBytes) + ", " + what);
  } else {
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
    return fd;
  }
  ::close(fd);
  return -1;
}

}  // namespace

InputText readInputFile(const std::string& path, std::size_t maxBytes, const std::string& what) {
  if (path == "-") return readBounded(STDIN_FILENO, "<stdin>", maxBytes, what);
  InputText result;
  const int fd = openRegular(path, maxBytes, what, result);
  if (fd < 0) return result;
  result = readBounded(fd, path, maxBytes, what);
  ::close(fd);
  return result;
}

InputStream::InputStream(int fd, bool owned) : std::istream(nullptr), m_owned(owned) {
  m_buf.fd = fd;
  rdbuf(&m_buf);
}

InputStream::~InputStream() {
  if (m_owned) ::close(m_buf.fd);
}

InputStream::FdBuf::int_type InputStream::FdBuf::underflow() {
  if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) err = errno;
    if (n <= 0) return traits_type::eof();
    setg(buffer, buffer, buffer + n);
    return traits_type::to_int_type(*gptr());
  }
}

OpenedInput openInputFile(const std::string& path) {
  OpenedInput opened;
  if (path == "-") {
    opened.stream = std::make_unique<InputStream>(STDIN_FILENO, false);
    return opened;
  }
  InputText result;
  const int fd = openRegular(path, SIZE_MAX, "", result);
  if (fd < 0) {
    opened.status = result.status;
    opened.error = result.error;
    return opened;
  }
  opened.stream = std::make_unique<InputStream>(fd, true);
  return opened;
}

}  // namespace fileio
