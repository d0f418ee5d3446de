// Shadow-face planes of a unit cube, whose silhouettes and planes follow by hand.
#include "support/shadow_planes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "surfsup/primitives.h"

namespace tests::support {
namespace {

using glm::dvec3;

// The unit cube [-0.5, 0.5]^3.
const surfsup::Polyhedron CUBE = surfsup::primitives::box(1, 1, 1);

int faceWithNormal(const surfsup::Polyhedron& p, const dvec3& n) {
  for (std::size_t f = 0; f < p.faces.size(); ++f) {
    if (glm::length(p.faceNormal(f) - n) < 1e-12) return int(f);
  }
  return -1;
}

int litCount(const ShadowPlanes& s) { return int(std::count(s.lit.begin(), s.lit.end(), true)); }

bool hasPlane(const ShadowPlanes& s, const dvec3& n, double offset) {
  for (const Plane& p : s.planes) {
    if (glm::length(p.normal - n) < 1e-12 && std::abs(p.offset - offset) < 1e-12) return true;
  }
  return false;
}

// From p = (0, 0, 3) only the top is lit; its four edges are the silhouette. The plane through p
// and the top edge x = 0.5, z = 0.5 is 5x + z = 3 (through (0, 3) and (0.5, 0.5) in xz), so
// normal (5, 0, 1)/sqrt(26), offset -3/sqrt(26), pointing away from the cube.
TEST(ShadowPlanes, CubeFromAPointAbove) {
  const dvec3 p(0, 0, 3);
  const ShadowPlanes s = shadowPlanes(CUBE, p);
  const int top = faceWithNormal(CUBE, dvec3(0, 0, 1));
  ASSERT_GE(top, 0);
  EXPECT_EQ(litCount(s), 1);
  EXPECT_TRUE(s.lit[std::size_t(top)]);
  ASSERT_EQ(s.silhouette.size(), 4u);
  ASSERT_EQ(s.planes.size(), 4u);
  const double r = std::sqrt(26.0);
  EXPECT_TRUE(hasPlane(s, dvec3(5, 0, 1) / r, -3 / r));
  EXPECT_TRUE(hasPlane(s, dvec3(-5, 0, 1) / r, -3 / r));
  EXPECT_TRUE(hasPlane(s, dvec3(0, 5, 1) / r, -3 / r));
  EXPECT_TRUE(hasPlane(s, dvec3(0, -5, 1) / r, -3 / r));
  for (std::size_t i = 0; i < s.silhouette.size(); ++i) {
    const SilhouetteEdge& e = s.silhouette[i];
    EXPECT_EQ(e.litFace, top);
    EXPECT_NE(e.darkFace, top);
    EXPECT_DOUBLE_EQ(e.pa.z, 0.5);
    EXPECT_DOUBLE_EQ(e.pb.z, 0.5);
    EXPECT_NEAR(s.planes[i].distance(p), 0.0, 1e-15);
    EXPECT_NEAR(s.planes[i].distance(e.pa), 0.0, 1e-15);
    EXPECT_NEAR(s.planes[i].distance(e.pb), 0.0, 1e-15);
    EXPECT_LT(s.planes[i].distance(dvec3(0.0)), 0.0);
    // The lit face walks a -> b: with the top seen from above, counter-clockwise.
    const dvec3 mid = 0.5 * (e.pa + e.pb);
    EXPECT_GT(glm::cross(e.pb - e.pa, -mid).z, 0.0);
  }
}

// On the floor z = -0.5 the shadow's edge is at x = 0.5 * 3.5 / 2.5 = 0.7; a point dx beyond it
// is 5 dx / sqrt(26) from the plane 5x + z = 3.
TEST(ShadowPlanes, DistanceToThePlanes) {
  const ShadowPlanes s = shadowPlanes(CUBE, dvec3(0, 0, 3));
  const double r = std::sqrt(26.0);
  EXPECT_NEAR(distanceToNearestPlane(dvec3(0.7, 0, -0.5), s.planes), 0.0, 1e-15);
  EXPECT_NEAR(distanceToNearestPlane(dvec3(0.7 + 0.01, 0, -0.5), s.planes), 0.05 / r, 1e-15);
  // (3, 0, -0.5) is 3.5/sqrt(26) from the planes 5y + z = 3 and -5y + z = 3, but their side faces
  // stay within |x| <= 0.7 at that height; the nearest side face proper is the one of 5x + z = 3,
  // 11.5/sqrt(26) away (its foot (0.788, 0, -0.942) lies on it).
  const dvec3 far(3, 0, -0.5);
  EXPECT_NEAR(distanceToNearestPlane(far, s.planes), 3.5 / r, 1e-14);
  EXPECT_NEAR(distanceToNearestSideFace(far, s), 11.5 / r, 1e-14);
  // A point on the plane 5x + z = 3 but above the source, (-0.2, 0, 4), is on no side face; the
  // nearest is the top edge x = -0.5 at (-0.5, 0, 0.5), sqrt(0.09 + 12.25) away.
  EXPECT_NEAR(distanceToNearestPlane(dvec3(-0.2, 0, 4), s.planes), 0.0, 1e-15);
  EXPECT_NEAR(distanceToNearestSideFace(dvec3(-0.2, 0, 4), s), std::sqrt(12.34), 1e-14);
  EXPECT_EQ(distanceToNearestPlane(far, {}), INFINITY);
}

// Rays straight down: the sides are edge-on (N.L = 0) and count as dark, so the silhouette is
// the top's four edges and the planes are the side planes x = +-0.5, y = +-0.5.
TEST(ShadowPlanes, CubeUnderRaysStraightDown) {
  const ShadowPlanes s = shadowPlanesAtInfinity(CUBE, dvec3(0, 0, -2));
  EXPECT_TRUE(s.atInfinity);
  EXPECT_EQ(litCount(s), 1);
  ASSERT_EQ(s.planes.size(), 4u);
  EXPECT_TRUE(hasPlane(s, dvec3(1, 0, 0), -0.5));
  EXPECT_TRUE(hasPlane(s, dvec3(-1, 0, 0), -0.5));
  EXPECT_TRUE(hasPlane(s, dvec3(0, 1, 0), -0.5));
  EXPECT_TRUE(hasPlane(s, dvec3(0, -1, 0), -0.5));
  EXPECT_NEAR(distanceToNearestPlane(dvec3(0.7, 0.1, -3), s.planes), 0.2, 1e-15);
  // Beneath the cube the side faces are 0.4 away; above it, only the top edges are near.
  EXPECT_NEAR(distanceToNearestSideFace(dvec3(0.1, 0, -3), s), 0.4, 1e-15);
  EXPECT_NEAR(distanceToNearestSideFace(dvec3(0.5, 0, 2.5), s), 2.0, 1e-15);
}

// Rays along (1, 0, -1): the top and the -x face are lit, the +-y faces are edge-on and dark;
// six silhouette edges: top with +x, +y, -y, and -x with +y, -y and the bottom.
TEST(ShadowPlanes, CubeUnderSlantedRays) {
  const ShadowPlanes s = shadowPlanesAtInfinity(CUBE, dvec3(1, 0, -1));
  EXPECT_EQ(litCount(s), 2);
  ASSERT_EQ(s.silhouette.size(), 6u);
  const double h = std::sqrt(0.5);
  // The top edge at x = 0.5 with the rays: the plane x + z = 1; the -x face's bottom edge at
  // x = -0.5, z = -0.5: the plane -x - z = 1. The y-planes are y = +-0.5, twice each.
  EXPECT_TRUE(hasPlane(s, dvec3(h, 0, h), -h));
  EXPECT_TRUE(hasPlane(s, dvec3(-h, 0, -h), -h));
  EXPECT_EQ(
      std::count_if(s.planes.begin(), s.planes.end(),
                    [](const Plane& p) { return std::abs(std::abs(p.normal.y) - 1.0) < 1e-15; }),
      4);
  for (const Plane& p : s.planes) EXPECT_NEAR(glm::dot(p.normal, s.source), 0.0, 1e-15);
}

// From the corner direction (2, 2, 2) three faces are lit and the silhouette is a hexagon.
TEST(ShadowPlanes, CubeFromACorner) {
  const dvec3 p(2, 2, 2);
  const ShadowPlanes s = shadowPlanes(CUBE, p);
  EXPECT_EQ(litCount(s), 3);
  ASSERT_EQ(s.silhouette.size(), 6u);
  for (const Plane& plane : s.planes) {
    EXPECT_NEAR(plane.distance(p), 0.0, 1e-14);
    for (const dvec3& v : CUBE.vertices) EXPECT_LE(plane.distance(v), 1e-14);  // supporting
  }
}

TEST(ShadowPlanes, RefusesSourcesInsideAndOpenCasters) {
  EXPECT_THROW(shadowPlanes(CUBE, dvec3(0.1, 0.2, 0.3)), std::invalid_argument);
  EXPECT_THROW(shadowPlanes(CUBE, dvec3(0.1, 0.2, 0.5)), std::invalid_argument);  // on the top
  EXPECT_THROW(shadowPlanes(surfsup::primitives::rectangle(1, 1), dvec3(0, 0, 1)),
               std::invalid_argument);
  EXPECT_THROW(shadowPlanesAtInfinity(CUBE, dvec3(0.0)), std::invalid_argument);
}

}  // namespace
}  // namespace tests::support
