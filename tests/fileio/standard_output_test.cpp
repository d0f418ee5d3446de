// Standard output is checked at exit: a child process writes to a full device of the test's own.
#include <fcntl.h>
#include <sys/wait.h>

#include <cstdio>
#include <iostream>

#include <fileio/standard_output.h>

#include "fileio_fixture.h"

namespace fileio::test {
namespace {

using StandardOutputTest = FileioTest;

// Runs a child whose standard output is `target` and standard error a file; its exit code and
// standard error.
std::pair<int, std::string> runChild(const std::string& target, const std::string& errors,
                                     bool write) {
  std::fflush(stdout);
  const pid_t child = ::fork();
  if (child == 0) {
    const int out = ::open(target.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(errors.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, 1);
    ::dup2(err, 2);
    checkStandardOutputAtExit("child: ");
    if (write) std::cout << "a listing\n";
    std::exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, get(errors)};
}

TEST_F(StandardOutputTest, FailedWriteIsExitOne) {
  std::string why;
  const std::string full = device("full", 1, 7, why);
  if (full.empty()) GTEST_SKIP() << why;
  const auto [code, errors] = runChild(full, path("stderr"), true);
  EXPECT_EQ(code, 1);
  EXPECT_EQ(errors, "child: cannot write standard output: No space left on device\n");
}

TEST_F(StandardOutputTest, GoodWriteIsUnchanged) {
  const auto [code, errors] = runChild(path("out.txt"), path("stderr"), true);
  EXPECT_EQ(code, 0);
  EXPECT_EQ(errors, "");
  EXPECT_EQ(get(path("out.txt")), "a listing\n");
}

TEST_F(StandardOutputTest, NothingWrittenToAFullDeviceIsNoFailure) {
  std::string why;
  const std::string full = device("full", 1, 7, why);
  if (full.empty()) GTEST_SKIP() << why;
  const auto [code, errors] = runChild(full, path("stderr"), false);
  EXPECT_EQ(code, 0);
  EXPECT_EQ(errors, "");
}

}  // namespace
}  // namespace fileio::test
