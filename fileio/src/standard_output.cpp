#include "fileio/standard_output.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <mutex>

#include <unistd.h>

namespace fileio {

namespace {

const char* g_prefix = "";

// At exit: what is still buffered goes out now, and the close reports what the writes could not.
void checkAtExit() {
  // std::cout writes through stdout's buffer and flushing it flushes stdout: errno then tells why.
  errno = 0;
  std::cout.flush();
  bool failed = std::cout.bad();
  int err = failed ? errno : 0;
  if (std::fflush(stdout) != 0) {
    failed = true;
    if (err == 0) err = errno;
  }
  failed = failed || std::ferror(stdout) != 0;
  // A write that failed while the program ran no longer says why; one more byte, to a standard
  // output that has already lost bytes, does.
  if (failed && err == 0 && ::write(STDOUT_FILENO, "\n", 1) < 0) err = errno;
  // A standard output the caller closed (prog >&-) is no failure when nothing was written to it.
  if (std::fclose(stdout) != 0 && !(errno == EBADF && !failed)) {
    failed = true;
    if (err == 0) err = errno;
  }
  if (!failed) return;
  std::fprintf(stderr, "%scannot write standard output: %s\n", g_prefix,
               err != 0 ? std::strerror(err) : "a write to it failed");
  std::fflush(stderr);
  ::_exit(1);
}

}  // namespace

void checkStandardOutputAtExit(const char* prefix) {
  static std::once_flag once;
  g_prefix = prefix;
  std::call_once(once, [] { std::atexit(checkAtExit); });
}

}  // namespace fileio
