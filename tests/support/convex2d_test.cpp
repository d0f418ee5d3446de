// Convex polygon operations on squares whose overlaps are known by hand.
#include "support/convex2d.h"

#include <algorithm>
#include <stdexcept>

#include <gtest/gtest.h>

namespace tests::support {
namespace {

using glm::dvec2;

Polygon2 square(double x0, double y0, double side) {
  return {dvec2(x0, y0), dvec2(x0 + side, y0), dvec2(x0 + side, y0 + side), dvec2(x0, y0 + side)};
}

TEST(Convex2d, AreaAndHalfPlaneClip) {
  EXPECT_DOUBLE_EQ(signedArea(square(0, 0, 2)), 4.0);
  Polygon2 cw = square(0, 0, 2);
  std::reverse(cw.begin(), cw.end());
  EXPECT_DOUBLE_EQ(signedArea(cw), -4.0);
  // Keep x + y <= 2 of the square [0, 2]^2: half of it.
  EXPECT_DOUBLE_EQ(signedArea(clipHalfPlane(square(0, 0, 2), dvec2(-1, -1), 2)), 2.0);
  EXPECT_TRUE(clipHalfPlane(square(0, 0, 2), dvec2(1, 0), -3).empty());
  EXPECT_DOUBLE_EQ(signedArea(clipHalfPlane(square(0, 0, 2), dvec2(1, 0), 1)), 4.0);
}

TEST(Convex2d, IntersectionAndHull) {
  EXPECT_DOUBLE_EQ(signedArea(intersectConvex(square(0, 0, 2), square(1, 1, 2))), 1.0);
  EXPECT_LT(signedArea(intersectConvex(square(0, 0, 1), square(2, 2, 1))), 1e-300);
  const Polygon2 hull = convexHull({dvec2(0, 0), dvec2(2, 0), dvec2(1, 1), dvec2(2, 2), dvec2(0, 2),
                                    dvec2(1, 0), dvec2(0, 0), dvec2(0.5, 1.5)});
  EXPECT_EQ(hull.size(), 4u);  // the interior, edge and repeated points dropped
  EXPECT_DOUBLE_EQ(signedArea(hull), 4.0);
  EXPECT_EQ(convexHull({dvec2(0, 0), dvec2(1, 1), dvec2(2, 2)}).size(), 2u);
}

// Three unit-area squares: A = [0, 1]^2, B = [0.5, 1.5] x [0, 1], C = [0.5, 1.5] x [0.5, 1.5].
// |A^B| = 0.5, |A^C| = 0.25, |B^C| = 0.5, |A^B^C| = 0.25: union = 3 - 1.25 + 0.25 = 2.
TEST(Convex2d, UnionByInclusionExclusion) {
  const Polygon2 a = square(0, 0, 1);
  const Polygon2 b = {dvec2(0.5, 0), dvec2(1.5, 0), dvec2(1.5, 1), dvec2(0.5, 1)};
  const Polygon2 c = square(0.5, 0.5, 1);
  EXPECT_DOUBLE_EQ(unionArea({a, b, c}), 2.0);
  EXPECT_DOUBLE_EQ(unionArea({a, a, a}), 1.0);
  EXPECT_DOUBLE_EQ(unionArea({a, square(3, 3, 2)}), 5.0);
  EXPECT_DOUBLE_EQ(unionArea({}), 0.0);
  EXPECT_THROW(unionArea(std::vector<Polygon2>(MAX_UNION_POLYGONS + 1, a)), std::invalid_argument);
}

}  // namespace
}  // namespace tests::support
