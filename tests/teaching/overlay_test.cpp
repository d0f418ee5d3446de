// Box outlines, numbers and wireframe segments as overlay words (box_overlay.h), checked word
// for word and through the device; and the wireframe's projection and clipping
// (volume_wireframe.h).
#include <set>
#include <utility>

#include <gtest/gtest.h>

#include <grinnell/device/device.h>
#include <grinnell/device/font.h>
#include <tempus/convex_solid.h>
#include <tempus/teaching/box_overlay.h>
#include <tempus/teaching/volume_wireframe.h>

namespace tempus {
namespace {

using grinnell::protocol::Word;
constexpr int OVERLAY = 3;  // the default unit's overlay channel (LDC bit 3)

// The overlay pixels set, as (element, line).
std::set<std::pair<int, int>> overlayPixels(const grinnell::device::Device& d) {
  std::set<std::pair<int, int>> on;
  for (int line = 0; line < 512; ++line) {
    for (int x = 0; x < 512; ++x) {
      if (d.memory().pixel(OVERLAY, unsigned(x), unsigned(line))) on.insert({x, line});
    }
  }
  return on;
}

TEST(BoxOverlay, OutlineWordsAsDerivedByHand) {
  // Box 9 of a 512 x 512 frame in 64 x 64 boxes: image x 64..127, y 64..127, so device lines
  // 384 (its bottom row, 512 - 128) to 447 (its top row, 511 - 64).
  const BoxPlace place{9, PixelRect{64, 64, 128, 128}};
  const std::vector<Word> want = {
      0100010,          // LDC 010: the overlay
      017777,           // LSM 07777
      024060,           // LWM V|Z: vectors
      026012,           // LUM LBA|EBA: each vector starts where the last ended
      044100,           // LEA 64
      064600,           // LLA 384
      050077,  072000,  // LEB 63, LLB W 0: the bottom edge, to (127, 384)
      050000,  072077,  // LEB 0, LLB W 63: the right edge, to (127, 447)
      050701,  072000,  // LEB -63, LLB W 0: the top edge, to (64, 447)
      050000,  072701,  // LEB 0, LLB W -63: the left edge, back to (64, 384)
      024040,           // LWM Z: characters
      026002,           // LUM EBA: each cell advances by Eb
      050007,           // LEB 7
      044102,           // LEA 66: two pixels in from the left edge
      064665,           // LLA 437: the cell's bottom, ten lines below the top row
      022071,           // WAC '9'
  };
  EXPECT_EQ(boxOutlineWords(place, 512, DeviceLayout::Default), want);
  // Maryland: the overlay is LDC 04; everything else the same.
  const std::vector<Word> md = boxOutlineWords(place, 512, DeviceLayout::Maryland);
  EXPECT_EQ(md.front(), Word(0100004));
  EXPECT_EQ(std::vector<Word>(md.begin() + 1, md.end()),
            std::vector<Word>(want.begin() + 1, want.end()));
}

TEST(BoxOverlay, OutlineOnTheDeviceIsTheBoxPerimeterAndItsNumber) {
  grinnell::device::Device d;
  const BoxPlace place{12, PixelRect{40, 20, 72, 50}};  // 32 x 30 pixels of a 100 x 80 image
  d.execute(boxOutlineWords(place, 80, DeviceLayout::Default));
  EXPECT_EQ(d.counters().totalEvents(), 0u);
  const int left = 40, right = 71, bottom = 80 - 50, top = 79 - 20;
  std::set<std::pair<int, int>> perimeter, inside;
  for (int x = left; x <= right; ++x) perimeter.insert({x, bottom}), perimeter.insert({x, top});
  for (int y = bottom; y <= top; ++y) perimeter.insert({left, y}), perimeter.insert({right, y});
  EXPECT_EQ(perimeter.size(), std::size_t(2 * 32 + 2 * 30 - 4));
  const auto on = overlayPixels(d);
  for (const auto& p : perimeter) EXPECT_TRUE(on.count(p)) << p.first << ", " << p.second;
  // Everything else set lies in the number's two 7 x 9 cells: x 42..55, lines 49..57.
  std::size_t digits = 0;
  for (const auto& p : on) {
    if (perimeter.count(p)) continue;
    EXPECT_GE(p.first, 42);
    EXPECT_LE(p.first, 55);
    EXPECT_GE(p.second, top - 10);
    EXPECT_LE(p.second, top - 2);
    ++digits;
  }
  // The glyphs of '1' and '2' from the device's own font.
  std::size_t glyphPixels = 0;
  for (char c : std::string("12")) {
    bool inSet = false;
    const unsigned cell = grinnell::device::characterCell(unsigned(c), inSet);
    for (int row = 0; row < grinnell::device::CELL_HEIGHT; ++row) {
      for (int col = 0; col < grinnell::device::CELL_WIDTH; ++col) {
        glyphPixels += grinnell::device::glyphPixel(cell, col, row) ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(digits, glyphPixels);
}

// A legend through the device: the backing holds the background's index in every image channel,
// each swatch its entry's index, each label the device's glyphs on the overlay beside its
// swatch; nothing outside the legend's rectangle changes.
TEST(BoxOverlay, LegendSwatchesInImageMemoryLabelsOnTheOverlay) {
  grinnell::device::Device d;
  const std::vector<LegendEntry> legend = {
      {0, "LIT (DL 0)"}, {1, "PENUMBRA"}, {2, "UMBRA (DL 10)"}, {255, "NOTHING"}};
  const int width = 200, height = 100;  // the image's top row is device line 99
  d.execute(legendWords(legend, width, height, DeviceLayout::Default));
  EXPECT_EQ(d.counters().totalEvents(), 0u);
  const PixelRect r = legendRect(legend, width, height);
  EXPECT_EQ(r.x0, 2);
  EXPECT_EQ(r.y0, 2);
  EXPECT_EQ(r.x1, 2 + 16 + 7 * 13 + 3);
  EXPECT_EQ(r.y1, 2 + 11 * 4 + 3);
  auto inside = [&](int x, int line) {
    const int y = height - 1 - line;
    return x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1;
  };
  for (int line = 0; line < 512; ++line) {
    for (int x = 0; x < 512; ++x) {
      if (inside(x, line)) continue;
      for (int ch = 0; ch < 4; ++ch)
        ASSERT_EQ(d.memory().pixel(ch, unsigned(x), unsigned(line)), 0u) << x << ", " << line;
    }
  }
  const int top = height - 3;
  for (std::size_t k = 0; k < legend.size(); ++k) {
    const int bottom = top - 10 - 11 * int(k);
    for (int ch = 0; ch < 3; ++ch) {
      // The swatch: elements 5-13, 9 lines; just beside it, the backing.
      EXPECT_EQ(d.memory().pixel(ch, 5, unsigned(bottom)), legend[k].index) << k;
      EXPECT_EQ(d.memory().pixel(ch, 13, unsigned(bottom + 8)), legend[k].index) << k;
      EXPECT_EQ(d.memory().pixel(ch, 14, unsigned(bottom)), 255u) << k;
      EXPECT_EQ(d.memory().pixel(ch, 4, unsigned(bottom + 4)), 255u) << k;
    }
    // The label's glyphs from element 18 on, in cells 7 wide.
    for (std::size_t i = 0; i < legend[k].label.size(); ++i) {
      bool inSet = false;
      const unsigned cell = grinnell::device::characterCell(unsigned(legend[k].label[i]), inSet);
      EXPECT_TRUE(inSet);
      for (int row = 0; row < grinnell::device::CELL_HEIGHT; ++row) {
        for (int col = 0; col < grinnell::device::CELL_WIDTH; ++col) {
          const unsigned x = unsigned(18 + 7 * int(i) + col), line = unsigned(bottom + row);
          EXPECT_EQ(d.memory().pixel(OVERLAY, x, line) != 0,
                    grinnell::device::glyphPixel(cell, col, row))
              << legend[k].label << " character " << i << " col " << col << " row " << row;
        }
      }
    }
  }
}

// The box outlines are drawn before the legend: inside the legend's rectangle the overlay holds
// the labels' glyphs only, outside it the outlines stay.
TEST(BoxOverlay, TheLegendClearsTheOutlinesUnderIt) {
  grinnell::device::Device d;
  const std::vector<LegendEntry> legend = {{0, "LIT (DL 0)"}, {1, "PENUMBRA"}, {255, "NOTHING"}};
  const int width = 200, height = 100;
  // A vertical line through the swatches' left margin and one through the labels, both the
  // whole height of the image, as box outlines would be.
  d.execute(segmentWords({{4, 0, 4, height - 1}, {60, 0, 60, height - 1}}, DeviceLayout::Default));
  d.execute(legendWords(legend, width, height, DeviceLayout::Default));
  EXPECT_EQ(d.counters().totalEvents(), 0u);
  const PixelRect r = legendRect(legend, width, height);
  const int top = height - 3;
  for (int line = 0; line < height; ++line) {
    const int y = height - 1 - line;
    const bool inside = y >= r.y0 && y < r.y1;
    EXPECT_EQ(d.memory().pixel(OVERLAY, 4, unsigned(line)) != 0, !inside) << "line " << line;
    // Element 60 is in the sixth character cell of a label: inside the rectangle only the glyph
    // of that character, if the label has one there, and nothing between the labels' cells.
    if (!inside) {
      EXPECT_NE(d.memory().pixel(OVERLAY, 60, unsigned(line)), 0u) << "line " << line;
      continue;
    }
    bool glyph = false;
    for (std::size_t k = 0; k < legend.size(); ++k) {
      const int bottom = top - 10 - 11 * int(k);
      const std::size_t i = (60 - 18) / 7;
      if (line < bottom || line >= bottom + grinnell::device::CELL_HEIGHT ||
          i >= legend[k].label.size())
        continue;
      bool inSet = false;
      const unsigned cell = grinnell::device::characterCell(unsigned(legend[k].label[i]), inSet);
      glyph = grinnell::device::glyphPixel(cell, (60 - 18) % 7, line - bottom);
    }
    EXPECT_EQ(d.memory().pixel(OVERLAY, 60, unsigned(line)) != 0, glyph) << "line " << line;
  }
}

TEST(BoxOverlay, NumbersOnlyWhereTheyFit) {
  EXPECT_TRUE(boxNumberFits(9, 10, 12));
  EXPECT_FALSE(boxNumberFits(9, 9, 12));
  EXPECT_FALSE(boxNumberFits(9, 10, 11));
  EXPECT_TRUE(boxNumberFits(63, 17, 12));
  EXPECT_FALSE(boxNumberFits(100, 23, 64));
  // An 8 x 8 box: only the 14 outline words.
  EXPECT_EQ(boxOutlineWords(BoxPlace{3, PixelRect{8, 0, 16, 8}}, 64, DeviceLayout::Default).size(),
            14u);
}

TEST(BoxOverlay, SegmentsAreVectors) {
  grinnell::device::Device d;
  const std::vector<DeviceSegment> segs = {{10, 20, 30, 20}, {5, 5, 5, 0}};
  const std::vector<Word> w = segmentWords(segs, DeviceLayout::Default);
  ASSERT_EQ(w.size(), 4u + 4u * 2u);
  EXPECT_EQ(w[4], Word(044012));   // LEA 10
  EXPECT_EQ(w[5], Word(064024));   // LLA 20
  EXPECT_EQ(w[6], Word(050024));   // LEB 20
  EXPECT_EQ(w[7], Word(072000));   // LLB W 0
  EXPECT_EQ(w[10], Word(050000));  // LEB 0
  EXPECT_EQ(w[11], Word(072773));  // LLB W -5
  d.execute(w);
  std::set<std::pair<int, int>> want;
  for (int x = 10; x <= 30; ++x) want.insert({x, 20});
  for (int y = 0; y <= 5; ++y) want.insert({5, y});
  EXPECT_EQ(overlayPixels(d), want);
  EXPECT_TRUE(segmentWords({}, DeviceLayout::Default).empty());
}

TEST(Wireframe, ClipToImage) {
  glm::dvec2 a{-10, 5}, b{20, 5};
  ASSERT_TRUE(clipToImage(a, b, 10, 10));
  EXPECT_DOUBLE_EQ(a.x, 0.0);
  EXPECT_DOUBLE_EQ(b.x, 10.0);
  EXPECT_DOUBLE_EQ(a.y, 5.0);
  glm::dvec2 c{-5, -5}, e{15, 15};
  ASSERT_TRUE(clipToImage(c, e, 10, 10));
  EXPECT_DOUBLE_EQ(c.x, 0.0);
  EXPECT_DOUBLE_EQ(c.y, 0.0);
  EXPECT_DOUBLE_EQ(e.x, 10.0);
  EXPECT_DOUBLE_EQ(e.y, 10.0);
  glm::dvec2 f{-5, 2}, g{-1, 8};
  EXPECT_FALSE(clipToImage(f, g, 10, 10));
  glm::dvec2 h{3, 12}, i{7, 12};
  EXPECT_FALSE(clipToImage(h, i, 10, 10));
}

TEST(Wireframe, DevicePointsFlipTheRows) {
  // Image (0.5, 0.5) is element 0 of the top line; the far corner is element 9, line 0.
  const DeviceSegment s = toDevice({0.5, 0.5}, {10.0, 10.0}, 10, 10);
  EXPECT_EQ(s, (DeviceSegment{0, 9, 9, 0}));
}

TEST(Wireframe, ACubeInViewHasTwelveEdges) {
  std::string error;
  const auto camera = Camera::make({0, -6, 0}, {0, 0, 0}, {0, 0, 1}, 60.0, 0.01, 64, 64, error);
  ASSERT_TRUE(camera) << error;
  const ConvexSolid cube = ConvexSolid::box({-1, -1, -1}, {1, 1, 1}, 0);
  const std::vector<DeviceSegment> segs = solidWireframe(cube, *camera, 64, 64);
  EXPECT_EQ(segs.size(), 12u);
  for (const DeviceSegment& s : segs) {
    for (int v : {s.x0, s.y0, s.x1, s.y1}) {
      EXPECT_GE(v, 0);
      EXPECT_LT(v, 64);
    }
  }
  // Behind the eye: nothing; the point marker too.
  const ConvexSolid behind = ConvexSolid::box({-1, -9, -1}, {1, -7, 1}, 0);
  EXPECT_TRUE(solidWireframe(behind, *camera, 64, 64).empty());
  EXPECT_TRUE(pointMarker({0, -8, 0}, *camera, 64, 64).empty());
  // The centre of the view: a cross at the image centre, element 32, line 31.
  const auto cross = pointMarker({0, 0, 0}, *camera, 64, 64, 3);
  ASSERT_EQ(cross.size(), 2u);
  EXPECT_EQ(cross[0], (DeviceSegment{29, 31, 35, 31}));
  EXPECT_EQ(cross[1], (DeviceSegment{32, 28, 32, 34}));
}

TEST(Wireframe, AnEdgeThroughTheNearPlaneIsCut) {
  std::string error;
  const auto camera = Camera::make({0, 0, 0}, {0, 1, 0}, {0, 0, 1}, 90.0, 0.5, 64, 64, error);
  ASSERT_TRUE(camera) << error;
  // A box from behind the eye to in front of it: its edges along y cross the near plane.
  const ConvexSolid slab = ConvexSolid::box({-0.2, -2, -0.2}, {0.2, 4, 0.2}, 0);
  const std::vector<DeviceSegment> segs = solidWireframe(slab, *camera, 64, 64);
  EXPECT_FALSE(segs.empty());
  EXPECT_LE(segs.size(), 12u);
}

}  // namespace
}  // namespace tempus
