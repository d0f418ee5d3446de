// Trace files: writer/reader round trip, and truncated and corrupt traces (error text, word
// offset, everything before the damage delivered). Streams in memory, and one real file for the
// atomic writer.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <grinnell/protocol/encode.h>
#include <grinnell/trace/trace_reader.h>
#include <grinnell/trace/trace_writer.h>

namespace {

using namespace grinnell::trace;
using grinnell::protocol::BoxMark;
using grinnell::protocol::Word;
using grinnell::protocol::WordBuffer;
namespace enc = grinnell::protocol::encode;

// A sink that records the order of everything delivered.
class Recorder : public WordBuffer {
 public:
  using WordBuffer::write;
  std::size_t read(std::span<Word> out) override {
    reads.push_back({words.size(), out.size()});
    return 0;
  }
  std::vector<std::pair<std::size_t, std::size_t>> reads;
};

std::string sampleTrace(std::size_t manyWords = 70000) {
  std::ostringstream out;
  TraceHeader h;
  h.config = "maryland:wgd-order=lsb-first";
  h.width = 320;
  h.height = 200;
  TraceWriter w(out, h);
  w.write(enc::LDC(3));
  w.mark({0, 0, 0, 64, 64});
  std::vector<Word> run(manyWords);
  for (std::size_t i = 0; i < run.size(); ++i) run[i] = Word(i * 7);
  w.write(run);
  std::vector<Word> buf(3);
  w.read(buf);
  w.mark({1, 64, 0, 64, 64});
  w.write(enc::NON());
  std::string error;
  EXPECT_TRUE(w.finish(error)) << error;
  EXPECT_EQ(w.words(), manyWords + 2);
  return out.str();
}

TEST(Trace, RoundTripsWordsMarksReadsAndHeader) {
  const std::string bytes = sampleTrace();
  EXPECT_TRUE(looksLikeTrace(bytes));
  Recorder r;
  const TraceReadResult res = readTrace(bytes, r);
  ASSERT_TRUE(res.ok) << res.error;
  EXPECT_EQ(res.header.config, "maryland:wgd-order=lsb-first");
  EXPECT_EQ(res.header.width, 320);
  EXPECT_EQ(res.header.height, 200);
  EXPECT_EQ(res.header.version, 1);
  ASSERT_EQ(r.words.size(), 70002u);
  EXPECT_EQ(r.words[0], enc::LDC(3));
  EXPECT_EQ(r.words[1 + 69999], Word(69999 * 7));
  EXPECT_EQ(r.words.back(), enc::NON());
  ASSERT_EQ(r.marks.size(), 2u);
  EXPECT_EQ(r.marks[0].wordOffset, 1u);
  EXPECT_EQ(r.marks[1].wordOffset, 70001u);
  EXPECT_EQ(r.marks[1].box, (BoxMark{1, 64, 0, 64, 64}));
  ASSERT_EQ(r.reads.size(), 1u);
  EXPECT_EQ(r.reads[0], (std::pair<std::size_t, std::size_t>{70001u, 3u}));
  EXPECT_EQ(res.words, 70002u);
  EXPECT_EQ(res.marks, 2u);
}

TEST(Trace, EveryTruncationIsReportedWithWhatCameBefore) {
  const std::string bytes = sampleTrace(10);
  Recorder full;
  ASSERT_TRUE(readTrace(bytes, full).ok);
  for (std::size_t cut = 0; cut < bytes.size(); ++cut) {
    Recorder r;
    const TraceReadResult res = readTrace(std::string_view(bytes).substr(0, cut), r);
    ASSERT_FALSE(res.ok) << cut;
    // Nothing delivered is wrong, and the error names the words delivered before it.
    ASSERT_LE(r.words.size(), full.words.size());
    ASSERT_TRUE(std::equal(r.words.begin(), r.words.end(), full.words.begin()));
    EXPECT_EQ(res.errorWordOffset, r.words.size());
    if (res.headerOk) {
      EXPECT_EQ(res.error.rfind("truncated trace: ", 0), 0u) << cut << ": " << res.error;
      EXPECT_NE(res.error.find("word offset " + std::to_string(r.words.size())), std::string::npos)
          << res.error;
    }
  }
}

TEST(Trace, TruncatedAfterABlockKeepsTheBlock) {
  const std::string bytes = sampleTrace(10);
  // Drop the end record (1 + 16 + 4 bytes): every word is delivered, then the error.
  Recorder r;
  const TraceReadResult res = readTrace(std::string_view(bytes).substr(0, bytes.size() - 21), r);
  EXPECT_FALSE(res.ok);
  EXPECT_EQ(r.words.size(), 12u);
  EXPECT_EQ(res.errorWordOffset, 12u);
  EXPECT_NE(res.error.find("truncated trace: the file ends without its end record"),
            std::string::npos);
}

TEST(Trace, CorruptBlockIsNotDelivered) {
  std::string bytes = sampleTrace(10);
  // The second word block starts after the header and the first records; flip a word bit in it.
  Recorder good;
  ASSERT_TRUE(readTrace(bytes, good).ok);
  const std::size_t headerSize = 8 + 8 + std::string("maryland:wgd-order=lsb-first").size() + 4;
  const std::size_t firstBlock = 1 + 4 + 2 + 4, mark = 1 + 20 + 4;
  const std::size_t secondBlockWord = headerSize + firstBlock + mark + 1 + 4 + 6;
  bytes[secondBlockWord] = char(bytes[secondBlockWord] ^ 0x10);
  Recorder r;
  const TraceReadResult res = readTrace(bytes, r);
  EXPECT_FALSE(res.ok);
  EXPECT_EQ(r.words.size(), 1u);
  EXPECT_EQ(res.errorWordOffset, 1u);
  EXPECT_EQ(res.errorByteOffset, headerSize + firstBlock + mark);
  EXPECT_NE(res.error.find("corrupt trace: the checksum of a word block does not match"),
            std::string::npos);
  EXPECT_NE(res.error.find("word offset 1"), std::string::npos);
}

TEST(Trace, HeaderErrors) {
  Recorder r;
  EXPECT_NE(readTrace("hello there, not a trace", r).error.find("not a GMR-27 trace"),
            std::string::npos);
  std::string bytes = sampleTrace(1);
  std::string badVersion = bytes;
  badVersion[8] = 2;
  EXPECT_NE(readTrace(badVersion, r).error.find("trace format version 2 is not supported"),
            std::string::npos);
  std::string badCrc = bytes;
  badCrc[12] = char(badCrc[12] ^ 1);  // height
  const TraceReadResult res = readTrace(badCrc, r);
  EXPECT_FALSE(res.headerOk);
  EXPECT_NE(res.error.find("corrupt trace: the header's checksum does not match"),
            std::string::npos);
  EXPECT_TRUE(r.words.empty());
}

TEST(Trace, UnknownRecordAndTrailingBytes) {
  std::string bytes = sampleTrace(1);
  Recorder r;
  const std::size_t headerSize = 8 + 8 + std::string("maryland:wgd-order=lsb-first").size() + 4;
  std::string unknown = bytes;
  unknown[headerSize] = 'Q';
  EXPECT_NE(readTrace(unknown, r).error.find("corrupt trace: unknown record type 0x51"),
            std::string::npos);
  Recorder t;
  const TraceReadResult res = readTrace(bytes + "x", t);
  EXPECT_FALSE(res.ok);
  EXPECT_NE(res.error.find("bytes follow the end record"), std::string::npos);
  EXPECT_EQ(t.words.size(), 3u);
}

TEST(Trace, Crc32KnownValue) {
  // The standard check value of CRC-32/ISO-HDLC.
  EXPECT_EQ(crc32("123456789", 9), 0xCBF43926u);
}

TEST(Trace, FileWriterIsAtomic) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("gmr27_trace_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "t.gmr").string();
  std::string error;
  {
    auto w = TraceWriter::create(path, TraceHeader{}, error);
    ASSERT_TRUE(w) << error;
    w->write(enc::LDC(1));
    // Not finished: destroyed here, leaving nothing behind.
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  {
    auto w = TraceWriter::create(path, TraceHeader{}, error);
    ASSERT_TRUE(w);
    w->write(enc::LDC(1));
    ASSERT_TRUE(w->finish(error)) << error;
  }
  std::ifstream in(path, std::ios::binary);
  Recorder r;
  EXPECT_TRUE(readTrace(in, r).ok);
  EXPECT_EQ(r.words.size(), 1u);
  EXPECT_FALSE(TraceWriter::create((dir / "missing" / "t.gmr").string(), TraceHeader{}, error));
  EXPECT_NE(error.find("cannot write"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
