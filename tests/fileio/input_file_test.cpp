// The one reader of whole inputs (fileio/input_file.h): a regular file within its bound, and
// nothing else, each refusal saying what the path is.
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include <fileio/input_file.h>

#include "fileio_fixture.h"

namespace fileio::test {
namespace {

class InputFileTest : public FileioTest {};

TEST_F(InputFileTest, RegularFileIsReadWhole) {
  put(path("a.txt"), std::string("one\0two", 7));
  const InputText in = readInputFile(path("a.txt"), 7, "the test's bound");
  EXPECT_EQ(in.status, InputStatus::Ok) << in.error;
  EXPECT_EQ(in.text, std::string("one\0two", 7));
}

TEST_F(InputFileTest, LargerThanTheBoundIsBadInputNamingTheBound) {
  put(path("a.txt"), "12345678");
  const InputText in = readInputFile(path("a.txt"), 7, "the test's bound");
  EXPECT_EQ(in.status, InputStatus::BadInput);
  EXPECT_EQ(in.error,
            "cannot read '" + path("a.txt") + "': it is larger than 7 bytes, the test's bound");
  EXPECT_TRUE(in.text.empty());
  EXPECT_EQ(describeBytes(256u * 1024u * 1024u), "268435456 bytes (256 MiB)");
}

TEST_F(InputFileTest, DirectoryIsBadInput) {
  const InputText in = readInputFile(m_dir.string(), 100, "");
  EXPECT_EQ(in.status, InputStatus::BadInput);
  EXPECT_EQ(in.error, "cannot read '" + m_dir.string() + "': it is a directory, not a file");
  const OpenedInput opened = openInputFile(m_dir.string());
  EXPECT_EQ(opened.status, InputStatus::BadInput);
  EXPECT_FALSE(opened.stream);
}

// A FIFO nobody writes: refused at once, never waited on.
TEST_F(InputFileTest, FifoIsRefusedWithoutWaitingForAWriter) {
  if (::mkfifo(path("p").c_str(), 0666) != 0)
    GTEST_SKIP() << "cannot make a FIFO here: " << std::strerror(errno);
  const InputText in = readInputFile(path("p"), 100, "");
  EXPECT_EQ(in.status, InputStatus::BadInput);
  EXPECT_EQ(in.error, "cannot read '" + path("p") + "': it is a FIFO, not a file");
  EXPECT_EQ(openInputFile(path("p")).status, InputStatus::BadInput);
}

TEST_F(InputFileTest, DeviceIsRefused) {
  std::string why;
  const std::string zero = device("zero", 1, 5, why);
  if (zero.empty()) GTEST_SKIP() << why;
  const InputText in = readInputFile(zero, 100, "");
  EXPECT_EQ(in.status, InputStatus::BadInput);
  EXPECT_EQ(in.error, "cannot read '" + zero + "': it is a character device, not a file");
}

TEST_F(InputFileTest, MissingFileIsTheEnvironment) {
  const InputText in = readInputFile(path("none"), 100, "");
  EXPECT_EQ(in.status, InputStatus::Environment);
  EXPECT_EQ(in.error, "cannot read '" + path("none") + "': no such file");
}

// Standard input may be a pipe: read to its end, within the bound.
TEST_F(InputFileTest, StandardInputIsBoundedToo) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const int saved = ::dup(STDIN_FILENO);
  ASSERT_EQ(::write(fds[1], "abcdef", 6), 6);
  ::close(fds[1]);
  ::dup2(fds[0], STDIN_FILENO);
  ::close(fds[0]);
  const InputText in = readInputFile("-", 5, "five bytes");
  ::dup2(saved, STDIN_FILENO);
  ::close(saved);
  EXPECT_EQ(in.status, InputStatus::BadInput);
  EXPECT_EQ(in.error, "cannot read '<stdin>': it is larger than 5 bytes, five bytes");
}

TEST_F(InputFileTest, StreamReadsAcrossItsBuffer) {
  std::string big(200000, 'x');
  big[131072] = 'y';
  put(path("big"), big);
  OpenedInput opened = openInputFile(path("big"));
  ASSERT_EQ(opened.status, InputStatus::Ok) << opened.error;
  const std::string back(std::istreambuf_iterator<char>(*opened.stream), {});
  EXPECT_EQ(back, big);
  EXPECT_EQ(opened.stream->readError(), 0);
}

}  // namespace
}  // namespace fileio::test
