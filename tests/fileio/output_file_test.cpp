// The one writer: each method (Replace, InPlace, WriteThrough) on the targets that pick it, the
// temporaries' names under planted symlinks, ownership, and write failures.
#include <csignal>
#include <thread>

#include <fcntl.h>
#include <sys/resource.h>

#include <fileio/output_file.h>

#include "fileio_fixture.h"

namespace fileio::test {
namespace {

using OutputFileTest = FileioTest;

TEST_F(OutputFileTest, NewFileAppearsOnlyWhenCommitted) {
  std::string error;
  auto out = OutputFile::create(path("a.bin"), error);
  ASSERT_TRUE(out) << error;
  EXPECT_EQ(out->method(), Method::Replace);
  EXPECT_TRUE(out->write("hello "));
  EXPECT_TRUE(out->write("world"));
  EXPECT_FALSE(fs::exists(path("a.bin")));
  EXPECT_TRUE(isTemporaryName(fs::path(out->temporary()).filename().string())) << out->temporary();
  EXPECT_EQ(fs::path(out->temporary()).parent_path(), m_dir);
  ASSERT_TRUE(out->commit(error)) << error;
  EXPECT_EQ(get(path("a.bin")), "hello world");
  EXPECT_TRUE(leftovers().empty());
}

TEST_F(OutputFileTest, AbandonedOutputLeavesTheTargetAsItWas) {
  put(path("a.bin"), "old");
  std::string error;
  {
    auto out = OutputFile::create(path("a.bin"), error);
    ASSERT_TRUE(out) << error;
    out->write("new content");
  }
  EXPECT_EQ(get(path("a.bin")), "old");
  EXPECT_TRUE(leftovers().empty());
  {
    auto out = OutputFile::create(path("b.bin"), error);
    out->write("never committed");
  }
  EXPECT_FALSE(fs::exists(path("b.bin")));
}

TEST_F(OutputFileTest, ReplacementKeepsTheMode) {
  put(path("a.bin"), "old");
  ::chmod(path("a.bin").c_str(), 0640);
  const ino_t before = lstatOf(path("a.bin")).st_ino;
  std::string error;
  auto out = OutputFile::create(path("a.bin"), error);
  ASSERT_TRUE(out) << error;
  EXPECT_EQ(out->method(), Method::Replace);
  out->write("new");
  ASSERT_TRUE(out->commit(error)) << error;
  const struct stat st = lstatOf(path("a.bin"));
  EXPECT_EQ(st.st_mode & 07777, 0640u);
  EXPECT_NE(st.st_ino, before);  // replaced by a rename, never rewritten in place
  EXPECT_EQ(get(path("a.bin")), "new");
}

TEST_F(OutputFileTest, OffsetsLargeAndSmallWritesMakeOneContent) {
  std::string error;
  auto out = OutputFile::create(path("a.bin"), error);
  ASSERT_TRUE(out) << error;
  std::string expected;
  for (int i = 0; i < 100000; ++i) {  // a byte at a time, as some encoders write
    const char c = char('a' + i % 26);
    out->write(&c, 1);
    expected += c;
  }
  const std::string big(300000, 'z');
  out->write(big);
  expected += big;
  out->writeAt("HEAD", 4, 0);  // an encoder filling in its header last
  expected.replace(0, 4, "HEAD");
  char back[4] = {};
  EXPECT_EQ(out->readAt(back, 4, 0), 4u);
  EXPECT_EQ(std::string(back, 4), "HEAD");
  EXPECT_EQ(out->size(), expected.size());
  ASSERT_TRUE(out->commit(error)) << error;
  EXPECT_EQ(get(path("a.bin")), expected);
}

TEST_F(OutputFileTest, HardLinkedTargetIsWrittenInPlace) {
  put(path("a.txt"), "old content, longer than the new");
  fs::create_hard_link(path("a.txt"), path("b.txt"));
  const ino_t inode = lstatOf(path("a.txt")).st_ino;
  std::string error;
  auto out = OutputFile::create(path("a.txt"), error);
  ASSERT_TRUE(out) << error;
  EXPECT_EQ(out->method(), Method::InPlace);
  out->write("new");
  EXPECT_EQ(get(path("b.txt")), "old content, longer than the new");  // nothing before commit
  ASSERT_TRUE(out->commit(error)) << error;
  EXPECT_EQ(get(path("a.txt")), "new");
  EXPECT_EQ(get(path("b.txt")), "new");
  EXPECT_EQ(lstatOf(path("a.txt")).st_ino, inode);
  EXPECT_EQ(lstatOf(path("a.txt")).st_nlink, 2u);
  EXPECT_TRUE(leftovers().empty());
}

TEST_F(OutputFileTest, SymlinkStaysASymlink) {
  put(path("real.txt"), "old");
  fs::create_symlink("real.txt", path("link.txt"));
  std::string error;
  auto out = OutputFile::create(path("link.txt"), error);
  ASSERT_TRUE(out) << error;
  EXPECT_EQ(out->method(), Method::InPlace);
  out->write("new");
  ASSERT_TRUE(out->commit(error)) << error;
  EXPECT_TRUE(fs::is_symlink(path("link.txt")));
  EXPECT_EQ(get(path("real.txt")), "new");
}

TEST_F(OutputFileTest, DanglingSymlinkMakesTheFileItNames) {
  fs::create_directories(m_dir / "sub");
  fs::create_symlink("sub/made.txt", path("link.txt"));
  std::string error;
  auto out = OutputFile::create(path("link.txt"), error);
  ASSERT_TRUE(out) << error;
  EXPECT_EQ(out->method(), Method::Replace);
  out->write("made");
  ASSERT_TRUE(out->commit(error)) << error;
  EXPECT_TRUE(fs::is_symlink(path("link.txt")));
  EXPECT_EQ(get(path("sub/made.txt")), "made");
}

TEST_F(OutputFileTest, DirectoryIsRefused) {
  fs::create_directories(m_dir / "d");
  std::string error;
  EXPECT_FALSE(OutputFile::create(path("d"), error));
  EXPECT_NE(error.find("cannot write '" + path("d") + "': it is a directory"), std::string::npos)
      << error;
  EXPECT_FALSE(OutputFile::create(path("no/such/folder/a.png"), error));
  EXPECT_NE(error.find("No such file or directory"), std::string::npos) << error;
}

// Symlinks planted at every name the writer will try, read from the writer's own name function:
// none is followed, the victim is untouched, and the writer takes the first free name.
TEST_F(OutputFileTest, PlantedSymlinksAtEveryTemporaryNameAreNeverFollowed) {
  put(path("victim.txt"), "precious");
  std::uint64_t next = 1;
  setTokenSource([&next] { return next++; });
  for (std::uint64_t token = 1; token <= 5; ++token) {
    fs::create_symlink("victim.txt", temporaryName(path("out.bin"), token));
  }
  std::string error;
  auto out = OutputFile::create(path("out.bin"), error);
  ASSERT_TRUE(out) << error;
  EXPECT_EQ(out->temporary(), temporaryName(path("out.bin"), 6));
  out->write("output");
  ASSERT_TRUE(out->commit(error)) << error;
  EXPECT_EQ(get(path("victim.txt")), "precious");
  EXPECT_EQ(get(path("out.bin")), "output");
  for (std::uint64_t token = 1; token <= 5; ++token) {
    EXPECT_TRUE(fs::is_symlink(temporaryName(path("out.bin"), token)));
  }
}

TEST_F(OutputFileTest, EveryNameTakenIsAnError) {
  put(path("victim.txt"), "precious");
  std::uint64_t next = 0;
  setTokenSource([&next] { return next++ % 4; });
  for (std::uint64_t token = 0; token < 4; ++token) {
    fs::create_symlink("victim.txt", temporaryName(path("out.bin"), token));
  }
  std::string error;
  EXPECT_FALSE(OutputFile::create(path("out.bin"), error));
  EXPECT_NE(error.find("File exists"), std::string::npos) << error;
  EXPECT_EQ(get(path("victim.txt")), "precious");
  EXPECT_FALSE(fs::exists(path("out.bin")));
}

// The staging file of an InPlace or WriteThrough target is made the same exclusive way.
TEST_F(OutputFileTest, PlantedSymlinksAtStagingNamesAreNeverFollowed) {
  put(path("victim.txt"), "precious");
  put(path("a.txt"), "old");
  fs::create_hard_link(path("a.txt"), path("b.txt"));
  ::setenv("TMPDIR", m_dir.c_str(), 1);
  std::uint64_t next = 1;
  setTokenSource([&next] { return next++; });
  for (std::uint64_t token = 1; token <= 3; ++token) {
    fs::create_symlink("victim.txt", temporaryName(path("a.txt"), token));
  }
  std::string error;
  auto out = OutputFile::create(path("a.txt"), error);
  ::unsetenv("TMPDIR");
  ASSERT_TRUE(out) << error;
  out->write("new");
  ASSERT_TRUE(out->commit(error)) << error;
  EXPECT_EQ(get(path("victim.txt")), "precious");
  EXPECT_EQ(get(path("b.txt")), "new");
  EXPECT_EQ(leftovers().size(), 3u);  // only the planted links
}

TEST_F(OutputFileTest, FileOfAnotherUserIsRefused) {
  if (::geteuid() != 0)
    GTEST_SKIP() << "not running as root, so no file can be given to another user";
  put(path("theirs.txt"), "theirs");
  ASSERT_EQ(::chown(path("theirs.txt").c_str(), 65534, 65534), 0);
  put(path("linked.txt"), "theirs too");
  fs::create_hard_link(path("linked.txt"), path("linked2.txt"));
  ASSERT_EQ(::chown(path("linked.txt").c_str(), 65534, 65534), 0);
  for (const char* name : {"theirs.txt", "linked.txt"}) {
    std::string error;
    EXPECT_FALSE(OutputFile::create(path(name), error)) << name;
    EXPECT_NE(error.find("belongs to another user (uid 65534"), std::string::npos) << error;
    EXPECT_EQ(lstatOf(path(name)).st_uid, 65534u);
  }
  EXPECT_EQ(get(path("theirs.txt")), "theirs");
  EXPECT_TRUE(leftovers().empty());
}

TEST_F(OutputFileTest, ReadOnlyFileIsRefused) {
  if (::geteuid() == 0)
    GTEST_SKIP() << "running as root, where a file's mode does not stop writing";
  put(path("ro.txt"), "kept");
  ::chmod(path("ro.txt").c_str(), 0444);
  std::string error;
  EXPECT_FALSE(OutputFile::create(path("ro.txt"), error));
  EXPECT_NE(error.find("Permission denied"), std::string::npos) << error;
}

// A file-size limit (bash's "ulimit -f" with SIGXFSZ ignored): the write fails with EFBIG, the
// output is not committed and nothing is left.
TEST_F(OutputFileTest, WriteFailureIsReportedAndLeavesNothing) {
  put(path("a.bin"), "old");
  std::signal(SIGXFSZ, SIG_IGN);
  rlimit saved{};
  ::getrlimit(RLIMIT_FSIZE, &saved);
  const rlimit small{4096, saved.rlim_max};
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string error;
  auto out = OutputFile::create(path("a.bin"), error);
  ASSERT_TRUE(out) << error;
  out->write(std::string(100000, 'x'));
  const bool committed = out->commit(error);
  ::setrlimit(RLIMIT_FSIZE, &saved);
  EXPECT_FALSE(committed);
  EXPECT_EQ(error, "cannot write '" + path("a.bin") + "': File too large");
  out.reset();
  EXPECT_EQ(get(path("a.bin")), "old");
  EXPECT_TRUE(leftovers().empty());
}

TEST_F(OutputFileTest, ProducerFailureIsNeverCommitted) {
  std::string error;
  auto out = OutputFile::create(path("a.png"), error);
  out->write("half an image");
  out->fail("the encoder stopped");
  EXPECT_FALSE(out->write("more"));
  EXPECT_FALSE(out->commit(error));
  EXPECT_EQ(error, "cannot write '" + path("a.png") + "': the encoder stopped");
  out.reset();
  EXPECT_FALSE(fs::exists(path("a.png")));
}

TEST_F(OutputFileTest, NullDeviceIsWrittenThroughNeverReplaced) {
  std::string why;
  const std::string null = device("null", 1, 3, why);
  if (null.empty()) GTEST_SKIP() << why;
  std::string error;
  auto out = OutputFile::create(null, error);
  ASSERT_TRUE(out) << error;
  EXPECT_EQ(out->method(), Method::WriteThrough);
  out->write(std::string(50000, 'x'));
  ASSERT_TRUE(out->commit(error)) << error;
  EXPECT_TRUE(S_ISCHR(lstatOf(null).st_mode));
  EXPECT_TRUE(leftovers().empty());
}

TEST_F(OutputFileTest, FullDeviceFailsAndStaysADevice) {
  std::string why;
  const std::string full = device("full", 1, 7, why);
  if (full.empty()) GTEST_SKIP() << why;
  std::string error;
  auto out = OutputFile::create(full, error);
  ASSERT_TRUE(out) << error;
  out->write("words");
  EXPECT_FALSE(out->commit(error));
  EXPECT_EQ(error, "cannot write '" + full + "': No space left on device");
  EXPECT_TRUE(S_ISCHR(lstatOf(full).st_mode));
}

TEST_F(OutputFileTest, FifoIsWrittenThroughInOrder) {
  const std::string fifo = path("pipe");
  if (::mkfifo(fifo.c_str(), 0666) != 0)
    GTEST_SKIP() << "cannot make a FIFO here: " << std::strerror(errno);
  std::string received;
  std::thread reader([&] { received = get(fifo); });
  std::string error;
  auto out = OutputFile::create(fifo, error);  // opens once the reader has
  ASSERT_TRUE(out) << error;
  EXPECT_EQ(out->method(), Method::WriteThrough);
  std::string sent;
  for (int i = 0; i < 20000; ++i) sent += std::to_string(i) + "\n";
  out->write(sent);
  ASSERT_TRUE(out->commit(error)) << error;
  reader.join();
  EXPECT_EQ(received, sent);
  EXPECT_TRUE(S_ISFIFO(lstatOf(fifo).st_mode));
}

TEST_F(OutputFileTest, TemporaryNamesHaveOneForm) {
  EXPECT_EQ(temporaryName("dir/pic.png", 0x1234), "dir/.pic.png.0000000000001234.tmp");
  EXPECT_EQ(temporaryName("pic.png", 0xffffffffffffffffull), ".pic.png.ffffffffffffffff.tmp");
  EXPECT_TRUE(isTemporaryName(".pic.png.0000000000001234.tmp"));
  EXPECT_FALSE(isTemporaryName("pic.png"));
  EXPECT_FALSE(isTemporaryName(".pic.png.000000000000123g.tmp"));
  EXPECT_FALSE(isTemporaryName(".pic.tmp1234.png"));  // the old, predictable names are not its
  const std::string longName(300, 'n');
  const std::string t = temporaryName("d/" + longName, 7);
  EXPECT_EQ(fs::path(t).filename().string().size(), 255u);
  EXPECT_TRUE(isTemporaryName(fs::path(t).filename().string()));
}

}  // namespace
}  // namespace fileio::test
