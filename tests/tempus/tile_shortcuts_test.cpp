// The tile shortcuts of step (4) against a direct test of every cell: a tile is called inside only
// when every one of its cells is inside the volume, outside only when none is, whatever the depths
// of its cells within the range given.
#include <array>
#include <random>

#include <gtest/gtest.h>

#include <tempus/shadows.h>
#include <tempus/tile_shortcuts.h>

namespace tempus {
namespace {

// A convex volume over the square [10, 30] x [10, 30] of the screen: one front face on the plane
// `front` and one back face on `back` (inverse depths: larger is nearer), each covering the square.
VolumeOnScreen squareVolume(const DepthPlane& front, const DepthPlane& back) {
  VolumeOnScreen v;
  v.outline = {{1, 0, -10}, {-1, 0, 30}, {0, 1, -10}, {0, -1, 30}};  // a x + b y + c > 0 inside
  const std::vector<glm::dvec2> square{{10, 10}, {30, 10}, {30, 30}, {10, 30}};
  for (const auto& [plane, isFront] : {std::pair{front, true}, std::pair{back, false}}) {
    VolumeFace f;
    f.front = isFront;
    EXPECT_TRUE(makeScreenPolygon(square, plane, f.poly));
    v.faces.push_back(f);
    v.bounds = v.bounds.empty() ? f.poly.bounds : v.bounds;
  }
  return v;
}

// The paper's test for one cell at pixel (x, y) with inverse depth w, as renderShadowFace makes
// it: inside the outline, a front face nearer than it and a back face farther, off both faces.
bool cellInside(const VolumeOnScreen& v, int x, int y, double w) {
  const double px = x + 0.5, py = y + 0.5;
  if (!v.holds(px, py, 0.0)) return false;
  const double tol = SHADOW_DEPTH_TOLERANCE * w;
  return v.faces[0].poly.depth.at(px, py) > w + tol && v.faces[1].poly.depth.at(px, py) < w - tol;
}

std::array<int, 4> corners(const PixelRect& r) { return {r.x0, r.y0, r.x1, r.y1}; }

const VolumeOnScreen flat = squareVolume(DepthPlane{0, 0, 2.0}, DepthPlane{0, 0, 1.0});

TEST(TileShortcuts, TileWithinTheOutlineAndBetweenTheFacesIsInside) {
  const PixelRect r{12, 12, 20, 20};
  EXPECT_EQ(classifyTile(flat, r, 1.4, 1.6), TileClass::Inside);
  EXPECT_TRUE(volumeHoldsRect(flat, r, 1.4, 1.6));
}

TEST(TileShortcuts, TileBeyondOneLineOfTheOutlineIsOutside) {
  const PixelRect r{32, 12, 40, 20};
  EXPECT_EQ(classifyTile(flat, r, 1.4, 1.6), TileClass::Outside);
  EXPECT_FALSE(volumeHoldsRect(flat, r, 1.4, 1.6));
}

TEST(TileShortcuts, TileAcrossTheOutlineIsLeftToTheFaces) {
  const PixelRect r{26, 12, 34, 20};
  EXPECT_EQ(classifyTile(flat, r, 1.4, 1.6), TileClass::Boundary);
  EXPECT_FALSE(volumeHoldsRect(flat, r, 1.4, 1.6));
}

TEST(TileShortcuts, CellsAllInFrontOfTheFrontFaceOrBehindTheBackFaceAreOutside) {
  const PixelRect r{12, 12, 20, 20};
  EXPECT_EQ(classifyTile(flat, r, 2.5, 3.0), TileClass::Outside);  // nearer than the front face
  EXPECT_EQ(classifyTile(flat, r, 0.2, 0.5), TileClass::Outside);  // farther than the back face
  EXPECT_FALSE(volumeHoldsRect(flat, r, 2.5, 3.0));
  EXPECT_FALSE(volumeHoldsRect(flat, r, 0.2, 0.5));
}

TEST(TileShortcuts, CellsOnAFaceCountAsOutside) {
  const PixelRect r{12, 12, 20, 20};
  EXPECT_EQ(classifyTile(flat, r, 2.0, 2.0), TileClass::Outside);
  EXPECT_EQ(classifyTile(flat, r, 1.0, 1.0), TileClass::Outside);
  // A range reaching a face may hold cells inside and cells on it: only the faces can tell.
  EXPECT_EQ(classifyTile(flat, r, 1.5, 2.0), TileClass::Boundary);
  EXPECT_FALSE(volumeHoldsRect(flat, r, 1.5, 2.0));
}

TEST(TileShortcuts, AVolumeWithoutAnOutlineHoldsNothing) {
  VolumeOnScreen v = flat;
  v.outline.clear();
  EXPECT_NE(classifyTile(v, PixelRect{12, 12, 20, 20}, 1.4, 1.6), TileClass::Inside);
  EXPECT_FALSE(volumeHoldsRect(v, PixelRect{12, 12, 20, 20}, 1.4, 1.6));
}

TEST(TileShortcuts, AgreeWithEveryCellOfRandomTilesOnSlopedFaces) {
  // Faces whose depths change across the square, so a tile's corners differ.
  const VolumeOnScreen v = squareVolume(DepthPlane{0.02, 0.01, 1.6}, DepthPlane{-0.01, 0.015, 0.9});
  std::mt19937 rng(19);
  std::uniform_int_distribution<int> corner(0, 40), side(1, 8);
  std::uniform_real_distribution<double> depth(0.5, 2.8);
  int inside = 0, outside = 0, boundary = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const int x0 = corner(rng), y0 = corner(rng);
    const PixelRect r{x0, y0, x0 + side(rng), y0 + side(rng)};
    double wMin = depth(rng), wMax = depth(rng);
    if (wMin > wMax) std::swap(wMin, wMax);
    const TileClass k = classifyTile(v, r, wMin, wMax);
    const bool holds = volumeHoldsRect(v, r, wMin, wMax);
    if (holds) {
      EXPECT_EQ(k, TileClass::Inside);
    }
    (k == TileClass::Inside ? inside : k == TileClass::Outside ? outside : boundary)++;
    for (int y = r.y0; y < r.y1; ++y) {
      for (int x = r.x0; x < r.x1; ++x) {
        for (double w : {wMin, 0.5 * (wMin + wMax), wMax}) {
          const bool in = cellInside(v, x, y, w);
          if (k == TileClass::Inside || holds) {
            ASSERT_TRUE(in) << x << ", " << y << " w " << w;
          }
          if (k == TileClass::Outside) {
            ASSERT_FALSE(in) << x << ", " << y << " w " << w;
          }
        }
      }
    }
  }
  // Every class occurs, so the agreement above is not empty.
  EXPECT_GT(inside, 0);
  EXPECT_GT(outside, 0);
  EXPECT_GT(boundary, 0);
}

TEST(TileShortcuts, TileStatsGiveTheDepthRangesWithoutTheExcludedObject) {
  BufferBox box;
  box.allocate(PixelRect{0, 0, 12, 9}, 1);  // tiles of 8: 2 across, 2 down, the last ones partial
  auto put = [&](int x, int y, int object, double w) {
    box.object[box.index(x, y)] = object;
    box.w[box.index(x, y)] = w;
  };
  put(1, 1, 0, 0.5);
  put(7, 7, 0, 0.25);
  put(9, 2, 1, 0.75);  // tile (1, 0), object 1
  put(11, 8, 0, 2.0);  // tile (1, 1)
  const TileStats t = tileStats(box, 1);
  ASSERT_EQ(t.across, 2);
  ASSERT_EQ(t.down, 2);
  EXPECT_EQ(t.wMin[0], 0.25);
  EXPECT_EQ(t.wMax[0], 0.5);
  EXPECT_GT(t.wMin[1], t.wMax[1]);  // only the excluded object: no surface cell
  EXPECT_GT(t.wMin[2], t.wMax[2]);  // nothing tiled
  EXPECT_EQ(t.wMin[3], 2.0);
  EXPECT_EQ(t.boxMin, 0.25);
  EXPECT_EQ(t.boxMax, 2.0);
  EXPECT_EQ(tileStats(box, -1).wMax[1], 0.75);
  EXPECT_EQ(corners(t.rect(box, 1, 1)), (std::array{8, 8, 12, 9}));
}

TEST(TileShortcuts, ChosenBandsRunFromEachRowsFirstChosenTileToItsLast) {
  BufferBox box;
  box.allocate(PixelRect{4, 4, 36, 28}, 1);  // 4 x 3 tiles
  TileStats t = tileStats(box, -1);
  ASSERT_EQ(t.across, 4);
  ASSERT_EQ(t.down, 3);
  t.chosen = {0, 1, 0, 1,  //
              0, 0, 0, 0,  //
              1, 0, 0, 0};
  std::vector<PixelRect> bands{PixelRect{0, 0, 1, 1}};  // replaced, not added to
  chosenBands(box, t, bands);
  ASSERT_EQ(bands.size(), 2u);
  EXPECT_EQ(corners(bands[0]), (std::array{12, 4, 36, 12}));
  EXPECT_EQ(corners(bands[1]), (std::array{4, 20, 12, 28}));
}

}  // namespace
}  // namespace tempus
