// fileio_check: what the file-writing tests need beside the programs: limits and targets set up
// the way a careless or hostile user would, and checks on what the programs left.
//
//   fileio_check fsize BYTES PROGRAM ARGS...     run PROGRAM with RLIMIT_FSIZE = BYTES, SIGXFSZ
//                                                ignored (as bash's "trap '' XFSZ; ulimit -f")
//   fileio_check stdout FILE PROGRAM ARGS...     run PROGRAM with standard output on FILE
//   fileio_check plant LINK TARGET PROGRAM ARGS... symlink LINK -> TARGET, then become PROGRAM;
//                                                "{pid}" in LINK is the program's process id
//   fileio_check device PATH MAJOR MINOR         make a character device (PATH must not exist)
//   fileio_check fifo PATH COPY PROGRAM ARGS...  make the FIFO PATH, copy what is written to it
//                                                into COPY while PROGRAM runs; exit as PROGRAM
//   fileio_check tmpfs BYTES FREE PROGRAM ARGS... run PROGRAM with a BYTES-byte tmpfs at ./tmpfs
//                                                filled to leave FREE bytes, in a mount namespace
//                                                of its own; print "exit N" and the files left
//                                                (copied to ./tmpfs-after/, the filler excepted)
//   fileio_check give-away PATH                  chown PATH to the user nobody (65534)
//   fileio_check kind PATH KIND                  PATH is a regular, symlink, char, fifo or absent
//   fileio_check links PATH N                    PATH has N hard links
//   fileio_check owner PATH UID                  PATH belongs to UID
//   fileio_check leftovers DIR                   no temporary of the writer is left in DIR
//
// Exit codes: 0 the check holds (or the program's own code); 1 it does not; 2 usage or a set-up
// that failed; 77 with "skipped: why" when this machine cannot set the test up (no root, no
// mknod, no mount), which the test reports as skipped.
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sched.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fileio/temporary_name.h>

namespace {

namespace fs = std::filesystem;

constexpr int SKIP = 77;

int skip(const std::string& why) {
  std::cout << "skipped: " << why << "\n";
  return SKIP;
}

int usage(const std::string& why) {
  std::cerr << "fileio_check: " << why << "\n";
  return 2;
}

[[noreturn]] void become(char** argv) {
  ::execv(argv[0], argv);
  std::cerr << "fileio_check: cannot run '" << argv[0] << "': " << std::strerror(errno) << "\n";
  std::_Exit(2);
}

int waitFor(pid_t child) {
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {}
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int run(char** argv) {
  const pid_t child = ::fork();
  if (child == 0) become(argv);
  return waitFor(child);
}

int fsize(const std::string& bytes, char** argv) {
  std::signal(SIGXFSZ, SIG_IGN);
  const rlimit limit{rlim_t(std::stoull(bytes)), rlim_t(std::stoull(bytes))};
  if (::setrlimit(RLIMIT_FSIZE, &limit) != 0)
    return usage(std::string("setrlimit: ") + std::strerror(errno));
  become(argv);
}

int standardOutput(const std::string& path, char** argv) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
  if (fd < 0 || ::dup2(fd, 1) < 0)
    return usage("cannot open '" + path + "': " + std::strerror(errno));
  become(argv);
}

int plant(std::string link, const std::string& target, char** argv) {
  const std::size_t at = link.find("{pid}");
  if (at != std::string::npos) link.replace(at, 5, std::to_string(::getpid()));
  if (::symlink(target.c_str(), link.c_str()) != 0)
    return usage("cannot plant '" + link + "': " + std::strerror(errno));
  become(argv);
}

int device(const std::string& path, int major, int minor) {
  if (::mknod(path.c_str(), S_IFCHR | 0666, makedev(major, minor)) != 0) {
    return skip("cannot make a character device here (mknod: " + std::string(std::strerror(errno)) +
                ")");
  }
  // A file system mounted nodev refuses to open it.
  const int fd = ::open(path.c_str(), O_WRONLY);
  if (fd < 0) {
    const std::string why = std::strerror(errno);
    ::unlink(path.c_str());
    return skip("this file system does not open devices (" + why + ")");
  }
  ::close(fd);
  return 0;
}

int fifo(const std::string& path, const std::string& copy, char** argv) {
  if (::mkfifo(path.c_str(), 0666) != 0)
    return skip("cannot make a FIFO here (" + std::string(std::strerror(errno)) + ")");
  // The reading end first (it does not wait for a writer), then a writing end of this process's
  // own, held until the program has exited: so the reader sees the end of the data only after
  // the program is done, however it opened and closed the FIFO.
  const int in = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  const int hold = in >= 0 ? ::open(path.c_str(), O_WRONLY | O_CLOEXEC) : -1;
  if (hold < 0 || ::fcntl(in, F_SETFL, 0) != 0)
    return usage("cannot open the FIFO: " + std::string(std::strerror(errno)));
  std::thread reader([&] {
    std::ofstream out(copy, std::ios::binary);
    char chunk[65536];
    ssize_t got = 0;
    while ((got = ::read(in, chunk, sizeof chunk)) > 0) out.write(chunk, got);
  });
  const int code = run(argv);
  ::close(hold);
  reader.join();
  ::close(in);
  return code;
}

// Fills `dir` with a file "filler" until at most `free` bytes are left.
void fill(const std::string& dir, unsigned long long free) {
  const int fd = ::open((dir + "/filler").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char> block(4096, 'x');
  for (;;) {
    struct ::statvfs st {};
    if (::fstatvfs(fd, &st) != 0 || st.f_bavail * st.f_frsize <= free) break;
    if (::write(fd, block.data(), block.size()) <= 0) break;
  }
  ::close(fd);
}

int tmpfs(const std::string& bytes, const std::string& free, char** argv) {
  if (::unshare(CLONE_NEWNS) != 0)
    return skip("cannot make a mount namespace (" + std::string(std::strerror(errno)) + ")");
  if (::mount("none", "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) {
    return skip("cannot make the mounts private (" + std::string(std::strerror(errno)) + ")");
  }
  fs::create_directories("tmpfs");
  if (::mount("tmpfs", "tmpfs", "tmpfs", MS_NOSUID, ("size=" + bytes).c_str()) != 0) {
    return skip("cannot mount a tmpfs here (" + std::string(std::strerror(errno)) + ")");
  }
  fill("tmpfs", std::stoull(free));
  const int code = run(argv);
  std::cout << "exit " << code << "\n";
  fs::remove_all("tmpfs-after");
  fs::create_directories("tmpfs-after");
  for (const fs::directory_entry& e : fs::directory_iterator("tmpfs")) {
    const std::string name = e.path().filename().string();
    if (name == "filler") continue;
    std::cout << name << " " << (e.is_regular_file() ? std::to_string(e.file_size()) : "-") << "\n";
    std::error_code ec;
    fs::copy(e.path(), fs::path("tmpfs-after") / name, fs::copy_options::recursive, ec);
  }
  ::umount2("tmpfs", MNT_DETACH);
  return 0;
}

int kind(const std::string& path, const std::string& want) {
  struct stat st {};
  std::string got = "absent";
  if (::lstat(path.c_str(), &st) == 0) {
    got = S_ISREG(st.st_mode)    ? "regular"
          : S_ISLNK(st.st_mode)  ? "symlink"
          : S_ISCHR(st.st_mode)  ? "char"
          : S_ISFIFO(st.st_mode) ? "fifo"
                                 : "other";
  }
  if (got == want) return 0;
  std::cerr << "fileio_check: '" << path << "' is " << got << ", expected " << want << "\n";
  return 1;
}

int statCheck(const std::string& path, const std::string& what, unsigned long long want) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return usage("cannot stat '" + path + "': " + std::strerror(errno));
  const unsigned long long got = what == "links" ? st.st_nlink : st.st_uid;
  if (got == want) return 0;
  std::cerr << "fileio_check: '" << path << "' has " << what << " " << got << ", expected " << want
            << "\n";
  return 1;
}

int giveAway(const std::string& path) {
  if (::geteuid() != 0) return skip("not running as root, so no file can be given to another user");
  if (::chown(path.c_str(), 65534, 65534) != 0)
    return usage("chown: " + std::string(std::strerror(errno)));
  return 0;
}

int leftovers(const std::string& dir) {
  int found = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    if (fileio::isTemporaryName(e.path().filename().string())) {
      std::cerr << "fileio_check: a temporary was left behind: " << e.path().string() << "\n";
      ++found;
    }
  }
  return found == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> a(argv + 1, argv + argc);
  const auto n = a.size();
  const std::string cmd = n > 0 ? a[0] : "";
  try {
    if (cmd == "fsize" && n >= 3) return fsize(a[1], argv + 3);
    if (cmd == "stdout" && n >= 3) return standardOutput(a[1], argv + 3);
    if (cmd == "plant" && n >= 4) return plant(a[1], a[2], argv + 4);
    if (cmd == "device" && n == 4) return device(a[1], std::stoi(a[2]), std::stoi(a[3]));
    if (cmd == "fifo" && n >= 4) return fifo(a[1], a[2], argv + 4);
    if (cmd == "tmpfs" && n >= 4) return tmpfs(a[1], a[2], argv + 4);
    if (cmd == "give-away" && n == 2) return giveAway(a[1]);
    if (cmd == "kind" && n == 3) return kind(a[1], a[2]);
    if ((cmd == "links" || cmd == "owner") && n == 3)
      return statCheck(a[1], cmd, std::stoull(a[2]));
    if (cmd == "leftovers" && n == 2) return leftovers(a[1]);
  } catch (const std::exception& e) {
    return usage(e.what());
  }
  return usage("usage: see the comment at the top of fileio_check.cpp");
}
