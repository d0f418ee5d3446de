#pragma once
// An X display for the window tests: the test's own Xvfb, on a display number Xvfb picks itself
// (-displayfd), with a 24-bit screen. CI has no display; the tests start this one and skip only
// when Xvfb is not installed at all.
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <string>

#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace grinnell_test {

class XvfbDisplay {
 public:
  // Where Xvfb is, or "" when it is not installed.
  static std::string find() {
    for (const char* dir : {"/usr/bin", "/usr/local/bin", "/bin"}) {
      const std::string path = std::string(dir) + "/Xvfb";
      if (::access(path.c_str(), X_OK) == 0) return path;
    }
    return "";
  }

  // Starts Xvfb and points DISPLAY at it. False with `error` when it does not come up.
  bool start(const std::string& xvfb, std::string& error) {
    int fds[2];
    if (::pipe(fds) != 0) {
      error = "pipe failed";
      return false;
    }
    m_pid = ::fork();
    if (m_pid == 0) {
      // Xvfb ends with the test process, however that ends.
      ::prctl(PR_SET_PDEATHSIG, SIGTERM);
      ::close(fds[0]);
      const std::string fd = std::to_string(fds[1]);
      ::execl(xvfb.c_str(), "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1280x1100x24",
              "-nolisten", "tcp", "-noreset", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(fds[1]);
    if (m_pid < 0) {
      ::close(fds[0]);
      error = "fork failed";
      return false;
    }
    // Xvfb writes its display number and a newline once it accepts connections.
    std::string number;
    pollfd p{fds[0], POLLIN, 0};
    while (number.find('\n') == std::string::npos && ::poll(&p, 1, 20000) > 0) {
      char buf[16];
      const ssize_t n = ::read(fds[0], buf, sizeof buf);
      if (n <= 0) break;
      number.append(buf, std::size_t(n));
    }
    ::close(fds[0]);
    if (number.find('\n') == std::string::npos) {
      error = "Xvfb (" + xvfb + ") did not report a display within 20 s";
      stop();
      return false;
    }
    number.resize(number.find('\n'));
    m_display = ":" + number;
    ::setenv("DISPLAY", m_display.c_str(), 1);
    return true;
  }

  void stop() {
    if (m_pid > 0) {
      ::kill(m_pid, SIGTERM);
      int status = 0;
      while (::waitpid(m_pid, &status, 0) < 0 && errno == EINTR) {}
      m_pid = -1;
    }
  }

  ~XvfbDisplay() { stop(); }
  const std::string& display() const { return m_display; }

 private:
  pid_t m_pid = -1;
  std::string m_display;
};

}  // namespace grinnell_test
