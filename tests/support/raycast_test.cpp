// The ray caster against hand-placed polygons whose crossings are known exactly.
#include "support/raycast.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "surfsup/primitives.h"

namespace tests::support {
namespace {

using glm::dvec3;

surfsup::Polyhedron moved(surfsup::Polyhedron p, const dvec3& by) {
  for (dvec3& v : p.vertices) v += by;
  return p;
}

// A triangle in z = 0 with legs 2 along x and y; its hypotenuse is x + y = 2.
const std::vector<Polygon> TRIANGLE{{{dvec3(0, 0, 0), dvec3(2, 0, 0), dvec3(0, 2, 0)}}};
// The unit square [0, 1]^2 at z = 2.
const std::vector<Polygon> QUAD{{{dvec3(0, 0, 2), dvec3(1, 0, 2), dvec3(1, 1, 2), dvec3(0, 1, 2)}}};
// An L in z = 0: the square [0, 2]^2 without its corner [1, 2]^2.
const Polygon L_SHAPE{{dvec3(0, 0, 0), dvec3(2, 0, 0), dvec3(2, 1, 0), dvec3(1, 1, 0),
                       dvec3(1, 2, 0), dvec3(0, 2, 0)}};

// A vertical segment through (x, y) from z = -1 to z = 1.
bool throughZ0(double x, double y, const std::vector<Polygon>& casters) {
  return segmentBlocked(dvec3(x, y, -1), dvec3(x, y, 1), casters);
}

TEST(RayCast, TriangleInteriorBlocks) {
  EXPECT_TRUE(throughZ0(0.5, 0.5, TRIANGLE));
  // A slanted segment from (0.5, 0.5, -1) to (1.4, 1.4, 1) crosses z = 0 at (0.95, 0.95).
  EXPECT_TRUE(segmentBlocked(dvec3(0.5, 0.5, -1), dvec3(1.4, 1.4, 1), TRIANGLE));
  // ... and to (1.6, 1.6, 1) at (1.05, 1.05), beyond the hypotenuse.
  EXPECT_FALSE(segmentBlocked(dvec3(0.5, 0.5, -1), dvec3(1.6, 1.6, 1), TRIANGLE));
}

TEST(RayCast, EdgeAndVertexGrazesDoNotBlock) {
  // Crossing at (1, 1), on the hypotenuse.
  EXPECT_FALSE(segmentBlocked(dvec3(0.5, 0.5, -1), dvec3(1.5, 1.5, 1), TRIANGLE));
  EXPECT_FALSE(throughZ0(1.0, 0.0, TRIANGLE));                                // on the leg y = 0
  EXPECT_FALSE(segmentBlocked(dvec3(-1, -1, -1), dvec3(1, 1, 1), TRIANGLE));  // the vertex (0, 0)
  EXPECT_FALSE(throughZ0(2.0, 0.0, TRIANGLE));                                // the vertex (2, 0)
  EXPECT_FALSE(throughZ0(3.0, 3.0, TRIANGLE));                                // clear outside
}

TEST(RayCast, QuadToleranceBand) {
  // The segment ends at z = 0 and z = 5, so eps = 1e-9 * max(extent, 5) = 5e-9 here (the
  // square's extent is 2, its largest coordinate).
  const auto through = [](double x) {
    return segmentBlocked(dvec3(x, 0.5, 0), dvec3(x, 0.5, 5), QUAD);
  };
  EXPECT_TRUE(through(0.5));
  EXPECT_FALSE(through(1.0));          // on the edge x = 1
  EXPECT_FALSE(through(1.0 - 1e-10));  // inside by less than eps: grazing
  EXPECT_FALSE(through(1.0 + 1e-10));
  EXPECT_TRUE(through(1.0 - 1e-7));  // inside by more than eps
  EXPECT_FALSE(through(1.0 + 1e-7));
  EXPECT_FALSE(segmentBlocked(dvec3(1, 1, 0), dvec3(1, 1, 5), QUAD));  // the corner
}

TEST(RayCast, NonConvexPolygon) {
  const CasterSet set({L_SHAPE});
  ASSERT_EQ(set.polygons().size(), 1u);
  EXPECT_FALSE(set.polygons()[0].convex);
  const auto through = [&](double x, double y) {
    return segmentBlocked(dvec3(x, y, -1), dvec3(x, y, 1), set);
  };
  EXPECT_TRUE(through(0.5, 0.5));
  EXPECT_TRUE(through(1.5, 0.5));
  EXPECT_TRUE(through(0.5, 1.5));
  EXPECT_FALSE(through(1.5, 1.5));  // the notch
  EXPECT_FALSE(through(1.0, 1.5));  // the notch's edges
  EXPECT_FALSE(through(1.5, 1.0));
  EXPECT_FALSE(through(1.0, 1.0));  // its reflex vertex
  EXPECT_TRUE(through(0.999, 1.5));
  // The same L walked clockwise gives the same answers.
  Polygon reversed{{L_SHAPE.v.rbegin(), L_SHAPE.v.rend()}};
  const CasterSet cw({reversed});
  EXPECT_FALSE(segmentBlocked(dvec3(1.5, 1.5, -1), dvec3(1.5, 1.5, 1), cw));
  EXPECT_TRUE(segmentBlocked(dvec3(0.5, 1.5, -1), dvec3(0.5, 1.5, 1), cw));
}

TEST(RayCast, EndpointOnTheFaceDoesNotBlock) {
  // P on the square itself, towards either side.
  EXPECT_FALSE(segmentBlocked(dvec3(0.5, 0.5, 2), dvec3(0.5, 0.5, 5), QUAD));
  EXPECT_FALSE(segmentBlocked(dvec3(0.5, 0.5, 2), dvec3(0.2, 0.9, -3), QUAD));
  // P off the plane by rounding only.
  EXPECT_FALSE(segmentBlocked(dvec3(0.5, 0.5, 2 - 1e-14), dvec3(0.5, 0.5, 5), QUAD));
  // The source on the plane.
  EXPECT_FALSE(segmentBlocked(dvec3(0.5, 0.5, -3), dvec3(0.5, 0.5, 2), QUAD));
  // P really below it.
  EXPECT_TRUE(segmentBlocked(dvec3(0.5, 0.5, 2 - 1e-3), dvec3(0.5, 0.5, 5), QUAD));
  // A segment lying in the plane across the square.
  EXPECT_FALSE(segmentBlocked(dvec3(-1, 0.5, 2), dvec3(3, 0.5, 2), QUAD));
}

// A unit cube on the floor, z from 0.5 to 1.5, under a point source at height 4. Its top edge at
// x = 0.5, height 1.5, throws the floor shadow's edge at x = 0.5 * 4 / (4 - 1.5) = 0.8.
TEST(RayCast, CubeOverFloor) {
  const surfsup::Polyhedron cube = moved(surfsup::primitives::box(1, 1, 1), dvec3(0, 0, 1));
  const CasterSet set(facePolygons(cube));
  const dvec3 light(0, 0, 4);
  EXPECT_TRUE(segmentBlocked(dvec3(0.3, 0, 0), light, set));
  EXPECT_TRUE(segmentBlocked(dvec3(0.79, 0, 0), light, set));
  EXPECT_FALSE(segmentBlocked(dvec3(0.81, 0, 0), light, set));
  EXPECT_TRUE(segmentBlocked(dvec3(0, 0.79, 0), light, set));
  EXPECT_FALSE(segmentBlocked(dvec3(3, 0, 0), light, set));
  // The cube's own faces: its lit top is not blocked, its dark bottom and sides are, by the
  // faces the segment leaves through.
  EXPECT_FALSE(segmentBlocked(dvec3(0.1, 0.2, 1.5), light, set));
  EXPECT_TRUE(segmentBlocked(dvec3(0.1, 0.2, 0.5), light, set));
  EXPECT_TRUE(segmentBlocked(dvec3(0.5, 0.1, 1.0), light, set));
}

TEST(RayCast, SourceAtInfinity) {
  const surfsup::Polyhedron cube = moved(surfsup::primitives::box(1, 1, 1), dvec3(0, 0, 1));
  const CasterSet set(facePolygons(cube));
  const dvec3 down(0, 0, -1);
  EXPECT_TRUE(rayBlocked(dvec3(0.3, 0.2, 0), down, set));
  EXPECT_FALSE(rayBlocked(dvec3(0.6, 0, 0), down, set));
  EXPECT_FALSE(rayBlocked(dvec3(0.3, 0.2, 2), down, set));    // above the cube
  EXPECT_FALSE(rayBlocked(dvec3(0.3, 0.2, 1.5), down, set));  // on the lit top
  // On a side face parallel to the rays the ray runs along the face: touching only.
  EXPECT_FALSE(rayBlocked(dvec3(0.5, 0.1, 1.0), down, set));
  // Rays along (1, 0, -1): from (x, 0, 0) back along (-1, 0, 1) the ray meets the cube where
  // some t in [0.5, 1.5] has x - t in [-0.5, 0.5], so for x in [0, 2], the ends touching.
  const dvec3 slant(1, 0, -1);
  EXPECT_TRUE(rayBlocked(dvec3(1, 0, 0), slant, set));
  EXPECT_TRUE(rayBlocked(dvec3(0.05, 0, 0), slant, set));
  EXPECT_TRUE(rayBlocked(dvec3(1.95, 0, 0), slant, set));
  EXPECT_FALSE(rayBlocked(dvec3(-0.05, 0, 0), slant, set));
  EXPECT_FALSE(rayBlocked(dvec3(2.05, 0, 0), slant, set));
  EXPECT_FALSE(rayBlocked(dvec3(1, 0, 0), dvec3(0.0), set));  // no direction: nothing
}

// From (1, 0, 0) towards (-3, 0, 4) the segment meets the cube, z from 0.5 to 1.5, first at its
// edge (0.5, 0, 0.5) and last at its edge (-0.5, 0, 1.5): it touches faces only at edges and
// still runs through the middle of the cube.
TEST(RayCast, ThroughASolidByItsEdges) {
  const surfsup::Polyhedron cube = moved(surfsup::primitives::box(1, 1, 1), dvec3(0, 0, 1));
  const std::vector<Polygon> polys = facePolygons(cube);
  ASSERT_EQ(polys[0].solid, 0);
  EXPECT_TRUE(segmentBlocked(dvec3(1, 0, 0), dvec3(-3, 0, 4), polys));
  EXPECT_TRUE(rayBlocked(dvec3(1, 0, 0), dvec3(1, 0, -1), polys));
  // Along the top face's plane, touching edges only on the boundary: not blocked.
  EXPECT_FALSE(segmentBlocked(dvec3(1, 0, 1.5), dvec3(-3, 0, 1.5), polys));
  // Past the cube's edge (0.5, 0, 0.5) from outside to outside, touching it once.
  EXPECT_FALSE(segmentBlocked(dvec3(1, 0, 1), dvec3(0, 0, 0), polys));
  // The same faces as loose polygons: only the crossing rule applies.
  std::vector<Polygon> loose = polys;
  for (Polygon& p : loose) p.solid = -1;
  EXPECT_FALSE(segmentBlocked(dvec3(1, 0, 0), dvec3(-3, 0, 4), loose));
}

// A cube whose top and bottom are each split into two triangles along the diagonal x = y: a
// vertical segment at x = y crosses both faces exactly on their diagonals.
TEST(RayCast, ThroughTheDiagonalOfATriangulatedSolid) {
  surfsup::Polyhedron cube;
  for (int i = 0; i < 8; ++i) {
    cube.vertices.push_back(dvec3(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5));
  }
  const std::vector<std::vector<int>> faces{{0, 2, 3},    {0, 3, 1},    {4, 5, 7},    {4, 7, 6},
                                            {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) cube.faces.push_back({f, {}});
  ASSERT_TRUE(isClosedSurface(cube));
  ASSERT_GT(cube.volume(), 0.0);
  const std::vector<Polygon> polys = facePolygons(cube);
  EXPECT_TRUE(segmentBlocked(dvec3(0.1, 0.1, 2), dvec3(0.1, 0.1, -2), polys));
  EXPECT_TRUE(segmentBlocked(dvec3(0.1, 0.2, 2), dvec3(0.1, 0.2, -2), polys));
  // Two loose coplanar triangles sharing a diagonal: the crossing on it only touches each.
  const std::vector<Polygon> pair{{{dvec3(0, 0, 0), dvec3(1, 0, 0), dvec3(1, 1, 0)}},
                                  {{dvec3(0, 0, 0), dvec3(1, 1, 0), dvec3(0, 1, 0)}}};
  EXPECT_FALSE(segmentBlocked(dvec3(0.3, 0.3, 1), dvec3(0.3, 0.3, -1), pair));
  EXPECT_TRUE(segmentBlocked(dvec3(0.3, 0.4, 1), dvec3(0.3, 0.4, -1), pair));
}

// An L-shaped prism, [0, 2]^2 without [1, 2]^2, z from 0 to 1. In the plane z = 0.5 the segment
// from the notch (1.5, 1.5) to (-1, -1) enters at the reflex edge (1, 1) and leaves at the
// corner edge (0, 0): both only touches, and the piece between them is inside.
TEST(RayCast, ThroughANonConvexSolidByItsEdges) {
  surfsup::Polyhedron ell;
  const double lx[6] = {0, 2, 2, 1, 1, 0};
  const double ly[6] = {0, 0, 1, 1, 2, 2};
  for (const double z : {0.0, 1.0}) {
    for (int i = 0; i < 6; ++i) ell.vertices.push_back(dvec3(lx[i], ly[i], z));
  }
  ell.faces.push_back({{5, 4, 3, 2, 1, 0}, {}});
  ell.faces.push_back({{6, 7, 8, 9, 10, 11}, {}});
  for (int i = 0; i < 6; ++i) ell.faces.push_back({{i, (i + 1) % 6, 6 + (i + 1) % 6, 6 + i}, {}});
  ASSERT_TRUE(isClosedSurface(ell));
  const CasterSet set(facePolygons(ell));
  EXPECT_TRUE(segmentBlocked(dvec3(1.5, 1.5, 0.5), dvec3(-1, -1, 0.5), set));
  EXPECT_FALSE(segmentBlocked(dvec3(1.5, 1.5, 0.5), dvec3(1.2, 1.2, 0.5), set));  // the notch
  EXPECT_TRUE(segmentBlocked(dvec3(1.5, 1.5, 2), dvec3(1.5, 0.5, -1), set));      // crossing
  EXPECT_FALSE(segmentBlocked(dvec3(1.5, 1.5, 2), dvec3(1.5, 1.5, -1), set));     // notch
}

TEST(RayCast, CountAndBitsAgreeWithSingleSegments) {
  // Two cubes and a slanted triangle under 70 sources on a 7 x 10 lattice at height 4.
  std::vector<Polygon> polys = facePolygons(std::vector<surfsup::Polyhedron>{
      moved(surfsup::primitives::box(1, 1, 1), dvec3(0, 0, 1)),
      moved(surfsup::primitives::box(0.5, 2, 0.4), dvec3(1.2, 0.3, 2))});
  polys.push_back({{dvec3(-2, -1, 2.5), dvec3(-0.5, -1.5, 2.8), dvec3(-1, 0.5, 3.1)}});
  const CasterSet set(polys);
  std::vector<dvec3> sources;
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 10; ++j) sources.push_back(dvec3(-1 + i / 3.0, -1 + j / 4.5, 4));
  }
  int partial = 0;
  for (int gx = -12; gx <= 12; ++gx) {
    for (int gy = -12; gy <= 12; ++gy) {
      const dvec3 P(gx * 0.25, gy * 0.25, 0);
      int expected = 0;
      std::vector<std::uint32_t> bits(3, 0u);
      for (std::size_t k = 0; k < sources.size(); ++k) {
        if (segmentBlocked(P, sources[k], set)) {
          ++expected;
          bits[k / 32] |= std::uint32_t{1} << (k % 32);
        }
      }
      ASSERT_EQ(blockedCount(P, sources, set), expected) << "at " << gx << ", " << gy;
      ASSERT_EQ(blockedBits(P, sources, set), bits) << "at " << gx << ", " << gy;
      partial += expected > 0 && expected < int(sources.size());
    }
  }
  EXPECT_GT(partial, 20);  // the grid does cross penumbrae, so the comparison means something
  EXPECT_EQ(blockedCount(dvec3(0, 0, 0), {}, set), 0);
}

// The reference for a convex solid: blocked when the segment gets deeper than `depth` inside,
// by clipping its parameter interval against every face's half-space.
bool clippedThrough(const surfsup::Polyhedron& solid, const dvec3& P, const dvec3& Q,
                    double depth) {
  double lo = 0.0;
  double hi = 1.0;
  for (std::size_t f = 0; f < solid.faces.size(); ++f) {
    const auto [n, d] = solid.facePlane(f);
    const double a = glm::dot(n, P) + d + depth;  // a + (b - a) t < 0 inside
    const double b = glm::dot(n, Q) + d + depth;
    if (a >= 0.0 && b >= 0.0) return false;
    if (a < 0.0 && b < 0.0) continue;
    const double t = a / (a - b);
    if (a >= 0.0)
      lo = std::max(lo, t);
    else
      hi = std::min(hi, t);
  }
  return hi > lo;
}

// A floating cube, z from 0.5 to 1.5, and sources on a lattice of step 0.5 at height 3 that
// lines up with its edges, so that many segments from a lattice of floor and face points pass
// exactly through edges and vertices. Every answer must be the convex clipping's; without the
// solid ids some are not, which shows the coincidences happen.
TEST(RayCast, AgreesWithConvexClippingAtCoincidences) {
  const surfsup::Polyhedron cube = moved(surfsup::primitives::box(1, 1, 1), dvec3(0, 0, 1));
  const CasterSet solid(facePolygons(cube));
  std::vector<Polygon> loosePolys = facePolygons(cube);
  for (Polygon& p : loosePolys) p.solid = -1;
  const CasterSet loose(loosePolys);
  std::vector<dvec3> sources;
  for (int i = -4; i <= 4; ++i) {
    for (int j = -4; j <= 4; ++j) sources.push_back(dvec3(0.5 * i, 0.5 * j, 3));
  }
  std::vector<dvec3> cells;
  for (int i = -12; i <= 12; ++i) {
    for (int j = -12; j <= 12; ++j) {
      cells.push_back(dvec3(0.25 * i, 0.25 * j, 0));  // the floor
      if (std::abs(i) <= 2 && std::abs(j) <= 2) {
        cells.push_back(dvec3(0.25 * i, 0.25 * j, 0.5));  // the cube's bottom and top
        cells.push_back(dvec3(0.25 * i, 0.25 * j, 1.5));
        cells.push_back(dvec3(0.5, 0.25 * i, 1 + 0.25 * j));  // its +x side
      }
    }
  }
  int blocked = 0;
  int looseDiffers = 0;
  for (const dvec3& P : cells) {
    int expected = 0;
    for (const dvec3& Q : sources) {
      const bool truth = clippedThrough(cube, P, Q, 1e-7);
      ASSERT_EQ(segmentBlocked(P, Q, solid), truth)
          << "P (" << P.x << ", " << P.y << ", " << P.z << ") Q (" << Q.x << ", " << Q.y << ")";
      expected += truth;
      looseDiffers += segmentBlocked(P, Q, loose) != truth;
    }
    ASSERT_EQ(blockedCount(P, sources, solid), expected);
    blocked += expected;
  }
  EXPECT_GT(blocked, 1000);
  EXPECT_GT(looseDiffers, 0);
}

TEST(RayCast, PreparationDropsDegenerateAndRefusesNonPlanar) {
  const std::vector<Polygon> degenerate{
      {{dvec3(0, 0, 0), dvec3(1, 0, 0)}},                  // two vertices
      {{dvec3(0, 0, 0), dvec3(1, 1, 1), dvec3(2, 2, 2)}},  // collinear
      {{dvec3(0, 0, 0), dvec3(1, 0, 0), dvec3(1, 0, 0), dvec3(0, 1, 0), dvec3(0, 0, 0)}}};
  const CasterSet set(degenerate);
  EXPECT_TRUE(set.solids().empty());
  EXPECT_EQ(set.droppedCount(), 2u);
  ASSERT_EQ(set.polygons().size(), 1u);
  EXPECT_EQ(set.polygons()[0].loop.size(), 3u);  // the repeated vertices merged
  const std::vector<Polygon> twisted{
      {{dvec3(0, 0, 0), dvec3(1, 0, 0), dvec3(1, 1, 0.1), dvec3(0, 1, 0)}}};
  EXPECT_THROW(CasterSet{twisted}, std::invalid_argument);
}

}  // namespace
}  // namespace tests::support
