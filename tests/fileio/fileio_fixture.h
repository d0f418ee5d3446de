#pragma once
// What the fileio tests share: a fresh folder per test in the build tree, small file helpers, and
// targets a test makes itself (devices, FIFOs) with the reason to skip when it cannot.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <fileio/temporary_name.h>

namespace fileio::test {

namespace fs = std::filesystem;

inline void put(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}
inline std::string get(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}
inline struct stat lstatOf(const std::string& path) {
  struct stat st {};
  ::lstat(path.c_str(), &st);
  return st;
}

class FileioTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    m_dir = fs::path(TEMPUS_BINARY_DIR) / "tests" / "fileio" / "unit" /
            (std::string(info->test_suite_name()) + "." + info->name());
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }
  void TearDown() override { setTokenSource({}); }

  std::string path(const std::string& name) const { return (m_dir / name).string(); }

  // Every name in the test's folder that has the form of the writer's temporaries.
  std::vector<std::string> leftovers() const {
    std::vector<std::string> found;
    for (const auto& e : fs::directory_iterator(m_dir)) {
      if (isTemporaryName(e.path().filename().string())) found.push_back(e.path().string());
    }
    return found;
  }
  // A character device of the test's own (1, 3 is null, 1, 7 is full): the system's /dev is never
  // touched. Empty, with the reason in `why`, where this machine cannot make or open one.
  std::string device(const std::string& name, unsigned major, unsigned minor,
                     std::string& why) const {
    const std::string p = path(name);
    if (::mknod(p.c_str(), S_IFCHR | 0666, makedev(major, minor)) != 0) {
      why = std::string("cannot make a character device here: ") + std::strerror(errno);
      return "";
    }
    std::ofstream probe(p);
    if (!probe) {
      why = "this file system does not open devices (mounted nodev)";
      return "";
    }
    return p;
  }

  fs::path m_dir;
};

}  // namespace fileio::test
