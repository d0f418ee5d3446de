// The renderer against the independent answers in tests/support (issue tests 5, 6 and 8): a ray
// caster sharing no code with tempus, and the exactly visible fraction of a square light.
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "scene_fixture.h"
#include "support/polygon.h"
#include "support/raycast.h"
#include "support/shadow_planes.h"
#include "support/visible_fraction.h"

namespace tempus {
namespace {

using testing::CollectSink;
using testing::SceneFixture;
namespace sup = tests::support;

// Cells whose P lies within this distance (relative to the scene's size) of a shadow volume's side
// face are excluded from the comparison: there the answer is a tie between the renderer's plane
// test and the ray caster's tolerance.
constexpr double EXCLUSION_RELATIVE = 1e-6;

struct Comparison {
  int compared = 0;
  int excluded = 0;
  int shadowed = 0;  // compared or excluded cells with a ray-cast count > 0
  int mismatches = 0;
};

// The paper's darkness by ray casting: per light, the Max over casters of the number of point
// sources each caster blocks on its own (the Max rule), compared with the renderer's records.
Comparison compareWithRayCaster(const Scene& scene, const CollectSink& sink) {
  Comparison c;
  std::vector<int> casters;
  std::vector<sup::CasterSet> sets;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (!scene.objects[i].casts) continue;
    casters.push_back(int(i));
    sets.emplace_back(sup::facePolygons(scene.objects[i].mesh));
  }
  // The shadow-face planes of every (caster, point source).
  std::vector<sup::ShadowPlanes> planes;
  for (int ci : casters) {
    for (const SceneLight& l : scene.lights) {
      for (const Vec3& p : l.points) {
        planes.push_back(
            l.atInfinity()
                ? sup::shadowPlanesAtInfinity(scene.objects[std::size_t(ci)].mesh, l.direction)
                : sup::shadowPlanes(scene.objects[std::size_t(ci)].mesh, p));
      }
    }
  }
  const double scale = std::max(1.0, scene.bounds.diagonal());
  for (int y = 0; y < scene.height; ++y) {
    for (int x = 0; x < scene.width; ++x) {
      const BufferBox& b = sink.boxAt(x, y);
      const std::size_t i = b.index(x, y);
      if (b.object[i] < 0) continue;
      const Vec3 P = b.P[i];
      bool near = false;
      for (const auto& sp : planes) {
        if (sup::distanceToNearestSideFace(P, sp) < EXCLUSION_RELATIVE * scale) {
          near = true;
          break;
        }
      }
      bool anyShadow = false;
      bool mismatch = false;
      for (std::size_t l = 0; l < scene.lights.size(); ++l) {
        const SceneLight& light = scene.lights[l];
        int want = 0;
        for (const sup::CasterSet& set : sets) {
          int count = 0;
          if (light.atInfinity()) {
            count = sup::rayBlocked(P, light.direction, set) ? 1 : 0;
          } else {
            count = sup::blockedCount(P, light.points, set);
          }
          want = std::max(want, count);
        }
        anyShadow |= want > 0;
        const int got =
            (b.flags[b.record(int(l), i)] & SF_EXISTS) ? int(b.darkness[b.record(int(l), i)]) : 0;
        if (got != want) {
          mismatch = true;
          if (!near) {
            ADD_FAILURE() << "cell (" << x << ", " << y << ") object " << b.object[i] << " face "
                          << b.face[i] << " light " << l << ": darkness " << got << ", ray cast "
                          << want << " P " << P.x << " " << P.y << " " << P.z;
          }
        }
      }
      if (near) {
        ++c.excluded;
      } else {
        ++c.compared;
        c.mismatches += mismatch;
      }
      c.shadowed += anyShadow;
    }
  }
  return c;
}

Comparison renderAndCompare(SceneFixture& fx) {
  const Scene scene = fx.build();
  CollectSink sink;
  const FrameGeometry g = prepareFrame(scene);
  RenderOptions ro;
  ro.threads = 2;
  renderFrame(scene, g, sink, ro);
  const Comparison c = compareWithRayCaster(scene, sink);
  EXPECT_EQ(c.mismatches, 0);
  EXPECT_GT(c.shadowed, 100);
  // The excluded cells stay under 0.5% of the cells in shadow.
  EXPECT_LT(c.excluded, 0.005 * c.shadowed) << c.excluded << " excluded of " << c.shadowed;
  return c;
}

// 5. Several convex casters, a distributed light, a point source and a source at infinity.
TEST(Oracle, DarknessEqualsTheRayCastCountEverywhere) {
  SceneFixture fx(128, 128);
  fx.floor(24.0);
  fx.box("a", {2, 2, 2});
  fx.box("b", {1, 3, 1}, 2.6, 1.0);
  fx.add("ball", surfsup::primitives::sphere(6, 10, 0.8), testing::translate({-2.4, -1.2, 1.6}));
  fx.add("prism", surfsup::primitives::prism(6, 0.7, 2.5),
         testing::translate({-1.5, 2.5, 1.25}) * glm::rotate(glm::dmat4(1.0), 0.4, Vec3(0, 0, 1)));
  fx.box("lid", {1.2, 1.2, 0.2}, 0.3, -0.4, 3.0);
  fx.camera({4, -10, 7}, {0, 0, 1}, 50.0);
  fx.squareLight("L", 1.5, {-1, 1, 8}, 16, surfsup::Sampling::Random, 4);
  fx.pointLight("p", {5, -3, 9}, 0.6);
  fx.infiniteLight("sun", {0.3, 0.5, -1}, 0.3);
  const Comparison c = renderAndCompare(fx);
  std::printf("compared %d cells, %d excluded, %d in shadow\n", c.compared, c.excluded, c.shadowed);
}

// 8a. The eye inside the box's umbra, looking at the floor. The box's top is at z = 3 and the
// light 3 above it, so at the eye's height 0.8 every point source's volume reaches beyond x = 2.2;
// the eye at x = 2.0 stands inside all of them, and the near plane cuts every volume.
TEST(Oracle, EyeInsideTheUmbra) {
  SceneFixture fx(96, 96);
  fx.floor(24.0);
  fx.box("box", {3, 3, 3});
  fx.camera({2.0, 0.0, 0.8}, {2.6, -1.5, 0}, 70.0, {0, 0, 1}, 0.01);
  fx.pointLight("lamp", {0, 0, 6});
  fx.squareLight("L", 1.0, {0, 0, 6.0}, 8, surfsup::Sampling::Random, 2);
  renderAndCompare(fx);
}

// 8b. A caster behind the camera whose shadow is in view.
TEST(Oracle, CasterBehindTheCamera) {
  SceneFixture fx(96, 96);
  fx.floor(30.0);
  fx.box("behind", {3, 1, 1}, 0, -10, 2.5);
  fx.box("front", {1, 1, 1}, 2, 2);
  fx.camera({0, -8, 4}, {0, 0, 0}, 60.0);
  fx.pointLight("lamp", {0, -14, 5});
  renderAndCompare(fx);
}

// 8c. A volume crossing the near plane: the eye stands just outside the box's volume and looks
// along it, with a near plane far enough that it slices the volume.
TEST(Oracle, VolumeCrossingTheNearPlane) {
  SceneFixture fx(96, 96);
  fx.floor(30.0);
  fx.box("box", {2, 2, 2});
  fx.camera({1.45, -1.0, 0.5}, {-1, 3, 0}, 80.0, {0, 0, 1}, 0.5);
  fx.pointLight("lamp", {0, 0, 8});
  fx.squareLight("L", 1.0, {0, 0, 8}, 8, surfsup::Sampling::Random, 3);
  const Scene scene = fx.build();
  // The near plane really cuts a volume.
  FrameOptions fo;
  fo.keepSolids = true;
  const FrameGeometry g = prepareFrame(scene, fo);
  bool cut = false;
  for (const auto& v : g.solids)
    for (const auto& f : v.solid.faces()) cut |= f.tag == FACE_NEAR_PLANE;
  EXPECT_TRUE(cut);
  renderAndCompare(fx);
}

// 6. A square light over a box: 1 - dl/n approaches the exactly visible fraction f. Over the
// penumbra cells, averaged over 8 seeds, the RMS error is at most 1.5 sqrt(mean f(1-f)/n) at
// n = 16, 64 and 256, and smaller at 256 than at 16.
TEST(Oracle, PenumbraConvergesToTheVisibleFraction) {
  const auto build = [](int n, std::uint64_t seed) {
    SceneFixture fx(96, 96);
    fx.floor(20.0);
    fx.box("box", {2, 2, 1});
    fx.camera({0, -3, 9}, {0, 0, 0}, 45.0);
    fx.squareLight("L", 1.4, {0, 0, 2.0}, n, surfsup::Sampling::Random, seed);
    return fx;
  };
  // The exact fraction per floor cell, from the first render's P (the same for every seed).
  SceneFixture probe = build(1, 1);
  const Scene probeScene = probe.build();
  CollectSink probeSink;
  renderFrame(probeScene, prepareFrame(probeScene), probeSink, RenderOptions{});
  const surfsup::Polyhedron& light = probe.table.lights[0].shape;
  const std::vector<surfsup::Polyhedron> casters{probeScene.objects[1].mesh};
  std::vector<std::pair<std::pair<int, int>, double>> penumbra;
  for (int y = 0; y < 96; ++y) {
    for (int x = 0; x < 96; ++x) {
      const BufferBox& b = probeSink.boxAt(x, y);
      const std::size_t i = b.index(x, y);
      if (b.object[i] != 0) continue;
      const double f = sup::visibleFraction(b.P[i], light, casters);
      if (f > 0.0 && f < 1.0) penumbra.push_back({{x, y}, f});
    }
  }
  ASSERT_GT(penumbra.size(), 500u);
  std::vector<double> rms;
  for (int n : {16, 64, 256}) {
    double sq = 0.0, var = 0.0;
    int count = 0;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      SceneFixture fx = build(n, seed);
      const Scene scene = fx.build();
      CollectSink sink;
      RenderOptions ro;
      ro.threads = 2;
      renderFrame(scene, prepareFrame(scene), sink, ro);
      for (const auto& [xy, f] : penumbra) {
        const BufferBox& b = sink.boxAt(xy.first, xy.second);
        const std::size_t i = b.index(xy.first, xy.second);
        const double dl = (b.flags[i] & SF_EXISTS) ? b.darkness[i] : 0.0;
        const double e = (1.0 - dl / n) - f;
        sq += e * e;
        var += f * (1.0 - f);
        ++count;
      }
    }
    const double r = std::sqrt(sq / count);
    const double bound = 1.5 * std::sqrt(var / count / n);
    std::printf("n = %d: RMS error %.4f, bound %.4f\n", n, r, bound);
    EXPECT_LE(r, bound) << "n = " << n;
    rms.push_back(r);
  }
  EXPECT_LT(rms[2], rms[0]);
}

// A light's body never blocks its own point sources: "The light rays emanate from the surface of
// the source", and a cube light shines through itself. Under a unit cube of 60 random points at
// z = 4 over the parallelepiped of Figures 6 to 15, every floor cell's darkness is the ray-cast
// count of the parallelepiped alone. A self-blocking cube (its body a caster of its own points)
// would change the penumbra fraction, the share of the light reaching a cell that the
// parallelepiped takes away, by the numbers docs/conformance.md gives.
TEST(Oracle, ACubeLightShinesThroughItsOwnBody) {
  SceneFixture fx(128, 128);
  fx.floor(20.0);
  fx.box("box", {2, 2, 1});
  fx.camera({-2.2, -7.2, 6.8}, {0.5, -0.2, 0}, 44.0);
  fx.distributedLight("cube", surfsup::primitives::box(1, 1, 1), testing::translate({0, 0, 4}), 60,
                      surfsup::Sampling::Random, 7);
  const Scene scene = fx.build();
  CollectSink sink;
  renderFrame(scene, prepareFrame(scene), sink, RenderOptions{});
  const surfsup::Polyhedron& body = fx.table.lights[0].shape;
  const sup::CasterSet caster(sup::facePolygons(scene.objects[1].mesh));
  const sup::CasterSet cube(sup::facePolygons(body));
  const sup::CasterSet both(
      sup::facePolygons(std::vector<surfsup::Polyhedron>{scene.objects[1].mesh, body}));
  const std::vector<Vec3>& points = scene.lights[0].points;
  std::vector<sup::ShadowPlanes> planes;
  for (const Vec3& p : points) planes.push_back(sup::shadowPlanes(scene.objects[1].mesh, p));
  const int n = int(points.size());
  const double scale = std::max(1.0, scene.bounds.diagonal());
  int floorCells = 0, penumbra = 0;
  double sum = 0.0, most = 0.0;
  for (int y = 0; y < scene.height; ++y) {
    for (int x = 0; x < scene.width; ++x) {
      const BufferBox& b = sink.boxAt(x, y);
      const std::size_t i = b.index(x, y);
      if (b.object[i] != 0) continue;
      const Vec3 P = b.P[i];
      const int dl = (b.flags[i] & SF_EXISTS) ? int(b.darkness[i]) : 0;
      bool near = false;
      for (const auto& sp : planes)
        near |= sup::distanceToNearestSideFace(P, sp) < EXCLUSION_RELATIVE * scale;
      if (!near) {
        EXPECT_EQ(dl, sup::blockedCount(P, points, caster)) << x << ", " << y;
        ++floorCells;
      }
      if (dl == 0 || dl == n) continue;
      // The cube's own body would hide some of its points from every cell of the floor.
      const int self = sup::blockedCount(P, points, cube);
      ASSERT_GT(self, 0) << x << ", " << y;
      const double selfBlocking =
          double(sup::blockedCount(P, points, both) - self) / double(n - self);
      const double difference = std::abs(double(dl) / n - selfBlocking);
      sum += difference;
      most = std::max(most, difference);
      ++penumbra;
    }
  }
  ASSERT_GT(penumbra, 500);
  const double mean = sum / penumbra;
  std::printf(
      "%d floor cells compared; %d in the penumbra: fractions differ by %.4f on average, "
      "%.4f at most\n",
      floorCells, penumbra, mean, most);
  EXPECT_GT(floorCells, 9000);
  EXPECT_NEAR(mean, 0.097, 0.0005);
  EXPECT_NEAR(most, 0.300, 0.0005);
}

}  // namespace
}  // namespace tempus
