#include "posix_io.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include "fileio/temporary_name.h"

namespace fileio::detail {

std::string errnoText(int err) { return std::strerror(err); }

std::string cannotWrite(const std::string& path, const std::string& why) {
  return "cannot write '" + path + "': " + why;
}

namespace {

// Calls `once` (one write(2) or pwrite(2) of the bytes left, `done` written so far) until every
// byte is written, again after EINTR and short counts.
template <typename Once>
bool retry(const void* data, std::size_t size, int& err, Once once) {
  const char* p = static_cast<const char*>(data);
  std::uint64_t done = 0;
  while (size > 0) {
    const ssize_t n = once(p, size, done);
    if (n < 0) {
      if (errno == EINTR) continue;
      err = errno;
      return false;
    }
    p += n;
    size -= std::size_t(n);
    done += std::uint64_t(n);
  }
  return true;
}

}  // namespace

bool writeAll(int fd, const void* data, std::size_t size, int& err) {
  return retry(data, size, err,
               [fd](const char* p, std::size_t n, std::uint64_t) { return ::write(fd, p, n); });
}

bool pwriteAll(int fd, const void* data, std::size_t size, std::uint64_t offset, int& err) {
  return retry(data, size, err, [fd, offset](const char* p, std::size_t n, std::uint64_t done) {
    return ::pwrite(fd, p, n, off_t(offset + done));
  });
}

bool copyAll(int from, int to, std::uint64_t size, bool positional, int& err) {
  std::vector<char> chunk(std::size_t(1) << 16);
  std::uint64_t done = 0;
  while (done < size) {
    const std::size_t want = std::size_t(std::min<std::uint64_t>(chunk.size(), size - done));
    const ssize_t n = ::pread(from, chunk.data(), want, off_t(done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      err = n < 0 ? errno : EIO;  // the staged content ended early: it cannot be trusted
      return false;
    }
    const bool ok = positional ? pwriteAll(to, chunk.data(), std::size_t(n), done, err)
                               : writeAll(to, chunk.data(), std::size_t(n), err);
    if (!ok) return false;
    done += std::uint64_t(n);
  }
  return true;
}

int createTemporary(const std::string& target, mode_t mode, std::string& name, int& err) {
  err = EEXIST;
  for (int attempt = 0; attempt < MAX_ATTEMPTS && err == EEXIST; ++attempt) {
    name = temporaryName(target, nextToken());
    const int fd = ::open(name.c_str(), O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, mode);
    if (fd >= 0) return fd;
    err = errno;
  }
  return -1;
}

bool linkTemporary(const std::string& existing, std::string& name, int& err) {
  err = EEXIST;
  for (int attempt = 0; attempt < MAX_ATTEMPTS && err == EEXIST; ++attempt) {
    name = temporaryName(existing, nextToken());
    if (::link(existing.c_str(), name.c_str()) == 0) return true;
    err = errno;
  }
  return false;
}

std::string folderOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string nameOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

void syncFolder(const std::string& path) {
  const int fd = ::open(folderOf(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);  // some file systems cannot sync a folder; the rename itself has succeeded
  ::close(fd);
}

std::string stagingFolder() {
  const char* tmp = std::getenv("TMPDIR");
  return tmp && *tmp ? std::string(tmp) : std::string("/tmp");
}

}  // namespace fileio::detail
