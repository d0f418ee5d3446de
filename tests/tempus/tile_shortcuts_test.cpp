// The tile shortcuts of step (4) against a direct test of every cell: a tile is called inside only
// when every one of its cells is inside the volume, outside only when none is, whatever the depths
// of its cells within the range given.
#include <array>
#include <cmath>
#include <limits>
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

// The reference the box-wide classifier must agree with exactly is the library's one-tile test,
// classifyTile, corner by corner (the whole-box test still uses it); the cell-by-cell depth ranges
// below are the reference of the four-wide ones.
TileStats scalarTileStats(const BufferBox& box, int exclude) {
  TileStats t;
  t.across = (box.width() + TILE - 1) / TILE;
  t.down = (box.height() + TILE - 1) / TILE;
  t.wMin.assign(std::size_t(t.across * t.down), INFINITY);
  t.wMax.assign(std::size_t(t.across * t.down), 0.0);
  // The box's range straight from its cells, not from the tiles' ranges as tileStats forms it.
  t.boxMin = INFINITY;
  t.boxMax = 0.0;
  for (int y = box.rect.y0; y < box.rect.y1; ++y) {
    for (int x = box.rect.x0; x < box.rect.x1; ++x) {
      const std::size_t i = box.index(x, y);
      if (box.object[i] < 0 || box.object[i] == exclude) continue;
      const std::size_t k = std::size_t(((y - box.rect.y0) >> TILE_SHIFT) * t.across +
                                        ((x - box.rect.x0) >> TILE_SHIFT));
      t.wMin[k] = std::min(t.wMin[k], box.w[i]);
      t.wMax[k] = std::max(t.wMax[k], box.w[i]);
      t.boxMin = std::min(t.boxMin, box.w[i]);
      t.boxMax = std::max(t.boxMax, box.w[i]);
    }
  }
  return t;
}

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

// Random volumes over random boxes (any width and height, so edge tiles narrower than 8), with
// outline lines and depth planes built to land exactly on the margins and tolerances at tile
// corners, faces whose bounds end exactly on tile edges or are empty: the box-wide classifier
// gives every tile the one-tile answer.
TEST(TileShortcuts, TheBoxWideClassifierGivesEveryTileTheOneTileAnswer) {
  std::mt19937 rng(25);
  const auto uniform = [&](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  };
  const auto integer = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  int counts[3] = {0, 0, 0};
  for (int trial = 0; trial < 3000; ++trial) {
    BufferBox box;
    const int x0 = integer(-20, 20), y0 = integer(-20, 20);
    box.rect = PixelRect{x0, y0, x0 + integer(1, 41), y0 + integer(1, 41)};
    const int across = (box.width() + TILE - 1) / TILE, down = (box.height() + TILE - 1) / TILE;
    TileStats t;
    t.across = across;
    t.down = down;
    t.wMin.assign(std::size_t(across * down), 0.0);
    // A corner centre of some tile, for values placed exactly on it.
    const auto cornerX = [&] {
      const int tx = integer(0, across - 1);
      return integer(0, 1) ? box.rect.x0 + tx * TILE + 0.5
                           : std::min(box.rect.x1, box.rect.x0 + (tx + 1) * TILE) - 0.5;
    };
    const auto cornerY = [&] {
      const int ty = integer(0, down - 1);
      return integer(0, 1) ? box.rect.y0 + ty * TILE + 0.5
                           : std::min(box.rect.y1, box.rect.y0 + (ty + 1) * TILE) - 0.5;
    };
    const double wMid = uniform(0.5, 2.0);
    VolumeOnScreen vol;
    for (int n = integer(0, 6); n > 0; --n) {
      const double a = integer(0, 3) ? uniform(-1, 1) : double(integer(-1, 1));
      const double b = integer(0, 3) ? uniform(-1, 1) : double(integer(-1, 1)) * 0.5;
      double c;
      switch (integer(0, 3)) {
        case 0: c = uniform(-60, 60); break;
        case 1: c = -(a * cornerX() + b * cornerY()); break;  // 0 at a corner, or nearly
        default: {
          // Exactly the margin, above or below, at a corner when the lane's rounding allows.
          const double px = cornerX(), py = cornerY(), m = integer(0, 1) ? 1e-6 : -1e-6;
          c = m - (a * px + b * py);
          if (integer(0, 1)) c = std::nextafter(c, integer(0, 1) ? INFINITY : -INFINITY);
          break;
        }
      }
      if (integer(0, 9) == 0) vol.outline.push_back({0, 0, integer(0, 1) ? 1e-6 : -1e-6});
      vol.outline.push_back({a, b, c});
    }
    if (integer(0, 19) == 0) {
      // More lines than the classifier keeps strips for (64): ones that every centre is well
      // inside first, so those drawn come after the 64th.
      vol.outline.insert(vol.outline.begin(), 64, glm::dvec3{0, 0, 1});
    }
    for (int n = integer(0, 6); n > 0; --n) {
      VolumeFace f;
      f.front = integer(0, 1) != 0;
      const int bx0 = box.rect.x0 + integer(-10, 45), by0 = box.rect.y0 + integer(-10, 45);
      // Ends on tile edges half the time; empty now and then.
      const int bx1 = integer(0, 1) ? bx0 + integer(-2, 30) : box.rect.x0 + TILE * integer(0, 6);
      const int by1 = integer(0, 1) ? by0 + integer(-2, 30) : box.rect.y0 + TILE * integer(0, 6);
      f.poly.bounds = PixelRect{bx0, by0, bx1, by1};
      if (integer(0, 3) == 0)
        f.poly.bounds = PixelRect{-1000000000, -1000000000, 1000000000, 1000000000};
      if (integer(0, 2) == 0) {
        f.poly.depth = DepthPlane{0, 0, wMid + uniform(-0.2, 0.2)};
      } else {
        f.poly.depth =
            DepthPlane{uniform(-0.02, 0.02), uniform(-0.02, 0.02), wMid + uniform(-0.6, 0.6)};
      }
      vol.faces.push_back(f);
    }
    if (integer(0, 2) == 0) {
      // A face with no pixels, at a depth that would change the answer if it counted.
      VolumeFace f;
      f.front = integer(0, 1) != 0;
      const int bx = box.rect.x0 + integer(0, 40), by = box.rect.y0 + integer(0, 40);
      f.poly.bounds = integer(0, 1) ? PixelRect{bx, by - 50, bx - integer(0, 1), by + 50}
                                    : PixelRect{bx - 50, by, bx + 50, by - integer(0, 1)};
      f.poly.depth = DepthPlane{0, 0, f.front ? 100.0 : 0.0};
      vol.faces.insert(vol.faces.begin() + integer(0, int(vol.faces.size())), f);
    }
    const int tx0 = integer(0, across - 1), ty0 = integer(0, down - 1);
    const int tx1 = integer(tx0 + 1, across), ty1 = integer(ty0 + 1, down);
    TileClassifier classifier;
    classifier.prepare(vol, box, tx0, ty0, tx1, ty1);
    for (int ty = ty0; ty < ty1; ++ty) {
      for (int tx = tx0; tx < tx1; ++tx) {
        const PixelRect r = t.rect(box, tx, ty);
        double wMin = wMid + uniform(-0.7, 0.7), wMax = wMid + uniform(-0.7, 0.7);
        if (wMin > wMax) std::swap(wMin, wMax);
        if (!vol.faces.empty() && integer(0, 3) == 0) {
          // A range whose tolerance lands exactly on a face's constant depth.
          const DepthPlane& d =
              vol.faces[std::size_t(integer(0, int(vol.faces.size()) - 1))].poly.depth;
          if (d.a == 0 && d.b == 0) {
            const double w = d.c / (1 + SHADOW_DEPTH_TOLERANCE);
            for (double v : {std::nextafter(w, 0.0), w, std::nextafter(w, 10.0)}) {
              if (v + SHADOW_DEPTH_TOLERANCE * v == d.c) (integer(0, 1) ? wMin : wMax) = v;
            }
            if (wMin > wMax) std::swap(wMin, wMax);
          }
        }
        const TileClass want = classifyTile(vol, r, wMin, wMax);
        ASSERT_EQ(classifier.classify(tx, ty, wMin, wMax), want)
            << "trial " << trial << " tile " << tx << ", " << ty;
        ASSERT_EQ(classifyTile(vol, r, wMin, wMax), want);
        ++counts[int(want)];
      }
    }
  }
  // Every answer occurs, so the agreement is not empty.
  for (int c : counts) EXPECT_GT(c, 100);
}

// The four-wide depth ranges against the cell-by-cell ones, over boxes of every width from 1 to
// 21 (whole groups of four, a part group, partial tiles), with cells off the surface, cells of the
// excluded object and NaN depths passed over.
TEST(TileShortcuts, TileStatsByFourAgreeWithTheCellByCellRanges) {
  std::mt19937 rng(4);
  std::uniform_int_distribution<int> objectOf(-1, 2);
  std::uniform_real_distribution<double> depth(0.1, 3.0);
  for (int width = 1; width <= 21; ++width) {
    for (int height : {1, 7, 9, 17}) {
      BufferBox box;
      box.allocate(PixelRect{3, -5, 3 + width, -5 + height}, 1);
      for (std::size_t i = 0; i < box.cells(); ++i) {
        box.object[i] = objectOf(rng);
        box.w[i] = objectOf(rng) == 2 && objectOf(rng) == 2
                       ? std::numeric_limits<double>::quiet_NaN()
                       : depth(rng);
      }
      for (int exclude : {-1, 0, 1}) {
        const TileStats want = scalarTileStats(box, exclude), got = tileStats(box, exclude);
        ASSERT_EQ(got.across, want.across);
        ASSERT_EQ(got.down, want.down);
        EXPECT_EQ(got.wMin, want.wMin) << width << " x " << height << " without " << exclude;
        EXPECT_EQ(got.wMax, want.wMax) << width << " x " << height << " without " << exclude;
        EXPECT_EQ(got.boxMin, want.boxMin);
        EXPECT_EQ(got.boxMax, want.boxMax);
        EXPECT_EQ(got.chosen, std::vector<std::uint8_t>(want.wMin.size(), 0));
      }
    }
  }
}

}  // namespace
}  // namespace tempus
