// Shadow volumes: the silhouette, and the volume as a convex, closed, outward solid.
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "scene_fixture.h"
#include <tempus/shadow_volume.h>

namespace tempus {
namespace {

using testing::SceneFixture;

bool insideSolid(const ConvexSolid& s, const Vec3& p, double tol = 1e-9) {
  for (const auto& f : s.faces()) {
    if (f.plane.distance(p) > tol) return false;
  }
  return true;
}

struct CubeUnderLight : ::testing::Test {
  Scene scene;
  void SetUp() override {
    SceneFixture fx;
    fx.floor(20.0);
    fx.box("cube", {2, 2, 2});
    fx.camera({0, -12, 6}, {0, 0, 0});
    fx.pointLight("lamp", {0, 0, 8});
    scene = fx.build();
  }
};

TEST_F(CubeUnderLight, LitFacesAndSilhouette) {
  const SceneObject& cube = scene.objects[1];
  PointSource ps;
  ps.position = {0, 0, 8};
  const auto lit = classifyLitFaces(cube, ps);
  // Only the top face (+z, face 1) is lit from straight above; the sides have N.L < 0 here.
  EXPECT_EQ(lit, (std::vector<bool>{false, true, false, false, false, false}));
  EXPECT_EQ(silhouetteEdges(cube, lit).size(), 4u);
}

TEST_F(CubeUnderLight, VolumeIsConvexClosedOutwardAndHasTheRightPoints) {
  const SceneObject& cube = scene.objects[1];
  PointSource ps;
  ps.position = {0, 0, 8};
  const auto bounds = volumeBounds(scene);
  const ShadowVolume vol = buildShadowVolume(cube, ps, bounds, scene.camera);
  ASSERT_FALSE(vol.solid.empty());
  const auto v = surfsup::validate(vol.solid.toPolyhedron(), "volume");
  EXPECT_TRUE(v.closed) << (v.messages.empty() ? "" : v.messages[0]);
  EXPECT_TRUE(v.outward);
  EXPECT_TRUE(v.convex);
  // The cone from (0,0,8) through the top face's edges at z = 2 spreads 1/6 per unit of descent:
  // at z = 0 the shadow is the square |x|, |y| <= 1 + 2/6.
  EXPECT_TRUE(insideSolid(vol.solid, {1.3, 0.0, 0.0}));
  EXPECT_FALSE(insideSolid(vol.solid, {1.36, 0.0, 0.0}));
  EXPECT_TRUE(insideSolid(vol.solid, {0.0, 0.0, 1.0}));   // inside the cube, beyond the near cap
  EXPECT_FALSE(insideSolid(vol.solid, {0.0, 0.0, 3.0}));  // between the light and the cube
}

TEST(ShadowVolume, RandomCastersAndLightsGiveValidSolids) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    SceneFixture fx;
    fx.floor(30.0);
    auto& inst = fx.add(
        "caster", surfsup::primitives::sphere(5, 7, 1.0),
        testing::translate({u(rng), u(rng), 2.0 + u(rng)}) *
            glm::rotate(glm::dmat4(1.0), 3.0 * u(rng), glm::normalize(Vec3(u(rng), u(rng), 1.0))));
    (void)inst;
    fx.camera({10 * u(rng), -15, 8 + 3 * u(rng)}, {0, 0, 1});
    const Vec3 light{6 * u(rng), 6 * u(rng), 6 + 2 * u(rng)};
    fx.pointLight("lamp", light);
    const Scene scene = fx.build();
    PointSource ps;
    ps.position = light;
    const ShadowVolume vol =
        buildShadowVolume(scene.objects[1], ps, volumeBounds(scene), scene.camera);
    ASSERT_FALSE(vol.solid.empty()) << trial;
    const auto v = surfsup::validate(vol.solid.toPolyhedron(), "volume");
    EXPECT_TRUE(v.closed && v.outward && v.convex)
        << trial << ": " << (v.messages.empty() ? "" : v.messages[0]);
  }
}

TEST(ShadowVolume, NearPlaneCutAddsACap) {
  // The eye stands in the cube's shadow beside it: at z = 0.4 the volume reaches
  // |x| <= 1 + (2 - 0.4) / 6 = 1.27, so (1.2, 0, 0.4) is inside and the near plane cuts the
  // volume, adding a cap there.
  SceneFixture fx;
  fx.floor(20.0);
  fx.box("cube", {2, 2, 2});
  fx.camera({1.2, 0.0, 0.4}, {3, 0, 0}, 60.0, {0, 0, 1}, 0.05);
  fx.pointLight("lamp", {0, 0, 8});
  const Scene scene = fx.build();
  PointSource ps;
  ps.position = {0, 0, 8};
  const ShadowVolume vol =
      buildShadowVolume(scene.objects[1], ps, volumeBounds(scene), scene.camera);
  bool hasNearCap = false;
  for (const auto& f : vol.solid.faces()) hasNearCap |= f.tag == FACE_NEAR_PLANE;
  EXPECT_TRUE(hasNearCap);
  const auto v = surfsup::validate(vol.solid.toPolyhedron(), "volume");
  EXPECT_TRUE(v.closed && v.outward && v.convex);
}

TEST(ShadowVolume, SourceAtInfinityExtrudesAlongTheRays) {
  SceneFixture fx;
  fx.floor(20.0);
  fx.box("cube", {2, 2, 2});
  fx.camera({0, -12, 6}, {0, 0, 0});
  fx.infiniteLight("sun", {1, 0, -1});
  const Scene scene = fx.build();
  PointSource ps;
  ps.atInfinity = true;
  ps.direction = glm::normalize(Vec3(1, 0, -1));
  const ShadowVolume vol =
      buildShadowVolume(scene.objects[1], ps, volumeBounds(scene), scene.camera);
  // The top face and the -x face are lit; the shadow on the floor runs from x = 1 to x = 3.
  EXPECT_TRUE(insideSolid(vol.solid, {2.9, 0.0, 0.0}));
  EXPECT_FALSE(insideSolid(vol.solid, {3.1, 0.0, 0.0}));
  EXPECT_FALSE(insideSolid(vol.solid, {2.0, 1.1, 0.0}));
}

}  // namespace
}  // namespace tempus
