// The zoomed views, Figures 9 and 14: the scene of Figure 8 (or 13) with `option zoom`, made by the
// GMR-27's zoom/pan card. Checked in memory: the box writer's words for Figure 9 are Figure 8's
// words and then the six zoom/pan words, worked out by hand from gmr27-sources.md, "Zoom and pan";
// the refresh memory is the same; and every pixel of the video output is the unzoomed picture's
// pixel at the memory point the card shows there. The words recorded as a trace (in memory) replay
// into a fresh device as the same video.
#include <grinnell/device/device.h>
#include <grinnell/device/device_sink.h>
#include <grinnell/protocol/word_sink.h>
#include <grinnell/trace/trace_reader.h>
#include <grinnell/trace/trace_writer.h>
#include <gtest/gtest.h>
#include <surfsup/options.h>
#include <tempus/box_writer.h>

#include <sstream>

#include "figures/figure_scene.h"

namespace figures {
namespace {

using grinnell::protocol::Word;

// Words and marks to two sinks.
class TwoSinks : public grinnell::protocol::WordSink {
 public:
  TwoSinks(WordSink& a, WordSink& b) : m_a(a), m_b(b) {}
  using WordSink::write;
  void write(std::span<const Word> words) override {
    m_a.write(words);
    m_b.write(words);
  }
  void mark(const grinnell::protocol::BoxMark& box) override {
    m_a.mark(box);
    m_b.mark(box);
  }

 private:
  WordSink& m_a;
  WordSink& m_b;
};

TEST(FigureZoom, OptionRows) {
  const surfsup::OptionSpec* zoom = surfsup::findOption("zoom");
  ASSERT_NE(zoom, nullptr);
  EXPECT_EQ(zoom->defaultValue, "1");
  EXPECT_EQ(surfsup::checkOptionValue(*zoom, "3"), "expected 1, 2, 4 or 8");
  for (const char* name : {"zoom-x", "zoom-y"}) {
    const surfsup::OptionSpec* spec = surfsup::findOption(name);
    ASSERT_NE(spec, nullptr) << name;
    EXPECT_EQ(spec->defaultValue, "256");
    EXPECT_FALSE(surfsup::checkOptionValue(*spec, "511"));
    EXPECT_EQ(surfsup::checkOptionValue(*spec, "512"), "expected an integer from 0 to 511");
    EXPECT_EQ(surfsup::checkOptionValue(*spec, "-1"), "expected an integer from 0 to 511");
  }
}

TEST(FigureZoom, ScenesAskForTheirViews) {
  const LoadedFigure nine = loadFigure("fig09.surf");
  ASSERT_TRUE(nine.scene.has_value()) << nine.errors;
  const tempus::DisplayZoom z9 = tempus::displayZoom(nine.table);
  EXPECT_EQ(z9.factor, 4u);
  EXPECT_EQ(z9.x, 334);
  EXPECT_EQ(z9.y, 290);
  const LoadedFigure fourteen = loadFigure("fig14.surf");
  ASSERT_TRUE(fourteen.scene.has_value()) << fourteen.errors;
  const tempus::DisplayZoom z14 = tempus::displayZoom(fourteen.table);
  EXPECT_EQ(z14.factor, 2u);
  // Every other figure is shown unzoomed.
  const LoadedFigure eight = loadFigure("fig08.surf");
  ASSERT_TRUE(eight.scene.has_value()) << eight.errors;
  EXPECT_EQ(tempus::displayZoom(eight.table).factor, 1u);
}

TEST(FigureZoom, RefusedWhereTheCardCannotShowIt) {
  tempus::BoxWriterOptions o;
  o.zoom = {4, 334, 290};
  EXPECT_FALSE(tempus::boxWriterRefusal(512, 512, o));
  EXPECT_EQ(tempus::BoxWriter::epilogueWords(o), 6u);
  o.zoom.y = 300;
  EXPECT_EQ(tempus::boxWriterRefusal(512, 300, o),
            "the zoom centre (334, 300) lies outside the 512x300 image (zoom-x from 0 to 511, "
            "zoom-y from 0 to 299)");
  o.zoom.factor = 3;
  EXPECT_EQ(tempus::boxWriterRefusal(512, 512, o), "the zoom factor must be 1, 2, 4 or 8, found 3");
  o.zoom.factor = 2;
  o.layout = tempus::DeviceLayout::Maryland;
  EXPECT_EQ(tempus::boxWriterRefusal(512, 480, o),
            "the Maryland configuration has no zoom/pan card (use the default configuration, or "
            "no zoom)");
  o.zoom.factor = 1;  // no zoom: nothing to refuse, no words
  EXPECT_FALSE(tempus::boxWriterRefusal(512, 480, o));
  EXPECT_EQ(tempus::BoxWriter::epilogueWords(o), 0u);
}

TEST(FigureZoom, FigureNineIsFigureEightThroughTheZoomCard) {
  const LoadedFigure nine = loadFigure("fig09.surf");
  ASSERT_TRUE(nine.scene.has_value()) << nine.errors;
  const tempus::Scene& scene = *nine.scene;
  ASSERT_EQ(scene.width, 512);
  ASSERT_EQ(scene.height, 512);

  // One render, written twice: as Figure 8 (no zoom) and as Figure 9.
  grinnell::protocol::WordBuffer plainWords, zoomWords;
  std::ostringstream traceBytes;
  grinnell::trace::TraceHeader header;
  header.config = "default";
  header.width = scene.width;
  header.height = scene.height;
  grinnell::trace::TraceWriter trace(traceBytes, header);
  TwoSinks zoomSinks(zoomWords, trace);
  tempus::BoxWriterOptions zoomed;
  zoomed.zoom = tempus::displayZoom(nine.table);
  tempus::BoxWriter plain(plainWords), zoom(zoomSinks, zoomed);
  tempus::TeeSink both({&plain, &zoom});
  const tempus::FrameGeometry geometry = tempus::prepareFrame(scene);
  tempus::RenderOptions options;
  options.threads = 2;
  tempus::renderFrame(scene, geometry, both, options);
  ASSERT_TRUE(plain.ok()) << plain.error();
  ASSERT_TRUE(zoom.ok()) << zoom.error();

  // The words: Figure 8's, then SPD 0200 (the zoom/pan card), LPA 0, LPD x = 334, LPD y = the
  // device line of image row 290 (511 - 290 = 221), LPR 0 with ZOOMON 010 and factor x4 (2),
  // SPD 0.
  const std::vector<Word>& a = plainWords.words;
  const std::vector<Word>& b = zoomWords.words;
  ASSERT_EQ(b.size(), a.size() + 6);
  EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin()));
  const std::vector<Word> tail(b.end() - 6, b.end());
  EXPECT_EQ(tail, (std::vector<Word>{0120200, 0130000, 0150516, 0150335, 0140012, 0120000}));
  EXPECT_EQ(zoom.words(), plain.words() + 6);

  grinnell::device::Device eight, zoomedDevice;
  eight.execute(std::span<const Word>(a));
  zoomedDevice.execute(std::span<const Word>(b));
  EXPECT_EQ(eight.counters().totalEvents(), 0u);
  EXPECT_EQ(zoomedDevice.counters().totalEvents(), 0u);
  EXPECT_EQ(zoomedDevice.zoomPan().factor(), 4u);
  EXPECT_TRUE(zoomedDevice.zoomPan().enabled());
  // The refresh memory holds the whole picture either way; only the video is magnified.
  for (int ch = 0; ch < eight.memory().channelCount(); ++ch) {
    const auto p = eight.memory().plane(ch), q = zoomedDevice.memory().plane(ch);
    EXPECT_TRUE(std::equal(p.begin(), p.end(), q.begin(), q.end())) << "channel " << ch;
  }

  // Video column c shows memory element 334 + floor((c - 256) / 4); video row r (from the top)
  // is displayed line 511 - r and shows memory line 221 + floor((511 - r - 256) / 4), which is
  // image row 511 - that line of the unzoomed picture.
  const grinnell::device::VideoFrame flat = eight.video(), big = zoomedDevice.video();
  ASSERT_EQ(big.width, 512);
  ASSERT_EQ(big.height, 512);
  auto floorDiv = [](int p, int q) { return p >= 0 ? p / q : -((-p + q - 1) / q); };
  int differing = 0;
  for (int r = 0; r < 512; ++r) {
    const int line = 221 + floorDiv(511 - r - 256, 4);
    const int row = 511 - line;
    for (int c = 0; c < 512; ++c) {
      const int x = 334 + floorDiv(c - 256, 4);
      ASSERT_TRUE(x >= 0 && x < 512 && row >= 0 && row < 512);  // the view stays in the memory
      for (int k = 0; k < 3; ++k) {
        const std::size_t i = 3 * (std::size_t(r) * 512 + std::size_t(c)) + std::size_t(k);
        const std::size_t j = 3 * (std::size_t(row) * 512 + std::size_t(x)) + std::size_t(k);
        differing += big.rgb[i] != flat.rgb[j];
      }
    }
  }
  EXPECT_EQ(differing, 0);
  // Image pixel (334, 290) fills the 4 x 4 block just right of and above the view's centre.
  for (int r = 252; r < 256; ++r) {
    for (int c = 256; c < 260; ++c) {
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(big.rgb[3 * (std::size_t(r) * 512 + std::size_t(c)) + std::size_t(k)],
                  flat.rgb[3 * (290u * 512u + 334u) + std::size_t(k)]);
      }
    }
  }

  // The trace holds the same words, the zoom words last, and replays as the same picture.
  std::string error;
  ASSERT_TRUE(trace.finish(error)) << error;
  grinnell::protocol::WordBuffer traced;
  const grinnell::trace::TraceReadResult read =
      grinnell::trace::readTrace(traceBytes.str(), traced);
  ASSERT_TRUE(read.ok) << read.error;
  EXPECT_EQ(traced.words, b);
  EXPECT_EQ(traced.marks.size(), std::size_t(scene.boxCount()));
  grinnell::device::Device replay;
  grinnell::device::DeviceSink replaySink(replay);
  ASSERT_TRUE(grinnell::trace::readTrace(traceBytes.str(), replaySink).ok);
  EXPECT_EQ(replay.video().rgb, big.rgb);
}

}  // namespace
}  // namespace figures
