// Point-source sets: counts per face by largest remainder, determinism, uniformity, lattices.
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <surfsup/primitives.h>
#include <tempus/point_set.h>
#include <tempus/random.h>

namespace tempus {
namespace {

using surfsup::Sampling;

TEST(Random, SplitMix64KnownValues) {
  // SplitMix64 from seed 1234567: the published reference outputs.
  SplitMix64 r(1234567);
  EXPECT_EQ(r.next(), 6457827717110365317ull);
  EXPECT_EQ(r.next(), 3203168211198807973ull);
  EXPECT_EQ(r.next(), 9817491932198370423ull);
}

TEST(Random, UniformIsInHalfOpenUnitInterval) {
  SplitMix64 r(99);
  for (int i = 0; i < 100000; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

TEST(PointSet, FaceCountsByLargestRemainder) {
  // A box of faces with areas 2, 2, 3, 3, 6, 6 (1 x 2 x 3): shares 1/11, 1/11, 1.5/11 ...
  const auto box = surfsup::primitives::box(1, 2, 3);
  const auto counts = faceCounts(box, 10);
  int total = 0;
  for (int c : counts) total += c;
  EXPECT_EQ(total, 10);
  // Areas: faces -z,+z = 2; -y,+y = 3; -x,+x = 6; total 22. Quotas: 0.909, 0.909, 1.364, 1.364,
  // 2.727, 2.727 -> floors 0,0,1,1,2,2 (6), remainders .909 .909 .364 .364 .727 .727: the four
  // extra go to faces 0, 1, 4, 5.
  EXPECT_EQ(counts, (std::vector<int>{1, 1, 1, 1, 3, 3}));
}

TEST(PointSet, RandomIsDeterministicAndOnTheFace) {
  const auto sq = surfsup::primitives::rectangle(2.0, 1.0);
  std::string err;
  const auto a = makePointSet(sq, 30, Sampling::Random, 7, err);
  const auto b = makePointSet(sq, 30, Sampling::Random, 7, err);
  const auto c = makePointSet(sq, 30, Sampling::Random, 8, err);
  ASSERT_TRUE(a && b && c) << err;
  EXPECT_EQ(*a, *b);
  EXPECT_NE(*a, *c);
  ASSERT_EQ(a->size(), 30u);
  for (const auto& p : *a) {
    EXPECT_LE(std::abs(p.x), 1.0);
    EXPECT_LE(std::abs(p.y), 0.5);
    EXPECT_EQ(p.z, 0.0);
  }
}

TEST(PointSet, RandomIsUniformByArea) {
  // A right triangle: the fraction of points with x < 0.5 should be 3/4 of the area.
  const auto tri = surfsup::primitives::polygon({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  std::string err;
  const auto pts = makePointSet(tri, 20000, Sampling::Random, 3, err);
  ASSERT_TRUE(pts) << err;
  int left = 0;
  for (const auto& p : *pts) left += p.x < 0.5;
  EXPECT_NEAR(left / 20000.0, 0.75, 0.015);
}

TEST(PointSet, LatticeGridFollowsTheAspect) {
  EXPECT_EQ(latticeGrid(16, 1.0), (std::pair<int, int>{4, 4}));
  EXPECT_EQ(latticeGrid(8, 2.0), (std::pair<int, int>{2, 4}));
  EXPECT_EQ(latticeGrid(8, 0.5), (std::pair<int, int>{4, 2}));
  EXPECT_EQ(latticeGrid(7, 1.0), (std::pair<int, int>{1, 7}));
  EXPECT_EQ(latticeGrid(3, 3.0), (std::pair<int, int>{1, 3}));
}

TEST(PointSet, LatticeIsCellCentres) {
  const auto sq = surfsup::primitives::rectangle(4.0, 4.0);
  std::string err;
  const auto pts = makePointSet(sq, 4, Sampling::Lattice, 0, err);
  ASSERT_TRUE(pts) << err;
  std::vector<glm::dvec2> got;
  for (const auto& p : *pts) got.push_back({p.x, p.y});
  // Centres of a 2 x 2 grid over [-2, 2]^2.
  for (glm::dvec2 want :
       {glm::dvec2{-1, -1}, glm::dvec2{1, -1}, glm::dvec2{-1, 1}, glm::dvec2{1, 1}}) {
    bool found = false;
    for (auto g : got) found |= glm::length(g - want) < 1e-12;
    EXPECT_TRUE(found) << want.x << "," << want.y;
  }
}

TEST(PointSet, LatticeOnARegularPolygonKeepsExactlyMInside) {
  const auto disc = surfsup::primitives::ngon(24, 1.0);
  std::string err;
  const auto pts = makePointSet(disc, 30, Sampling::Lattice, 0, err);
  ASSERT_TRUE(pts) << err;
  EXPECT_EQ(pts->size(), 30u);
  for (const auto& p : *pts) EXPECT_LE(glm::length(p), 1.0);
}

TEST(PointSet, ShapesWithoutAreaAreRefused) {
  const auto line = surfsup::primitives::polygon({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
  std::string err;
  EXPECT_FALSE(makePointSet(line, 4, Sampling::Random, 1, err));
  EXPECT_EQ(err, "the light's shape has no area");
}

}  // namespace
}  // namespace tempus
