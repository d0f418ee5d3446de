#include "fileio/output_file.h"

#include <algorithm>
#include <cerrno>

#include <fcntl.h>
#include <unistd.h>

#include "posix_io.h"
#include "target.h"

namespace fileio {

using namespace detail;

namespace {

// Appends smaller than this are gathered before they reach the file: some encoders write a byte
// at a time (OpenImageIO's PPM writer), and each byte its own system call would be slow.
constexpr std::size_t BUFFER_BYTES = std::size_t(1) << 16;

// True when a POSIX call returned 0; else false, with its errno in `err`.
bool succeeded(int result, int& err) {
  if (result == 0) return true;
  err = errno;
  return false;
}

}  // namespace

std::unique_ptr<OutputFile> OutputFile::create(const std::string& path, std::string& error) {
  if (path.empty()) {
    error = "cannot write a file with an empty name";
    return nullptr;
  }
  Target target;
  std::string why;
  if (!inspectTarget(path, target, why)) {
    if (target.fd >= 0) ::close(target.fd);
    error = cannotWrite(path, why);
    return nullptr;
  }
  std::unique_ptr<OutputFile> out(new OutputFile());
  out->m_path = path;
  out->m_method = target.method;
  out->m_target = target.fd;
  int err = 0;
  if (target.method == Method::Replace) {
    out->m_final = target.final;
    out->m_existed = target.existed;
    out->m_mode = target.st.st_mode & 07777;
    out->m_group = target.st.st_gid;
    // A new file gets 0666 less the umask, as any new file does; a replacement is never more
    // open while it is written than the file it replaces.
    const mode_t mode = target.existed ? (target.st.st_mode & 0777) : 0666;
    out->m_fd = createTemporary(target.final, mode, out->m_temporary, err);
    if (out->m_fd < 0) {
      out->m_temporary.clear();
      error = cannotWrite(path, errnoText(err));
      return nullptr;
    }
  } else {
    // Staged in an unlinked file: its content is whole before the target sees a byte of it.
    const std::string folder = stagingFolder();
    std::string staged;
    out->m_fd = createTemporary(folder + "/" + nameOf(path), 0600, staged, err);
    if (out->m_fd < 0) {
      error = cannotWrite(path, "cannot stage its content in '" + folder + "': " + errnoText(err));
      return nullptr;
    }
    ::unlink(staged.c_str());
  }
  out->m_buffer.reserve(BUFFER_BYTES);
  return out;
}

OutputFile::~OutputFile() {
  if (m_fd >= 0) ::close(m_fd);
  if (m_target >= 0) ::close(m_target);
  if (!m_temporary.empty()) ::unlink(m_temporary.c_str());
  if (!m_backup.empty()) ::unlink(m_backup.c_str());
}

bool OutputFile::setError(const std::string& why) {
  if (m_error.empty()) m_error = cannotWrite(m_path, why);
  return false;
}

bool OutputFile::setErrno(int err) { return setError(errnoText(err)); }

void OutputFile::fail(const std::string& why) { setError(why); }

bool OutputFile::flush() {
  if (!m_error.empty()) return false;
  if (m_buffer.empty()) return true;
  int err = 0;
  if (!pwriteAll(m_fd, m_buffer.data(), m_buffer.size(), m_flushed, err)) return setErrno(err);
  m_flushed += m_buffer.size();
  m_buffer.clear();
  return true;
}

bool OutputFile::write(const void* data, std::size_t size) {
  if (m_state != State::Open) return setError("written after its content was ended");
  if (!m_error.empty()) return false;
  if (m_buffer.size() + size > BUFFER_BYTES && !flush()) return false;
  if (size >= BUFFER_BYTES) {
    int err = 0;
    if (!pwriteAll(m_fd, data, size, m_size, err)) return setErrno(err);
    m_size += size;
    m_flushed = m_size;
    return true;
  }
  const char* p = static_cast<const char*>(data);
  m_buffer.insert(m_buffer.end(), p, p + size);
  m_size += size;
  return true;
}

bool OutputFile::writeAt(const void* data, std::size_t size, std::uint64_t offset) {
  if (offset == m_size) return write(data, size);
  if (m_state != State::Open) return setError("written after its content was ended");
  if (!flush()) return false;
  int err = 0;
  if (!pwriteAll(m_fd, data, size, offset, err)) return setErrno(err);
  m_size = std::max(m_size, offset + size);
  m_flushed = m_size;
  return true;
}

std::size_t OutputFile::readAt(void* data, std::size_t size, std::uint64_t offset) {
  if (m_fd < 0 || !flush()) return 0;
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n =
        ::pread(m_fd, static_cast<char*>(data) + done, size - done, off_t(offset + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += std::size_t(n);
  }
  return done;
}

bool OutputFile::completeTemporary() {
  int err = 0;
  if (m_existed) {
    if (!succeeded(::fchmod(m_fd, m_mode), err)) return setErrno(err);
    // The group too where this user may set it; the owner is this user (create() checked).
    if (!succeeded(::fchown(m_fd, static_cast<uid_t>(-1), m_group), err) && err != EPERM)
      return setErrno(err);
    err = 0;
  }
  const bool synced = succeeded(::fsync(m_fd), err);
  int closeErr = 0;
  const bool closed = succeeded(::close(m_fd), closeErr);
  m_fd = -1;
  if (!synced) return setErrno(err);
  return closed || setErrno(closeErr);
}

bool OutputFile::complete(std::string& error) {
  if (m_state == State::Open) {
    const bool ok = flush() && (m_method != Method::Replace || completeTemporary());
    m_state = ok ? State::Completed : State::Failed;
  }
  if (m_state == State::Failed) {
    error = m_error.empty() ? cannotWrite(m_path, "it could not be committed") : m_error;
    return false;
  }
  return true;
}

bool OutputFile::copyInto(std::string& error) {
  int err = 0;
  bool ok = true;
  if (m_method == Method::InPlace) {
    // The space first: on a full disk the file is left as it was rather than half rewritten. A
    // file system that cannot reserve space (EINVAL, EOPNOTSUPP) is written without.
    const int reserved = m_size > 0 ? ::posix_fallocate(m_target, 0, off_t(m_size)) : 0;
    if (reserved != 0 && reserved != EINVAL && reserved != EOPNOTSUPP) {
      err = reserved;
      ok = false;
    }
    ok = ok && copyAll(m_fd, m_target, m_size, true, err) &&
         succeeded(::ftruncate(m_target, off_t(m_size)), err) && succeeded(::fsync(m_target), err);
  } else {
    // A device or a FIFO has no storage to sync; every byte written to it is checked.
    ok = copyAll(m_fd, m_target, m_size, false, err);
  }
  int closeErr = 0;
  if (!succeeded(::close(m_target), closeErr) && ok) {
    ok = false;
    err = closeErr;
  }
  m_target = -1;
  if (!ok) {
    setErrno(err);
    error = m_error;
  }
  return ok;
}

bool OutputFile::publish(bool keepPrevious, std::string& error) {
  if (m_state != State::Completed) return complete(error) && publish(keepPrevious, error);
  if (!m_error.empty()) {  // written to or failed after its content was ended
    error = m_error;
    m_state = State::Failed;
    return false;
  }
  if (m_method != Method::Replace) {
    m_state = copyInto(error) ? State::Published : State::Failed;
    return m_state == State::Published;
  }
  int err = 0;
  if (keepPrevious && m_existed && !linkTemporary(m_final, m_backup, err)) {
    m_backup.clear();  // a folder without hard links: a failed group removes this output instead
  }
  if (::rename(m_temporary.c_str(), m_final.c_str()) != 0) {
    setErrno(errno);
    error = m_error;
    m_state = State::Failed;
    return false;
  }
  m_temporary.clear();
  m_state = State::Published;
  return true;
}

void OutputFile::revert() {
  if (m_state != State::Published || m_method != Method::Replace) return;
  if (!m_backup.empty() && ::rename(m_backup.c_str(), m_final.c_str()) == 0) {
    m_backup.clear();
  } else {
    ::unlink(m_final.c_str());
  }
  m_state = State::Failed;
}

void OutputFile::finishPublish() {
  if (m_state != State::Published) return;
  if (!m_backup.empty()) ::unlink(m_backup.c_str());
  m_backup.clear();
  if (m_method == Method::Replace) syncFolder(m_final);
  m_state = State::Committed;
}

bool OutputFile::commit(std::string& error) {
  if (m_state == State::Committed) return true;
  if (!publish(false, error)) return false;
  finishPublish();
  return true;
}

}  // namespace fileio
