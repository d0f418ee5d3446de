// The box writer's words, checked word by word against its documented sequence (docs/box-writer.md,
// "The words of one box"; gmr27-sources.md, "Box words"). The expected words are written here as
// the octal values those give, not through the protocol's encoders.
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include <grinnell/protocol/word_sink.h>
#include <tempus/box_writer.h>
#include <tempus/encode8.h>

#include "box_writer_helpers.h"

namespace tempus {
namespace {

using grinnell::protocol::BoxMark;
using grinnell::protocol::Word;
using grinnell::protocol::WordBuffer;
using testing::codeAt;
using testing::syntheticBox;

// The documented words for one box in the default configuration: per channel LDC, LSM 07777,
// LWM 024040, LUM 026002, LEB 1, LLB 1, LEC x0, LEA x0, LLA bottom line; per row from the bottom
// up, w WID words and SLU 034011.
std::vector<Word> designBox(const PixelRect& r, int imageHeight) {
  std::vector<Word> out;
  const unsigned bottom = unsigned(imageHeight - r.y1);
  for (int ch = 0; ch < 3; ++ch) {
    const std::vector<unsigned> setUp = {0100000u | (1u << ch),
                                         017777,
                                         024040,
                                         026002,
                                         050001,
                                         070001,
                                         054000u | unsigned(r.x0),
                                         044000u | unsigned(r.x0),
                                         064000u | bottom};
    for (unsigned w : setUp) out.push_back(Word(w));
    for (int y = r.y1 - 1; y >= r.y0; --y) {
      for (int x = r.x0; x < r.x1; ++x) out.push_back(Word(codeAt(x, y, ch)));  // WID 00dddd
      out.push_back(Word(034011));
    }
  }
  return out;
}

WordBuffer writeOne(const PixelRect& r, int width, int height, const BoxWriterOptions& options,
                    int index = 7) {
  WordBuffer buffer;
  BoxWriter writer(buffer, options);
  writer.startFrame(width, height);
  EXPECT_TRUE(writer.ok()) << writer.error();
  writer.writeBox({index, r}, syntheticBox(r));
  EXPECT_TRUE(writer.ok()) << writer.error();
  EXPECT_EQ(writer.words(), buffer.words.size());
  return buffer;
}

TEST(BoxWriterWords, FullBoxIsTheDesignSequence) {
  const PixelRect r{64, 128, 128, 192};
  const WordBuffer b = writeOne(r, 512, 512, {});
  ASSERT_EQ(b.words.size(), 12507u);  // 3 (9 + 64 (64 + 1))
  EXPECT_EQ(b.words, designBox(r, 512));
  // The box's bottom image row 191 is device line 512 - 1 - 191 = 320.
  EXPECT_EQ(b.words[8], Word(064000 | 320));
  ASSERT_EQ(b.marks.size(), 1u);
  EXPECT_EQ(b.marks[0].wordOffset, 0u);
  EXPECT_EQ(b.marks[0].box, (BoxMark{7, 64, 128, 64, 64}));
}

TEST(BoxWriterWords, PartialEdgeBoxes) {
  // A 100 x 70 image in 64 x 64 boxes: the bottom-right box is 36 x 6 and sits on device line 0;
  // the top-left box's bottom row (image row 63) is device line 70 - 64 = 6.
  const PixelRect corner{64, 64, 100, 70};
  const WordBuffer a = writeOne(corner, 100, 70, {});
  EXPECT_EQ(a.words.size(), 3u * (9 + 6 * (36 + 1)));
  EXPECT_EQ(a.words, designBox(corner, 70));
  EXPECT_EQ(a.words[8], Word(064000));

  const PixelRect topLeft{0, 0, 64, 64};
  const WordBuffer b = writeOne(topLeft, 100, 70, {});
  EXPECT_EQ(b.words, designBox(topLeft, 70));
  EXPECT_EQ(b.words[8], Word(064006));

  const PixelRect column{99, 10, 100, 11};  // a 1 x 1 box: 3 (9 + 1 (1 + 1)) = 33 words
  const WordBuffer c = writeOne(column, 100, 70, {});
  EXPECT_EQ(c.words.size(), 33u);
  EXPECT_EQ(c.words, designBox(column, 70));
  EXPECT_EQ(BoxWriter::boxWords(36, 6, {}), a.words.size());
}

TEST(BoxWriterWords, MarylandIsOnePassOfPackedPixels) {
  BoxWriterOptions o;
  o.layout = DeviceLayout::Maryland;
  const PixelRect r{16, 0, 40, 20};
  const WordBuffer b = writeOne(r, 64, 48, o);
  ASSERT_EQ(b.words.size(), 9u + 20 * (24 + 1));
  EXPECT_EQ(BoxWriter::boxWords(24, 20, o), b.words.size());
  const std::vector<Word> setUp = {
      0100003, 017777, 024040, 026002, 050001, 070001, 054020, 044020, Word(064000 | (48 - 20))};
  EXPECT_EQ(std::vector<Word>(b.words.begin(), b.words.begin() + 9), setUp);
  std::size_t i = 9;
  for (int y = r.y1 - 1; y >= r.y0; --y) {
    for (int x = r.x0; x < r.x1; ++x, ++i) {
      // Blue 11-8, green 7-4, red 3-0: the top four bits of each code.
      const unsigned want =
          ((codeAt(x, y, 2) >> 4) << 8) | ((codeAt(x, y, 1) >> 4) << 4) | (codeAt(x, y, 0) >> 4);
      ASSERT_EQ(b.words[i], Word(want)) << "pixel " << x << "," << y;
    }
    EXPECT_EQ(b.words[i++], Word(034011));
  }
}

TEST(BoxWriterWords, ByteUnpackerPacksTwoPixelsPerWord) {
  BoxWriterOptions o;
  o.encoding = BoxEncoding::ByteUnpacker;
  const PixelRect r{0, 0, 5, 2};  // odd width: ODDBYT drops the last word's pad byte
  const WordBuffer b = writeOne(r, 5, 2, o);
  ASSERT_EQ(b.words.size(), 2u + 3 * (9 + 2 * (3 + 2)));
  EXPECT_EQ(BoxWriter::boxWords(5, 2, o), b.words.size());
  EXPECT_EQ(b.words.front(), Word(0121000));  // SPD: the byte unpacker
  EXPECT_EQ(b.words.back(), Word(0120000));   // SPD 0
  std::size_t i = 1;
  for (int ch = 0; ch < 3; ++ch) {
    EXPECT_EQ(b.words[i], Word(0100000 | (1u << ch)));
    i += 9;
    for (int y = 1; y >= 0; --y) {
      EXPECT_EQ(b.words[i++], Word(0141400 | 3));  // LPR IBYTES | ODDBYT | 3 words
      for (int x = 0; x < 5; x += 2) {
        const unsigned lo = codeAt(x, y, ch), hi = x + 1 < 5 ? codeAt(x + 1, y, ch) : 0u;
        EXPECT_EQ(b.words[i++], Word(lo | (hi << 8))) << "channel " << ch << " row " << y;
      }
      EXPECT_EQ(b.words[i++], Word(034011));
    }
  }
  // A 64-wide row is `LPR 0141040` (32 words, 64 bytes, low byte first).
  const WordBuffer full = writeOne({0, 0, 64, 64}, 64, 64, o);
  EXPECT_EQ(full.words[10], Word(0141040));
  EXPECT_EQ(full.words.size(), 6557u);  // 2 + 3 (9 + 64 (32 + 2))
}

TEST(BoxWriterWords, ByteUnpackerSplitsRowsOver510Pixels) {
  BoxWriterOptions o;
  o.encoding = BoxEncoding::ByteUnpacker;
  const WordBuffer b = writeOne({0, 0, 512, 1}, 512, 1, o);
  // One row: LPR 255 words (510 pixels), LPR 1 word (2 pixels), SLU.
  ASSERT_EQ(b.words.size(), 2u + 3 * (9 + (1 + 255 + 1 + 1 + 1)));
  EXPECT_EQ(b.words[10], Word(0141000 | 255));
  EXPECT_EQ(b.words[10 + 256], Word(0141000 | 1));
  EXPECT_EQ(b.words[10 + 258], Word(034011));
}

TEST(BoxWriterWords, CodesComeFromEncode8) {
  const PixelRect r{0, 0, 4, 1};
  BufferBox box;
  box.allocate(r, 0);
  const std::vector<Vec3> values = {Vec3(-0.5, 0.0, 1e-9), Vec3(0.5, 1.0, 7.0),
                                    Vec3(std::nan(""), 0.25, 0.998), Vec3(0.0019, 0.002, 0.6)};
  for (int x = 0; x < 4; ++x) box.intensity[box.index(x, 0)] = values[std::size_t(x)];
  WordBuffer b;
  BoxWriter writer(b, {});
  writer.startFrame(4, 1);
  writer.writeBox({0, r}, box);
  ASSERT_EQ(b.words.size(), 3u * (9 + 5));
  for (int ch = 0; ch < 3; ++ch) {
    for (int x = 0; x < 4; ++x) {
      EXPECT_EQ(b.words[std::size_t(ch) * 14 + 9 + std::size_t(x)],
                Word(encode8(values[std::size_t(x)][ch])));
    }
  }
  // Hand-derived: 0.5 -> lrint(127.5) = 128 (half to even), 0.998 -> 254, NaN -> 0, 7 -> 255.
  EXPECT_EQ(b.words[9 + 1], Word(128));
  EXPECT_EQ(b.words[28 + 9 + 2], Word(254));
  EXPECT_EQ(b.words[9 + 2], Word(0));
  EXPECT_EQ(b.words[28 + 9 + 1], Word(255));
}

// encodeCells against encode8, cell by cell, on values that test each of encode8's branches and
// its rounding: NaN, the infinities, signed zeros, subnormals, 1 and its neighbours, every half-way
// point y + 0.5 of 255 x with the doubles either side of it, and a fine sweep past both ends; in
// runs of every length from 0 to 13, so the vector body and the cells after it both see them.
TEST(BoxWriterCodes, EncodeCellsGivesEncode8ForEveryValue) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> values = {std::nan(""),
                                -std::nan(""),
                                inf,
                                -inf,
                                0.0,
                                -0.0,
                                std::numeric_limits<double>::denorm_min(),
                                -std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::min(),
                                1e-300,
                                1.0,
                                std::nextafter(1.0, 0.0),
                                std::nextafter(1.0, 2.0),
                                2.0,
                                -1.0,
                                std::numeric_limits<double>::max(),
                                0x1p52,
                                0x1p53};
  for (int k = 0; k <= 255; ++k) {
    const double half = (k + 0.5) / 255.0;
    values.push_back(half);
    values.push_back(std::nextafter(half, 0.0));
    values.push_back(std::nextafter(half, 1.0));
    values.push_back(k / 255.0);
  }
  for (int i = -100; i <= 1100; ++i) values.push_back(i / 1000.0 + 1e-7 * (i % 7));
  // Pad to whole cells; each run of n cells then starts at a different value.
  while (values.size() % 3 != 0) values.push_back(0.5);
  std::vector<Vec3> cells;
  for (std::size_t i = 0; i < values.size(); i += 3) {
    cells.emplace_back(values[i], values[i + 1], values[i + 2]);
  }
  // Every value in every channel: the same cells rotated by one and two channels as well.
  const std::size_t m = cells.size();
  for (std::size_t i = 0; i < m; ++i) {
    cells.emplace_back(cells[i].g, cells[i].b, cells[i].r);
    cells.emplace_back(cells[i].b, cells[i].r, cells[i].g);
  }
  for (std::size_t n = 0; n <= 13; ++n) {
    for (std::size_t start = 0; start + n <= cells.size(); start += n + 1) {
      std::vector<std::uint8_t> r(n + 1, 7), g(n + 1, 7), b(n + 1, 7);
      std::vector<Word> wr(n + 1, 7), wg(n + 1, 7), wb(n + 1, 7);
      encodeCells(cells.data() + start, n, r.data(), g.data(), b.data());
      encodeCells(cells.data() + start, n, wr.data(), wg.data(), wb.data());
      for (std::size_t k = 0; k < n; ++k) {
        const Vec3& c = cells[start + k];
        ASSERT_EQ(r[k], encode8(c.r)) << c.r << " n " << n;
        ASSERT_EQ(g[k], encode8(c.g)) << c.g << " n " << n;
        ASSERT_EQ(b[k], encode8(c.b)) << c.b << " n " << n;
        ASSERT_EQ(wr[k], Word(encode8(c.r))) << c.r << " n " << n;
        ASSERT_EQ(wg[k], Word(encode8(c.g))) << c.g << " n " << n;
        ASSERT_EQ(wb[k], Word(encode8(c.b))) << c.b << " n " << n;
      }
      // Nothing past the n cells is written.
      EXPECT_EQ(r[n], 7);
      EXPECT_EQ(wb[n], Word(7));
    }
  }
}

std::vector<Word> prologueOf(const BoxWriterOptions& o, int width, int height) {
  WordBuffer b;
  BoxWriter writer(b, o);
  writer.startFrame(width, height);
  writer.writePrologue();
  EXPECT_TRUE(b.marks.empty());
  return b.words;
}

TEST(BoxWriterPrologue, DefaultConfiguration) {
  const std::vector<Word> p = prologueOf({}, 64, 48);
  ASSERT_EQ(p.size(), 275u);
  EXPECT_EQ(BoxWriter::prologueWords({}), 275u);
  // The colour maps: SPD 040, LPR 0 0 (not bypassed), LPA 06000 (all three maps), 256 LPDs.
  EXPECT_EQ(p[0], Word(0120040));
  EXPECT_EQ(p[1], Word(0140000));
  EXPECT_EQ(p[2], Word(0136000));
  for (unsigned i = 0; i < 256; ++i) ASSERT_EQ(p[3 + i], Word(0150000 | i));
  // The video path: colour mode, cursors hidden, zoom off, deselect, scroll home.
  const std::vector<Word> video = {0120020, 0140000, 0120004, 0140000,
                                   0120200, 0140000, 0120000, 034020};
  EXPECT_EQ(std::vector<Word>(p.begin() + 259, p.begin() + 267), video);
  // The erase: every channel, LSM 0, Z on, a rectangle from (0, 0) to (63, 47) drawn by GWRITE.
  const std::vector<Word> erase = {0100017, 010000, 024040, 026000, 044000, 064000, 050077, 072057};
  EXPECT_EQ(std::vector<Word>(p.begin() + 267, p.end()), erase);
}

TEST(BoxWriterPrologue, ColourMaps) {
  BoxWriterOptions o;
  o.colourMap = ColourMapKind::Invert;
  const std::vector<Word> inv = prologueOf(o, 512, 512);
  for (unsigned i = 0; i < 256; ++i) ASSERT_EQ(inv[3 + i], Word(0150000 | (255 - i)));
  o.colourMap = ColourMapKind::Gamma;
  const std::vector<unsigned> g = BoxWriter::colourMapEntries(o);
  ASSERT_EQ(g.size(), 256u);
  // (i / 255)^(1 / 2.2): 0 -> 0, 255 -> 255, 64 -> 255 x 0.5333 = 136.0 -> 136.
  EXPECT_EQ(g[0], 0u);
  EXPECT_EQ(g[255], 255u);
  EXPECT_EQ(g[64], 136u);
  for (unsigned i = 1; i < 256; ++i) EXPECT_GE(g[i], g[i - 1]);

  o.layout = DeviceLayout::Maryland;
  o.colourMap = ColourMapKind::Invert;
  const std::vector<unsigned> m = BoxWriter::colourMapEntries(o);
  ASSERT_EQ(m.size(), 4096u);
  for (unsigned i = 0; i < 4096; ++i) ASSERT_EQ(m[i], 07777u - i);
}

TEST(BoxWriterPrologue, MarylandConfiguration) {
  BoxWriterOptions o;
  o.layout = DeviceLayout::Maryland;
  const std::vector<Word> p = prologueOf(o, 64, 48);
  ASSERT_EQ(p.size(), 4113u);
  EXPECT_EQ(BoxWriter::prologueWords(o), p.size());
  EXPECT_EQ(p[2], Word(0130000));  // LPA 0 of the 4096-entry table
  for (unsigned i = 0; i < 4096; ++i) ASSERT_EQ(p[3 + i], Word(0150000 | i));
  const std::vector<Word> tail = {0120020, 0140000, 0120004, 0140000, 0120000, 034020, 0100007,
                                  010000,  024040,  026000,  044000,  064000,  050077, 072057};
  EXPECT_EQ(std::vector<Word>(p.begin() + 4099, p.end()), tail);
}

TEST(BoxWriterRefusal, SizesTheDeviceCannotHold) {
  BoxWriterOptions maryland;
  maryland.layout = DeviceLayout::Maryland;
  EXPECT_FALSE(boxWriterRefusal(512, 512, {}).has_value());
  EXPECT_FALSE(boxWriterRefusal(512, 480, maryland).has_value());
  const auto tall = boxWriterRefusal(512, 481, maryland);
  ASSERT_TRUE(tall.has_value());
  EXPECT_NE(tall->find("480 lines"), std::string::npos) << *tall;
  EXPECT_NE(tall->find("481 lines tall"), std::string::npos) << *tall;
  EXPECT_TRUE(boxWriterRefusal(513, 100, {}).has_value());
  EXPECT_TRUE(boxWriterRefusal(0, 100, {}).has_value());
  BoxWriterOptions both = maryland;
  both.encoding = BoxEncoding::ByteUnpacker;
  EXPECT_TRUE(boxWriterRefusal(64, 64, both).has_value());

  // A refused frame writes nothing at all.
  Scene scene;
  scene.width = 512;
  scene.height = 500;
  WordBuffer b;
  BoxWriter writer(b, maryland);
  writer.beginFrame(scene, {});
  writer.deliver({0, {0, 0, 64, 64}}, syntheticBox({0, 0, 64, 64}));
  EXPECT_FALSE(writer.ok());
  EXPECT_EQ(writer.error(), *boxWriterRefusal(512, 500, maryland));
  EXPECT_TRUE(b.words.empty());
  EXPECT_TRUE(b.marks.empty());
}

TEST(BoxWriterRefusal, BoxesOutsideTheFrameOrWithoutIntensities) {
  WordBuffer b;
  BoxWriter writer(b, {});
  writer.startFrame(64, 64);
  writer.writeBox({2, {60, 0, 70, 10}}, syntheticBox({60, 0, 70, 10}));
  EXPECT_EQ(writer.error(), "box 2 lies outside the 64x64 image");
  writer.startFrame(64, 64);
  writer.writeBox({5, {0, 0, 16, 16}}, syntheticBox({0, 0, 8, 8}));
  EXPECT_EQ(writer.error(), "box 5 has no intensities for all of its pixels");
  EXPECT_TRUE(b.words.empty());
  EXPECT_TRUE(b.marks.empty());
}

TEST(BoxWriterFrame, MarksPrecedeEachBoxAndCountsAddUp) {
  const Scene scene = testing::loadTestScene("colour_room.surf");
  const testing::DeviceRender r = testing::renderThroughDevice(scene, {});
  ASSERT_EQ(r.words.marks.size(), 6u);  // 3 x 2 boxes of 64, cut to 32 and 56 at the edges
  std::size_t expected = BoxWriter::prologueWords({});
  for (std::size_t k = 0; k < r.order.size(); ++k) {
    const PixelRect& rect = r.order[k].rect;
    const auto& m = r.words.marks[k];
    EXPECT_EQ(m.wordOffset, expected);
    EXPECT_EQ(m.box,
              (BoxMark{r.order[k].index, rect.x0, rect.y0, rect.x1 - rect.x0, rect.y1 - rect.y0}));
    expected += BoxWriter::boxWords(rect.x1 - rect.x0, rect.y1 - rect.y0, {});
  }
  EXPECT_EQ(r.words.words.size(), expected);
  EXPECT_EQ(r.counters.words, expected);
  EXPECT_EQ(r.counters.totalEvents(), 0u);
}

}  // namespace
}  // namespace tempus
