// The options beyond 1984, each against an independent answer (the beyond-1984 issue's tests):
// the union fusion and counted volumes against the ray caster on overlapping and non-convex
// casters, the eye inside volumes and volumes crossing the near plane; random and stratified sets
// against the exactly visible fraction; and where Max and union differ.
#include <bit>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "scene_fixture.h"
#include "shapes.h"
#include "support/polygon.h"
#include "support/raycast.h"
#include "support/shadow_planes.h"
#include "support/visible_fraction.h"

namespace tempus {
namespace {

using testing::CollectSink;
using testing::SceneFixture;
namespace sup = tests::support;

constexpr double EXCLUSION_RELATIVE = 1e-6;

struct Rendered {
  Scene scene;
  CollectSink sink;
};

void render(SceneFixture& fx, Rendered& r) {
  r.scene = fx.build();
  RenderOptions ro;
  ro.threads = 2;
  renderFrame(r.scene, prepareFrame(r.scene), r.sink, ro);
}

// The darkness under union fusion is the number of point sources that any caster blocks, cell by
// cell, and the records' set bits are exactly the blocked ones.
void expectUnionEqualsRayCast(SceneFixture& fx) {
  fx.option("fusion", "union");
  Rendered r;
  render(fx, r);
  const Scene& scene = r.scene;
  std::vector<surfsup::Polyhedron> casters, closedParts;
  for (const SceneObject& o : scene.objects) {
    if (!o.casts) continue;
    casters.push_back(o.mesh);
    if (o.parts.empty()) closedParts.push_back(o.mesh);
    for (const CasterPart& part : o.parts) closedParts.push_back(part.mesh);
  }
  const sup::CasterSet all(sup::facePolygons(casters));
  std::vector<sup::ShadowPlanes> planes;
  for (const auto& c : closedParts)
    for (const SceneLight& l : scene.lights)
      for (const Vec3& p : l.points) {
        planes.push_back(l.atInfinity() ? sup::shadowPlanesAtInfinity(c, l.direction) : sup::shadowPlanes(c, p));
      }
  const double scale = std::max(1.0, scene.bounds.diagonal());
  int compared = 0, excluded = 0, shadowed = 0;
  for (int y = 0; y < scene.height; ++y) {
    for (int x = 0; x < scene.width; ++x) {
      const BufferBox& b = r.sink.boxAt(x, y);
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
      bool any = false, bad = false;
      for (std::size_t l = 0; l < scene.lights.size(); ++l) {
        const SceneLight& light = scene.lights[l];
        std::vector<std::uint32_t> want;
        if (light.atInfinity()) {
          want = {sup::rayBlocked(P, light.direction, all) ? 1u : 0u};
        } else {
          want = sup::blockedBits(P, light.points, all);
        }
        int count = 0;
        for (auto w : want) count += std::popcount(w);
        any |= count > 0;
        const std::size_t rec = b.record(int(l), i);
        const int got = (b.flags[rec] & SF_EXISTS) ? int(b.darkness[rec]) : 0;
        std::vector<std::uint32_t> bits(std::size_t(b.bitWords[l]));
        for (std::size_t k = 0; k < bits.size(); ++k) bits[k] = b.blockedWord(int(l), i, int(k));
        const bool sameBits = want == bits;
        if ((got != count || !sameBits) && !near) {
          bad = true;
          ADD_FAILURE() << "cell (" << x << ", " << y << ") object " << b.object[i] << " light " << l
                        << ": darkness " << got << ", ray cast " << count;
        }
      }
      (void)bad;
      if (near) {
        ++excluded;
      } else {
        ++compared;
      }
      shadowed += any;
    }
  }
  std::printf("compared %d, excluded %d, in shadow %d\n", compared, excluded, shadowed);
  EXPECT_GT(shadowed, 100);
  EXPECT_LT(excluded, 0.005 * shadowed);
}

TEST(Beyond, UnionEqualsTheRayCastWithOverlappingCasters) {
  SceneFixture fx(112, 112);
  fx.floor(24.0);
  fx.box("a", {2, 2, 1.5});
  fx.box("b", {1.2, 1.2, 0.4}, 0.8, 0.5, 2.6);
  fx.add("ball", surfsup::primitives::sphere(6, 10, 0.7), testing::translate({-1.2, 0.8, 2.4}));
  fx.box("c", {0.8, 3, 0.3}, -0.5, -0.5, 3.5);
  fx.camera({3, -9, 7}, {0, 0, 1}, 50.0);
  fx.squareLight("L", 2.0, {0, 0, 7}, 40, surfsup::Sampling::Random, 6);
  fx.pointLight("p", {-3, 2, 8});
  expectUnionEqualsRayCast(fx);
}

TEST(Beyond, CountingShadowsAnLShapeAndATorusIncludingThemselves) {
  SceneFixture fx(112, 112);
  fx.floor(24.0);
  fx.add("ell", testing::lShape(1.0, 1.2), testing::translate({-2.5, -0.5, 0}));
  fx.add("ring", testing::torus(1.2, 0.35, 18, 10),
         testing::translate({1.2, 0.6, 1.4}) * glm::rotate(glm::dmat4(1.0), 0.5, Vec3(1, 0.3, 0)));
  fx.camera({2, -8, 6}, {0, 0, 0.8}, 55.0);
  fx.squareLight("L", 1.5, {0.5, 0.5, 6}, 24, surfsup::Sampling::Random, 8);
  fx.infiniteLight("sun", {0.4, -0.2, -1});
  fx.option("volumes", "counting");
  expectUnionEqualsRayCast(fx);
}

TEST(Beyond, CountingWithTheEyeInsideVolumes) {
  SceneFixture fx(96, 96);
  fx.floor(24.0);
  fx.add("ring", testing::torus(1.5, 0.5, 16, 8), testing::translate({0, 0, 3}));
  fx.add("ell", testing::lShape(1.0, 0.5), testing::translate({-1, -1, 2.0}));
  // Under the ring and the L, looking at the floor beneath them.
  fx.camera({0.2, -1.6, 0.8}, {0.5, 1.0, 0}, 80.0, {0, 0, 1}, 0.02);
  fx.pointLight("lamp", {0, -1.5, 7});
  fx.squareLight("L", 1.0, {0, -1, 7}, 12, surfsup::Sampling::Random, 1);
  fx.option("volumes", "counting");
  expectUnionEqualsRayCast(fx);
}

TEST(Beyond, CountingWithVolumesCrossingTheNearPlane) {
  SceneFixture fx(96, 96);
  fx.floor(24.0);
  fx.add("ell", testing::lShape(1.0, 2.0), testing::translate({-1, -1, 0}));
  fx.camera({1.3, -1.2, 0.6}, {-1, 3, 0}, 80.0, {0, 0, 1}, 0.5);
  fx.pointLight("lamp", {0.3, 0.2, 8});
  fx.option("volumes", "counting");
  expectUnionEqualsRayCast(fx);
}

TEST(Beyond, PastedOpenSurfacesCastLikeFlatSolids) {
  SceneFixture fx(96, 96);
  fx.floor(24.0);
  auto& sheet = fx.add("sheet", surfsup::primitives::rectangle(2, 1.5),
                       testing::translate({0, 0, 2}) * glm::rotate(glm::dmat4(1.0), 0.3, Vec3(1, 0, 0)));
  sheet.castsShadows = true;
  sheet.castsGiven = true;
  fx.camera({2, -8, 6}, {0, 0, 0}, 50.0);
  fx.squareLight("L", 1.0, {0.5, 0, 6}, 16, surfsup::Sampling::Random, 2);
  fx.option("open-casters", "paste");
  expectUnionEqualsRayCast(fx);
}

TEST(Beyond, PastedOpenMeshesNeedCountingUnderThePapersVolumes) {
  SceneFixture fx(96, 96);
  fx.floor(24.0);
  // An open box (no lid): five faces, pasted into five flat parts, not one convex solid.
  surfsup::Polyhedron cup = surfsup::primitives::box(1, 1, 1);
  cup.faces.erase(cup.faces.begin() + 1);
  auto& inst = fx.add("cup", cup, testing::translate({0, 0, 1}));
  inst.castsShadows = true;
  inst.castsGiven = true;
  fx.camera({-2, -6, 6}, {0.5, 0.5, 0.5}, 40.0);
  fx.pointLight("p", {1.7, 1.1, 4});
  fx.option("open-casters", "paste");
  EXPECT_NE(fx.buildErrors().find("object 'cup' is not convex"), std::string::npos);
  fx.option("volumes", "counting");
  expectUnionEqualsRayCast(fx);
}

// Random and stratified sets against the exactly visible fraction of a square light: random within
// 1.5 sqrt(mean f(1-f)/n), stratified at most 0.7 times the random error at n >= 64.
TEST(Beyond, StratifiedSetsBeatRandomOnes) {
  const auto build = [](int n, surfsup::Sampling sampling, std::uint64_t seed) {
    SceneFixture fx(64, 64);
    fx.floor(20.0);
    fx.box("box", {2, 2, 1});
    fx.camera({0, -3, 9}, {0, 0, 0}, 45.0);
    fx.squareLight("L", 1.4, {0, 0, 2.0}, n, sampling, seed);
    fx.option("fusion", "union");
    return fx;
  };
  SceneFixture probe = build(1, surfsup::Sampling::Random, 1);
  Rendered pr;
  render(probe, pr);
  const surfsup::Polyhedron& light = probe.table.lights[0].shape;
  const std::vector<surfsup::Polyhedron> casters{pr.scene.objects[1].mesh};
  std::vector<std::pair<std::pair<int, int>, double>> penumbra;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const BufferBox& b = pr.sink.boxAt(x, y);
      const std::size_t i = b.index(x, y);
      if (b.object[i] != 0) continue;
      const double f = sup::visibleFraction(b.P[i], light, casters);
      if (f > 0.0 && f < 1.0) penumbra.push_back({{x, y}, f});
    }
  ASSERT_GT(penumbra.size(), 200u);
  for (int n : {16, 64, 256, 1024}) {
    double err[2] = {0, 0};
    double var = 0;
    int count = 0;
    for (int s = 0; s < 2; ++s) {
      const auto sampling = s == 0 ? surfsup::Sampling::Random : surfsup::Sampling::Stratified;
      double sq = 0;
      int k = 0;
      for (std::uint64_t seed = 1; seed <= 8; ++seed) {
        SceneFixture fx = build(n, sampling, seed);
        Rendered r;
        render(fx, r);
        for (const auto& [xy, f] : penumbra) {
          const BufferBox& b = r.sink.boxAt(xy.first, xy.second);
          const std::size_t i = b.index(xy.first, xy.second);
          const double dl = (b.flags[i] & SF_EXISTS) ? b.darkness[i] : 0.0;
          const double e = (1.0 - dl / n) - f;
          sq += e * e;
          ++k;
          if (s == 0) {
            var += f * (1 - f);
            ++count;
          }
        }
      }
      err[s] = std::sqrt(sq / k);
    }
    const double bound = 1.5 * std::sqrt(var / count / n);
    std::printf("n = %d: random %.5f (bound %.5f), stratified %.5f (ratio %.2f)\n", n, err[0], bound,
                err[1], err[1] / err[0]);
    EXPECT_LE(err[0], bound) << n;
    if (n >= 64) {
      EXPECT_LE(err[1], 0.7 * err[0]) << n;
    }
  }
}

// Two boxes blocking different parts of one light: Max and union differ by exactly
// |A u B| - max(|A|, |B|) at every cell, where A and B are the point sources each box blocks.
TEST(Beyond, MaxAndUnionDifferExactlyWhereTheoryPutsIt) {
  const auto build = [](const char* fusion) {
    SceneFixture fx(96, 96);
    fx.floor(24.0);
    fx.box("left", {1, 1, 1}, -0.8, 0, 2);
    fx.box("right", {1, 1, 1}, 0.8, 0, 2);
    fx.camera({0, -7, 7}, {0, 0, 0}, 45.0);
    fx.squareLight("L", 2.5, {0, 0, 6}, 32, surfsup::Sampling::Random, 12);
    fx.option("fusion", fusion);
    return fx;
  };
  SceneFixture fm = build("max"), fu = build("union");
  Rendered rm, ru;
  render(fm, rm);
  render(fu, ru);
  const sup::CasterSet left(sup::facePolygons(rm.scene.objects[1].mesh));
  const sup::CasterSet right(sup::facePolygons(rm.scene.objects[2].mesh));
  const auto& pts = rm.scene.lights[0].points;
  std::vector<sup::ShadowPlanes> planes;
  for (int c = 1; c <= 2; ++c)
    for (const Vec3& p : pts) planes.push_back(sup::shadowPlanes(rm.scene.objects[std::size_t(c)].mesh, p));
  int differing = 0, onlyOne = 0;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 96; ++x) {
      const BufferBox& bm = rm.sink.boxAt(x, y);
      const BufferBox& bu = ru.sink.boxAt(x, y);
      const std::size_t i = bm.index(x, y);
      if (bm.object[i] != 0) continue;
      const Vec3 P = bm.P[i];
      bool near = false;
      for (const auto& sp : planes) near |= sup::distanceToNearestSideFace(P, sp) < 1e-6 * 24;
      if (near) continue;
      const auto a = sup::blockedBits(P, pts, left), b = sup::blockedBits(P, pts, right);
      const int na = std::popcount(a[0]), nb = std::popcount(b[0]), nu = std::popcount(a[0] | b[0]);
      const int dm = (bm.flags[i] & SF_EXISTS) ? int(bm.darkness[i]) : 0;
      const int du = (bu.flags[i] & SF_EXISTS) ? int(bu.darkness[i]) : 0;
      ASSERT_EQ(dm, std::max(na, nb)) << x << "," << y;
      ASSERT_EQ(du, nu) << x << "," << y;
      ASSERT_EQ(du - dm, nu - std::max(na, nb)) << x << "," << y;
      if (du != dm) ++differing;
      if ((na > 0) != (nb > 0)) {
        ++onlyOne;
        ASSERT_EQ(du, dm);
      }
    }
  EXPECT_GT(differing, 50);
  EXPECT_GT(onlyOne, 50);
}

}  // namespace
}  // namespace tempus

namespace tempus {
namespace {

// Transparent casters with `transparent-shadows attenuate`: behind one sheet of transmittance t a
// point source passes t of its light, behind two t1 t2; the records' dl is n minus that.
TEST(Beyond, TransparentCastersAttenuateByTheirTransmittance) {
  SceneFixture fx(64, 64);
  auto& floor = fx.floor(24.0);
  floor.material.ka = 0.0;
  auto& a = fx.box("glassA", {3, 3, 0.1}, 0, 0, 2.0);
  a.material.transmittance = 0.5;
  auto& b = fx.box("glassB", {3, 1, 0.1}, 0, 0.8, 3.0);
  b.material.transmittance = 0.4;
  fx.camera({0, -1, 12}, {0, 0, 0}, 12.0);
  fx.pointLight("lamp", {0, 0, 8});
  fx.option("fusion", "union");
  fx.option("transparent-shadows", "attenuate");
  fx.option("c", "1");
  testing::Frame f;
  const Scene scene = fx.build();
  testing::renderInto(scene, f);
  int one = 0, two = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      if (f.object(x, y) != 0) continue;  // floor cells seen through the sheets
      const Vec3 P = f.P(x, y);
      const Vec3 L = scene.lights[0].position - P;
      // The sheets the segment to the light crosses, by where it passes their heights.
      const auto at = [&](double z) { return P + L * ((z - P.z) / L.z); };
      const Vec3 pa = at(2.0), pb = at(3.0);
      const bool inA = std::abs(pa.x) < 1.45 && std::abs(pa.y) < 1.45;
      const bool inB = std::abs(pb.x) < 1.45 && std::abs(pb.y - 0.8) < 0.45;
      const bool clearA = std::abs(pa.x) > 1.55 || std::abs(pa.y) > 1.55;
      const bool clearB = std::abs(pb.x) > 1.55 || std::abs(pb.y - 0.8) > 0.55;
      if (!(inA || clearA) || !(inB || clearB)) continue;  // near an edge
      const double pass = (inA ? 0.5 : 1.0) * (inB ? 0.4 : 1.0);
      EXPECT_NEAR(f.at("light0.dl", x, y), 1.0 - pass, 1e-6) << x << "," << y;
      one += inA != inB;
      two += inA && inB;
    }
  }
  EXPECT_GT(one, 50);
  EXPECT_GT(two, 50);
  // Without attenuation the same sheets block fully.
  SceneFixture opaque = fx;
  std::erase_if(opaque.table.options, [](const auto& o) { return o.name == "transparent-shadows"; });
  testing::Frame g;
  testing::renderInto(opaque.build(), g);
  EXPECT_EQ(g.dl(0, 32, 32), 1);
}

TEST(Beyond, AttenuationAndPerPointShadingNeedTheUnionFusion) {
  SceneFixture fx(32, 32);
  fx.floor(24.0);
  fx.box("box", {1, 1, 1});
  fx.camera({0, -8, 6}, {0, 0, 0});
  fx.squareLight("L", 1.0, {0, 0, 6}, 8);
  fx.option("light-shading", "points");
  EXPECT_NE(fx.buildErrors().find("option light-shading points needs the set of blocked point sources of every "
                                  "cell: add 'option fusion union'"),
            std::string::npos);
}

// Per-point-source shading: each unblocked point source adds (I/n)/(c + d_k) (kd C L_k.N) with its
// own direction and distance; with the centroid (the default) the sum is over one direction.
TEST(Beyond, PerPointShadingSumsTheUnblockedPointSources) {
  SceneFixture fx(48, 48);
  auto& floor = fx.floor(24.0);
  floor.material.ka = 0.0;
  floor.material.kd = 1.0;
  fx.box("box", {1, 1, 1}, 0.8, 0.3);
  fx.camera({0, -6, 8}, {0, 0, 0}, 50.0);
  fx.squareLight("L", 2.0, {0, 0, 3}, 16, surfsup::Sampling::Random, 5);
  fx.option("fusion", "union");
  fx.option("light-shading", "points");
  fx.option("c", "1");
  const Scene scene = fx.build();
  CollectSink sink;
  RenderOptions ro;
  renderFrame(scene, prepareFrame(scene), sink, ro);
  const SceneLight& light = scene.lights[0];
  int checked = 0, partly = 0;
  for (int y = 0; y < 48; y += 2) {
    for (int x = 0; x < 48; x += 2) {
      const BufferBox& b = sink.boxAt(x, y);
      const std::size_t i = b.index(x, y);
      if (b.object[i] != 0) continue;
      double want = 0.0;
      int blocked = 0;
      for (int k = 0; k < light.n(); ++k) {
        if (b.blocked(0, i, k)) {
          ++blocked;
          continue;
        }
        const Vec3 toL = light.points[std::size_t(k)] - b.P[i];
        const double d = glm::length(toL);
        want += (1.0 / light.n()) / (1.0 + d) * std::max(0.0, glm::dot(toL / d, b.N[i]));
      }
      partly += blocked > 0 && blocked < light.n();
      EXPECT_NEAR(b.intensity[i].x, want, 1e-12) << x << "," << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
  EXPECT_GT(partly, 5);
}

}  // namespace
}  // namespace tempus
