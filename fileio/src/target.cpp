#include "target.h"

#include <cerrno>
#include <cstddef>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include "posix_io.h"

namespace fileio::detail {

namespace {

constexpr int MAX_LINKS = 40;  // as the kernel's own limit on symlinks in one lookup

std::string notOwned(const struct stat& st) {
  return "the file belongs to another user (uid " + std::to_string(st.st_uid) +
         "; this program runs as uid " + std::to_string(::geteuid()) + ")";
}

// The end of a chain of symlinks that names no file yet: where the file is to be created.
bool danglingEnd(const std::string& path, std::string& end, std::string& why) {
  end = path;
  for (int hops = 0; hops < MAX_LINKS; ++hops) {
    struct stat st {};
    if (::lstat(end.c_str(), &st) != 0) {
      if (errno == ENOENT) return true;
      why = errnoText(errno);
      return false;
    }
    if (!S_ISLNK(st.st_mode)) {
      why = "the symlink's target appeared while it was being followed";
      return false;
    }
    std::vector<char> link(std::size_t(st.st_size > 0 ? st.st_size : 255) + 1);
    const ssize_t n = ::readlink(end.c_str(), link.data(), link.size());
    if (n < 0 || std::size_t(n) >= link.size()) {
      why = n < 0 ? errnoText(errno) : "the symlink changed while it was being read";
      return false;
    }
    const std::string next(link.data(), std::size_t(n));
    end = next.front() == '/' ? next : folderOf(end) + "/" + next;
  }
  why = errnoText(ELOOP);
  return false;
}

// A target written through its own descriptor (InPlace, WriteThrough): opened now, so that an
// unwritable one fails before any work, and checked again on the descriptor itself.
bool openTarget(const std::string& path, Method method, Target& target, std::string& why) {
  target.method = method;
  target.fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
  struct stat st {};
  if (target.fd < 0 || ::fstat(target.fd, &st) != 0) {
    why = errnoText(errno);
    return false;
  }
  if (method == Method::InPlace && st.st_uid != ::geteuid()) {
    why = notOwned(st);
    return false;
  }
  target.st = st;
  return true;
}

}  // namespace

bool inspectTarget(const std::string& path, Target& target, std::string& why) {
  struct stat link {};
  if (::lstat(path.c_str(), &link) != 0) {
    if (errno != ENOENT) {
      why = errnoText(errno);
      return false;
    }
    target.final = path;  // a new file
    return true;
  }
  struct stat st {};
  if (S_ISLNK(link.st_mode) && ::stat(path.c_str(), &st) != 0) {
    if (errno != ENOENT) {
      why = errnoText(errno);
      return false;
    }
    // A symlink to a file not made yet: the file is made where the link points; the link stays.
    return danglingEnd(path, target.final, why);
  }
  if (!S_ISLNK(link.st_mode)) st = link;
  if (S_ISDIR(st.st_mode)) {
    why = "it is a directory";
    return false;
  }
  if (!S_ISREG(st.st_mode)) return openTarget(path, Method::WriteThrough, target, why);
  if (S_ISLNK(link.st_mode) || st.st_nlink > 1)
    return openTarget(path, Method::InPlace, target, why);
  if (st.st_uid != ::geteuid()) {
    why = notOwned(st);
    return false;
  }
  // A rename would replace a file its owner made read-only; refuse as writing it would be refused.
  if (::faccessat(AT_FDCWD, path.c_str(), W_OK, AT_EACCESS) != 0) {
    why = errnoText(errno);
    return false;
  }
  target.final = path;
  target.existed = true;
  target.st = st;
  return true;
}

}  // namespace fileio::detail
