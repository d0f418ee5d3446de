// The fill rule: polygons that share edges cover every pixel centre of their union exactly once.
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <tempus/raster.h>

namespace tempus {
namespace {

std::vector<int> coverage(const std::vector<std::vector<glm::dvec2>>& polys, const PixelRect& r) {
  std::vector<int> count(std::size_t((r.x1 - r.x0) * (r.y1 - r.y0)), 0);
  for (const auto& p : polys) {
    ScreenPolygon sp;
    if (!makeScreenPolygon(p, DepthPlane{0, 0, 1}, sp)) continue;
    rasterize(sp, r, [&](int x, int y, double) {
      ++count[std::size_t((y - r.y0) * (r.x1 - r.x0) + (x - r.x0))];
    });
  }
  return count;
}

TEST(Raster, SquareSplitOnPixelCentresIsCoveredOnce) {
  // A square whose edges and diagonal pass exactly through pixel centres.
  const glm::dvec2 a{2.5, 2.5}, b{10.5, 2.5}, c{10.5, 10.5}, d{2.5, 10.5};
  const PixelRect r{0, 0, 16, 16};
  const auto count = coverage({{a, b, c}, {a, c, d}}, r);
  const auto whole = coverage({{a, b, c, d}}, r);
  EXPECT_EQ(count, whole);
  int covered = 0;
  for (int v : count) {
    EXPECT_LE(v, 1);
    covered += v;
  }
  // Centres x in {2.5 .. 10.5} on an 8 x 8 square: the rule owns the left and top (lower y)
  // edges, so 8 x 8 centres, not 9 x 9.
  EXPECT_EQ(covered, 64);
}

TEST(Raster, EitherWindingCoversTheSame) {
  const std::vector<glm::dvec2> ccw{{1.2, 1.7}, {9.3, 2.1}, {5.5, 8.8}};
  const std::vector<glm::dvec2> cw{{1.2, 1.7}, {5.5, 8.8}, {9.3, 2.1}};
  const PixelRect r{0, 0, 12, 12};
  EXPECT_EQ(coverage({ccw}, r), coverage({cw}, r));
}

TEST(Raster, RandomFanAroundSharedVerticesHasNoGapsOrOverlaps) {
  // A square split into a fan of triangles around an interior vertex placed on a pixel centre,
  // with rim vertices on pixel centres too: every centre of the square's interior is owned once.
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    std::uniform_int_distribution<int> coord(3, 28);
    const glm::dvec2 centre{coord(rng) + 0.5, coord(rng) + 0.5};
    std::vector<glm::dvec2> rim;
    for (int i = 0; i <= 32; i += 4) rim.push_back({0.5 + i, 0.5});
    for (int i = 4; i <= 32; i += 4) rim.push_back({32.5, 0.5 + i});
    for (int i = 28; i >= 0; i -= 4) rim.push_back({0.5 + i, 32.5});
    for (int i = 28; i >= 4; i -= 4) rim.push_back({0.5, 0.5 + i});
    std::vector<std::vector<glm::dvec2>> fan;
    for (std::size_t i = 0; i < rim.size(); ++i)
      fan.push_back({centre, rim[i], rim[(i + 1) % rim.size()]});
    const PixelRect r{0, 0, 34, 34};
    const auto count = coverage(fan, r);
    const auto whole = coverage({{rim[0], rim[8], rim[16], rim[24]}}, r);
    ASSERT_EQ(count, whole) << "trial " << trial;
  }
}

TEST(Raster, RandomTriangulationsOfARandomQuadAgree) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    // A convex quad with arbitrary (non-grid) vertices, split along either diagonal.
    const glm::dvec2 a{2 + 5 * u(rng), 2 + 5 * u(rng)}, b{20 + 5 * u(rng), 2 + 5 * u(rng)};
    const glm::dvec2 c{20 + 5 * u(rng), 20 + 5 * u(rng)}, d{2 + 5 * u(rng), 20 + 5 * u(rng)};
    const PixelRect r{0, 0, 28, 28};
    const auto whole = coverage({{a, b, c, d}}, r);
    ASSERT_EQ(coverage({{a, b, c}, {a, c, d}}, r), whole);
    ASSERT_EQ(coverage({{a, b, d}, {b, c, d}}, r), whole);
  }
}

TEST(Raster, SpansEqualTheExactTestAtEveryCentre) {
  // The span rasterizer settles each row's ends with the exact test; every other centre it fills
  // must also pass that test, and every centre that passes it must be filled.
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-40.0, 80.0);
  for (int trial = 0; trial < 300; ++trial) {
    // A random convex polygon: the hull of random points, some far off the clip rectangle, some
    // edges nearly horizontal.
    std::vector<glm::dvec2> pts;
    for (int k = 0; k < 6; ++k) pts.push_back({u(rng), u(rng)});
    if (trial % 3 == 0) pts.push_back({pts[0].x + 30.0, pts[0].y + 1e-9});
    std::sort(pts.begin(), pts.end(),
              [](auto a, auto b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    std::vector<glm::dvec2> hull;
    const auto cross = [](glm::dvec2 o, glm::dvec2 a, glm::dvec2 b) {
      return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
    };
    for (int pass = 0; pass < 2; ++pass) {
      const std::size_t start = hull.size();
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const glm::dvec2 p = pass == 0 ? pts[i] : pts[pts.size() - 1 - i];
        while (hull.size() >= start + 2 && cross(hull[hull.size() - 2], hull.back(), p) <= 0)
          hull.pop_back();
        hull.push_back(p);
      }
      hull.pop_back();
    }
    ScreenPolygon sp;
    if (!makeScreenPolygon(hull, DepthPlane{0.1, -0.2, 3.0}, sp)) continue;
    const PixelRect clip{0, 0, 48, 40};
    std::vector<int> filled(48 * 40, 0);
    rasterize(sp, clip, [&](int x, int y, double w) {
      ++filled[std::size_t(y * 48 + x)];
      ASSERT_EQ(w, sp.depth.at(x + 0.5, y + 0.5));
    });
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 48; ++x)
        ASSERT_EQ(filled[std::size_t(y * 48 + x)], ownsCentre(sp, x + 0.5, y + 0.5) ? 1 : 0)
            << "trial " << trial << " pixel " << x << "," << y;
  }
}

// Whether the spans of `v` over `clip` fill exactly the centres the exact test owns.
::testing::AssertionResult spansAreExact(const std::vector<glm::dvec2>& v, const PixelRect& clip) {
  ScreenPolygon sp;
  if (!makeScreenPolygon(v, DepthPlane{0, 0, 1}, sp)) return ::testing::AssertionSuccess();
  const int w = clip.x1 - clip.x0, h = clip.y1 - clip.y0;
  std::vector<int> filled(std::size_t(w * h), 0);
  rasterize(sp, clip, [&](int x, int y, double) {
    ++filled[std::size_t((y - clip.y0) * w + (x - clip.x0))];
  });
  for (int y = clip.y0; y < clip.y1; ++y) {
    for (int x = clip.x0; x < clip.x1; ++x) {
      const int want = ownsCentre(sp, x + 0.5, y + 0.5) ? 1 : 0;
      if (filled[std::size_t((y - clip.y0) * w + (x - clip.x0))] != want)
        return ::testing::AssertionFailure()
               << "pixel " << x << "," << y << (sp.moderate ? " (moderate)" : " (not moderate)")
               << " filled " << filled[std::size_t((y - clip.y0) * w + (x - clip.x0))] << " v "
               << v[0].x << "," << v[0].y << " " << v[1].x << "," << v[1].y << " " << v[2].x << ","
               << v[2].y;
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(Raster, SpansOfFarReachingAndNearlyFlatPolygonsEqualTheExactTest) {
  // Triangles from a vertex near the clip to vertices 1e2 to 1e13 pixels away (past
  // SPAN_ESTIMATE_RANGE too), edges a hair from horizontal whose rows' crossings lie far from
  // their vertices, and clips far from the origin (within the +-1e9 pixels a polygon's bounds
  // keep): the span estimate is coarsest there.
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int moderate = 0, other = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const double ox = trial % 4 == 0 ? 3e8 : trial % 4 == 1 ? -2e8 : 0.0;
    const PixelRect clip{int(ox), int(ox), int(ox) + 40, int(ox) + 32};
    const glm::dvec2 near{ox + 40 * u(rng), ox + 32 * u(rng)};
    std::vector<glm::dvec2> v{near};
    for (int k = 0; k < 2; ++k) {
      const double reach = std::pow(10.0, 2.0 + 11.0 * u(rng));
      const double angle = 6.283185307179586 * u(rng);
      v.push_back({near.x + reach * std::cos(angle), near.y + reach * std::sin(angle)});
    }
    if (trial % 3 == 0) v[1].y = near.y + (u(rng) - 0.5) * 1e-6;    // a nearly horizontal edge
    if (trial % 3 == 0) v[1].y = near.y + (u(rng) - 0.5) * 1e-6;    // a nearly horizontal edge
    if (trial % 5 == 0) v[2] = {std::floor(v[2].x) + 0.5, near.y};  // an exactly horizontal one
    ScreenPolygon sp;
    if (makeScreenPolygon(v, DepthPlane{0, 0, 1}, sp)) (sp.moderate ? moderate : other)++;
    ASSERT_TRUE(spansAreExact(v, clip)) << "trial " << trial;
  }
  EXPECT_GT(moderate, 1000);
  EXPECT_GT(other, 100);
}

TEST(Raster, AnEdgeWhoseSlopeOverflowsIsSettledExactly) {
  // A height of 1e-310 under a width of 40: the slope A / B is not finite, so the polygon is not
  // moderate and its rows' ends are found by the exact test from a divided estimate.
  const std::vector<glm::dvec2> v{{0.25, 0.0}, {40.25, 1e-310}, {20.0, 30.0}};
  ScreenPolygon sp;
  ASSERT_TRUE(makeScreenPolygon(v, DepthPlane{0, 0, 1}, sp));
  EXPECT_FALSE(sp.moderate);
  const PixelRect clip{-4, -4, 48, 36};
  EXPECT_TRUE(spansAreExact(v, clip));
  // A little taller it is moderate, and fills the same centres.
  const std::vector<glm::dvec2> taller{{0.25, 0.0}, {40.25, 1e-12}, {20.0, 30.0}};
  ASSERT_TRUE(makeScreenPolygon(taller, DepthPlane{0, 0, 1}, sp));
  EXPECT_TRUE(sp.moderate);
  EXPECT_TRUE(spansAreExact(taller, clip));
  EXPECT_EQ(coverage({v}, clip), coverage({taller}, clip));
}

TEST(Raster, ClipRectangleLimitsCoverageAndDepthComesFromThePlane) {
  ScreenPolygon sp;
  ASSERT_TRUE(
      makeScreenPolygon({{0, 0}, {100, 0}, {100, 100}, {0, 100}}, DepthPlane{0.5, 0.25, 2.0}, sp));
  int n = 0;
  rasterize(sp, PixelRect{10, 20, 14, 23}, [&](int x, int y, double w) {
    EXPECT_DOUBLE_EQ(w, 0.5 * (x + 0.5) + 0.25 * (y + 0.5) + 2.0);
    ++n;
  });
  EXPECT_EQ(n, 12);
}

TEST(Raster, DegeneratePolygonsAreRejected) {
  ScreenPolygon sp;
  EXPECT_FALSE(makeScreenPolygon({{0, 0}, {5, 5}, {10, 10}}, DepthPlane{}, sp));
  EXPECT_FALSE(makeScreenPolygon({{0, 0}, {5, 5}}, DepthPlane{}, sp));
}

}  // namespace
}  // namespace tempus
