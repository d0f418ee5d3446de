// The exactly visible fraction against closed forms by similar triangles, and against the ray
// caster by Monte Carlo.
#include "support/visible_fraction.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <gtest/gtest.h>

#include "support/raycast.h"
#include "surfsup/primitives.h"

namespace tests::support {
namespace {

using glm::dvec3;

surfsup::Polyhedron moved(surfsup::Polyhedron p, const dvec3& by) {
  for (dvec3& v : p.vertices) v += by;
  return p;
}

// The light: the square [-1, 1]^2 at height 4, area 4. Seen from P at height 0, a point at height
// h projects onto the light's plane scaled by 4 / h about P.
const surfsup::Polyhedron LIGHT = moved(surfsup::primitives::rectangle(2, 2), dvec3(0, 0, 4));
const dvec3 ORIGIN(0.0);

// A flat w x d rectangle caster centred on (x, y) at height h.
surfsup::Polyhedron plate(double w, double d, double x, double y, double h) {
  return moved(surfsup::primitives::rectangle(w, d), dvec3(x, y, h));
}

TEST(VisibleFraction, FullyVisibleAndFullyHidden) {
  const Visibility clear = visibility(ORIGIN, LIGHT, {plate(1, 1, 3, 0, 2)});
  EXPECT_EQ(clear.fraction, 1.0);
  EXPECT_EQ(clear.contributingCasters, 0);
  EXPECT_DOUBLE_EQ(clear.lightArea, 4.0);
  // A 1.2 square at height 2 projects to a 2.4 square, which covers the light.
  const Visibility dark = visibility(ORIGIN, LIGHT, {plate(1.2, 1.2, 0, 0, 2)});
  EXPECT_EQ(dark.fraction, 0.0);
  EXPECT_DOUBLE_EQ(dark.hiddenArea, 4.0);
  EXPECT_EQ(visibleFraction(ORIGIN, LIGHT, {}), 1.0);
}

TEST(VisibleFraction, HalfAndCornerQuarter) {
  // x in [0, 2] at height 2 projects to x in [0, 4]: the half x >= 0 of the light.
  EXPECT_NEAR(visibleFraction(ORIGIN, LIGHT, {plate(2, 4, 1, 0, 2)}), 0.5, 1e-15);
  // [0, 2]^2 projects to [0, 4]^2: the corner quarter [0, 1]^2.
  EXPECT_NEAR(visibleFraction(ORIGIN, LIGHT, {plate(2, 2, 1, 1, 2)}), 0.75, 1e-15);
}

// From P = (0.3, -0.2, 0) a 0.5 square at height 3 projects to a square of side 0.5 * 4/3 = 2/3
// wholly inside the light: f = 1 - (4/9)/4 = 8/9.
TEST(VisibleFraction, OffCentreSquare) {
  EXPECT_NEAR(visibleFraction(dvec3(0.3, -0.2, 0), LIGHT, {plate(0.5, 0.5, 0.1, 0.1, 3)}),
              8.0 / 9.0, 1e-15);
}

// A solid 0.5 cube with its bottom at 1.5 and top at 2: the bottom, nearer P, projects larger
// (side 0.5 * 4/1.5 = 4/3) than the top (side 1) and is the hull: f = 1 - (16/9)/4 = 5/9.
TEST(VisibleFraction, SolidCasterProjectsItsNearFace) {
  const surfsup::Polyhedron cube =
      moved(surfsup::primitives::box(0.5, 0.5, 0.5), dvec3(0, 0, 1.75));
  EXPECT_NEAR(visibleFraction(ORIGIN, LIGHT, {cube}), 5.0 / 9.0, 1e-15);
}

// A: 0.5 square at height 2 -> [-0.5, 0.5]^2. B: 0.25 square at height 1 centred (0.125, 0.125)
// -> [0, 1]^2. Overlap [0, 0.5]^2 = 0.25: union 1.75, f = 9/16. With C: 0.5 square at height 2
// centred (0.125, -0.125) -> [-0.25, 0.75] x [-0.75, 0.25]: |A^C| = 0.5625, |B^C| = 0.1875,
// |A^B^C| = 0.125, union = 3 - 1 + 0.125 = 2.125, f = 15/32.
TEST(VisibleFraction, OverlappingCastersByInclusionExclusion) {
  const surfsup::Polyhedron a = plate(0.5, 0.5, 0, 0, 2);
  const surfsup::Polyhedron b = plate(0.25, 0.25, 0.125, 0.125, 1);
  const surfsup::Polyhedron c = plate(0.5, 0.5, 0.125, -0.125, 2);
  const Visibility two = visibility(ORIGIN, LIGHT, {a, b});
  EXPECT_EQ(two.contributingCasters, 2);
  EXPECT_NEAR(two.hiddenArea, 1.75, 1e-14);
  EXPECT_NEAR(two.fraction, 9.0 / 16.0, 1e-15);
  EXPECT_NEAR(visibleFraction(ORIGIN, LIGHT, {a, b, c}), 15.0 / 32.0, 1e-15);
  // The same casters as thin solids give the same union (their faces nearer P are 1e-9 lower).
  const surfsup::Polyhedron thin = moved(surfsup::primitives::box(0.5, 0.5, 1e-9), dvec3(0, 0, 2));
  EXPECT_NEAR(visibleFraction(ORIGIN, LIGHT, {thin, b}), 9.0 / 16.0, 1e-8);
}

// A cube 0.5 wide from height 3 to 5 crosses the light's plane: only its part below 4 counts,
// whose near face at height 3 projects to a 2/3 square: f = 8/9.
TEST(VisibleFraction, CasterCrossingTheLightPlane) {
  const surfsup::Polyhedron tall = moved(surfsup::primitives::box(0.5, 0.5, 2), dvec3(0, 0, 4));
  EXPECT_NEAR(visibleFraction(ORIGIN, LIGHT, {tall}), 8.0 / 9.0, 1e-15);
}

// A box x in [0.5, 1.5], |y| <= 0.5, z in [0, 3] standing on P's floor. The segment from P to
// the light point (lx, ly, 4) is at (lx, ly) z/4 at height z; it meets the box when some z in
// (0, 3] has 0.5 <= lx z/4 <= 1.5 and |ly| z/4 <= 0.5, that is lx >= 2/3 and |ly| <= lx. Within
// the light that is the integral of 2 lx over [2/3, 1], 5/9: f = 1 - 5/36 = 31/36.
TEST(VisibleFraction, CasterReachingTheHeightOfP) {
  const surfsup::Polyhedron wall = moved(surfsup::primitives::box(1, 1, 3), dvec3(1, 0, 1.5));
  EXPECT_NEAR(visibleFraction(ORIGIN, LIGHT, {wall}), 31.0 / 36.0, 1e-14);
}

TEST(VisibleFraction, CastersBehindPOrBeyondTheLightHideNothing) {
  const surfsup::Polyhedron cube = surfsup::primitives::box(1, 1, 1);
  EXPECT_EQ(visibleFraction(ORIGIN, LIGHT, {moved(cube, dvec3(0, 0, -2))}), 1.0);
  EXPECT_EQ(visibleFraction(ORIGIN, LIGHT, {moved(cube, dvec3(0, 0, 6))}), 1.0);
  EXPECT_EQ(visibleFraction(ORIGIN, LIGHT, {moved(cube, dvec3(0, 0, 4.5))}), 1.0);   // touching
  EXPECT_EQ(visibleFraction(ORIGIN, LIGHT, {moved(cube, dvec3(0, 0, -0.5))}), 1.0);  // under P
}

// From above the light, P = (0, 0, 8): a 0.5 square at height 6 is halfway and projects to a
// unit square: f = 3/4.
TEST(VisibleFraction, SeenFromTheOtherSide) {
  EXPECT_NEAR(visibleFraction(dvec3(0, 0, 8), LIGHT, {plate(0.5, 0.5, 0, 0, 6)}), 0.75, 1e-15);
}

TEST(VisibleFraction, BadInput) {
  const surfsup::Polyhedron cube = moved(surfsup::primitives::box(1, 1, 1), dvec3(0, 0, 2));
  EXPECT_THROW(visibleFraction(dvec3(0.3, 0.3, 4), LIGHT, {}), std::domain_error);
  EXPECT_THROW(visibleFraction(dvec3(0, 0, 2), LIGHT, {cube}), std::domain_error);    // inside
  EXPECT_THROW(visibleFraction(dvec3(0, 0, 1.5), LIGHT, {cube}), std::domain_error);  // on it
  EXPECT_THROW(visibleFraction(ORIGIN, surfsup::primitives::box(1, 1, 1), {}),
               std::invalid_argument);
  const Polygon notConvex{{dvec3(0, 0, 4), dvec3(2, 0, 4), dvec3(2, 1, 4), dvec3(1, 1, 4),
                           dvec3(1, 2, 4), dvec3(0, 2, 4)}};
  EXPECT_THROW(visibleFraction(ORIGIN, notConvex, {}), std::invalid_argument);
  // An L-shaped prism between P and the light.
  surfsup::Polyhedron ell;
  const double lx[6] = {0, 1, 1, 0.5, 0.5, 0};
  const double ly[6] = {0, 0, 0.5, 0.5, 1, 1};
  for (const double z : {1.0, 2.0}) {
    for (int i = 0; i < 6; ++i) ell.vertices.push_back(dvec3(lx[i] - 0.5, ly[i] - 0.5, z));
  }
  ell.faces.push_back({{5, 4, 3, 2, 1, 0}, {}});
  ell.faces.push_back({{6, 7, 8, 9, 10, 11}, {}});
  for (int i = 0; i < 6; ++i) ell.faces.push_back({{i, (i + 1) % 6, 6 + (i + 1) % 6, 6 + i}, {}});
  EXPECT_THROW(visibleFraction(ORIGIN, LIGHT, {ell}), std::invalid_argument);
}

// splitmix64 with the conversion to [0, 1) from the top 53 bits, so the samples are the same on
// every platform.
struct Random {
  std::uint64_t state;
  double next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return double(z >> 11) * 0x1.0p-53;
  }
};

// N uniform points on the light, each tested with segmentBlocked, estimate f with standard error
// sqrt(f (1 - f) / N); the exact f must lie within 4.5 standard errors (the seed is fixed, so the
// test is deterministic; the bound is what an honest estimator meets with probability
// 1 - 7e-6 per point).
void expectMonteCarloAgrees(const Polygon& light, const std::vector<surfsup::Polyhedron>& casters,
                            const std::vector<dvec3>& points, std::uint64_t seed) {
  constexpr int N = 20000;
  Random random{seed};
  // The light is a parallelogram: corner + s edge1 + t edge2 samples it uniformly.
  const dvec3 o = light.v[0];
  const dvec3 e1 = light.v[1] - light.v[0];
  const dvec3 e2 = light.v[3] - light.v[0];
  std::vector<dvec3> samples(N);
  for (dvec3& s : samples) {
    const double a = random.next();
    s = o + a * e1 + random.next() * e2;
  }
  const CasterSet set(facePolygons(casters));
  int penumbra = 0;
  for (const dvec3& P : points) {
    const double f = visibleFraction(P, light, casters);
    const double estimate = 1.0 - double(blockedCount(P, samples, set)) / N;
    const double sigma = std::sqrt(std::max(f * (1 - f), 1e-12) / N);
    EXPECT_NEAR(estimate, f, 4.5 * sigma + 1.0 / N)
        << "at (" << P.x << ", " << P.y << ", " << P.z << ")";
    penumbra += f > 0.05 && f < 0.95;
  }
  EXPECT_GE(penumbra, int(points.size()) / 2);  // the points are mostly in penumbra
}

TEST(VisibleFraction, MonteCarloAgreesForTwoSolidCasters) {
  const std::vector<surfsup::Polyhedron> casters{
      moved(surfsup::primitives::box(0.5, 0.5, 0.5), dvec3(0, 0, 1.75)),
      moved(surfsup::primitives::box(1, 1, 3), dvec3(1, 0, 1.5)),
      moved(surfsup::primitives::prism(7, 0.3, 0.4), dvec3(-0.4, 0.5, 2.5))};
  const Polygon light = facePolygons(LIGHT).front();
  expectMonteCarloAgrees(light, casters,
                         {dvec3(0, 0, 0), dvec3(0.3, -0.2, 0), dvec3(-0.6, 0.4, 0),
                          dvec3(-0.2, 0.9, 0), dvec3(0.4, 0.6, 0), dvec3(-1.1, -0.3, 0)},
                         1);
}

TEST(VisibleFraction, MonteCarloAgreesForATiltedLight) {
  // A 2 x 1.5 rectangle at height 4, tilted 30 degrees about the x axis.
  const double c = std::cos(M_PI / 6);
  const double s = std::sin(M_PI / 6);
  const Polygon light{{dvec3(-1, -0.75 * c, 4 - 0.75 * s), dvec3(1, -0.75 * c, 4 - 0.75 * s),
                       dvec3(1, 0.75 * c, 4 + 0.75 * s), dvec3(-1, 0.75 * c, 4 + 0.75 * s)}};
  const std::vector<surfsup::Polyhedron> casters{
      moved(surfsup::primitives::box(0.6, 0.3, 0.2), dvec3(0.1, 0.2, 2)),
      moved(surfsup::primitives::pyramid(5, 0.4, 0.5), dvec3(-0.3, -0.3, 2.2))};
  expectMonteCarloAgrees(
      light, casters,
      {dvec3(0, 0, 0), dvec3(0.5, 0.2, 0), dvec3(-0.4, -0.6, 0.3), dvec3(0.8, 0.9, 0)}, 2);
}

}  // namespace
}  // namespace tests::support
