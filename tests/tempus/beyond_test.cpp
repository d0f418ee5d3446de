// The options beyond 1984, each against an independent answer (the beyond-1984 issue's tests):
// the union fusion and counted volumes against the ray caster on overlapping and non-convex
// casters, the eye inside volumes and volumes crossing the near plane; random and stratified sets
// against the exactly visible fraction; and where Max and union differ.
#include <bit>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <surfsup/reader.h>
#include <tempus/encode8.h>
#include <tempus/inspect.h>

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
        planes.push_back(l.atInfinity() ? sup::shadowPlanesAtInfinity(c, l.direction)
                                        : sup::shadowPlanes(c, p));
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
        std::vector<std::uint32_t> bits(std::size_t(b.unionSets.words(int(l))));
        for (std::size_t k = 0; k < bits.size(); ++k) bits[k] = b.blockedWord(int(l), i, int(k));
        const bool sameBits = want == bits;
        if ((got != count || !sameBits) && !near) {
          bad = true;
          ADD_FAILURE() << "cell (" << x << ", " << y << ") object " << b.object[i] << " light "
                        << l << ": darkness " << got << ", ray cast " << count;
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
  auto& sheet =
      fx.add("sheet", surfsup::primitives::rectangle(2, 1.5),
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
    std::printf("n = %d: random %.5f (bound %.5f), stratified %.5f (ratio %.2f)\n", n, err[0],
                bound, err[1], err[1] / err[0]);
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
    for (const Vec3& p : pts)
      planes.push_back(sup::shadowPlanes(rm.scene.objects[std::size_t(c)].mesh, p));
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
  std::erase_if(opaque.table.options,
                [](const auto& o) { return o.name == "transparent-shadows"; });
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
  EXPECT_NE(fx.buildErrors().find(
                "option light-shading points needs the set of blocked point sources of every "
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

// The coarse sphere of docs/conformance.md (scenes/beyond/terminator.surf: 12 bands of 24
// segments under one point light), with a specular term and, on request, a small box between the
// light and the sphere that shadows part of it.
SceneFixture terminatorScene(bool smooth, bool blocker) {
  SceneFixture fx;
  surfsup::Diagnostics d;
  EXPECT_TRUE(
      surfsup::load(std::string(TEMPUS_SOURCE_DIR) + "/scenes/beyond/terminator.surf", fx.table, d))
      << d.str();
  for (surfsup::Instance& inst : fx.table.instances) {
    if (inst.name != "ball") continue;
    inst.material.specular = 0.3;
    inst.material.glossiness = 12.0;
  }
  if (blocker) fx.box("blocker", {0.3, 0.3, 0.3}, 2.4, -0.6, 2.35);
  if (smooth) fx.option("terminator", "smooth");
  return fx;
}

// The unshadowed Phong value at P with unit normal N, lit by the scene's one point light: the
// formula of docs/renderer.md written out again here, per channel.
Vec3 unshadowedPhong(const Scene& scene, const SceneMaterial& m, const Vec3& P, const Vec3& N) {
  const SceneLight& light = scene.lights[0];
  Vec3 I = scene.ambient * m.ka * m.colour;
  const Vec3 toLight = light.position - P;
  const double d = glm::length(toLight);
  const Vec3 L = toLight / d;
  const double LN = glm::dot(L, N);
  if (LN > 0.0) {
    const Vec3 R = 2.0 * LN * N - L;
    const double RE = std::max(0.0, glm::dot(R, glm::normalize(scene.camera.eye() - P)));
    const Vec3 specular(m.specular * std::pow(RE, m.glossiness));
    I += light.intensity / (scene.c + d) * (m.kd * m.colour * LN + specular);
  }
  return I;
}

// How far the sphere's cells fall below their unshadowed Phong codes, over the cells no other
// object blocks from the light (by the ray caster, away from the blocker's shadow planes).
struct TerminatorCodes {
  int sphereCells = 0, blocked = 0, compared = 0, darker = 0, worst = 0, offByMoreThanOne = 0;
};

TerminatorCodes compareWithPhong(SceneFixture& fx) {
  TerminatorCodes t;
  const Scene scene = fx.build();
  CollectSink sink;
  RenderOptions ro;
  ro.threads = 2;
  renderFrame(scene, prepareFrame(scene), sink, ro);
  int ball = -1;
  std::vector<surfsup::Polyhedron> others;
  std::vector<sup::ShadowPlanes> planes;
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    if (scene.objects[o].name == "ball")
      ball = int(o);
    else if (scene.objects[o].casts)
      others.push_back(scene.objects[o].mesh);
  }
  for (const auto& c : others) planes.push_back(sup::shadowPlanes(c, scene.lights[0].position));
  const sup::CasterSet blockers(sup::facePolygons(others));
  const double scale = std::max(1.0, scene.bounds.diagonal());
  for (int y = 0; y < scene.height; ++y) {
    for (int x = 0; x < scene.width; ++x) {
      const BufferBox& b = sink.boxAt(x, y);
      const std::size_t i = b.index(x, y);
      if (b.object[i] != ball) continue;
      ++t.sphereCells;
      bool near = false;
      for (const auto& sp : planes) {
        near |= sup::distanceToNearestSideFace(b.P[i], sp) < EXCLUSION_RELATIVE * scale;
      }
      if (near) continue;
      if (sup::segmentBlocked(b.P[i], scene.lights[0].position, blockers)) {
        ++t.blocked;
        continue;
      }
      const Vec3 want =
          unshadowedPhong(scene, scene.objects[std::size_t(ball)].material, b.P[i], b.N[i]);
      int loss = 0, off = 0;
      for (int k = 0; k < 3; ++k) {
        const int code = encode8(b.intensity[i][k]), wanted = encode8(want[k]);
        loss = std::max(loss, wanted - code);
        off = std::max(off, std::abs(wanted - code));
      }
      ++t.compared;
      t.darker += loss > 1;
      t.worst = std::max(t.worst, loss);
      t.offByMoreThanOne += off > 1;
    }
  }
  return t;
}

// Under `terminator smooth` every cell of the coarse sphere that no other object blocks has the
// code of the unshadowed Phong value from its interpolated normal, within 1 code. By default the
// cells whose face is turned from the light while their normal is not lose light: the band
// docs/conformance.md shows and counts.
TEST(Beyond, SmoothTerminatorGivesThePhongValueOnACoarseSphere) {
  SceneFixture smooth = terminatorScene(true, true);
  const TerminatorCodes s = compareWithPhong(smooth);
  SceneFixture faces = terminatorScene(false, true);
  const TerminatorCodes f = compareWithPhong(faces);
  std::printf(
      "smooth: %d sphere cells, %d blocked by the box, %d compared, %d off by more than 1\n"
      "faces: %d darker by more than 1 code, by up to %d\n",
      s.sphereCells, s.blocked, s.compared, s.offByMoreThanOne, f.darker, f.worst);
  EXPECT_GT(s.compared, 10000);
  EXPECT_GT(s.blocked, 100);
  EXPECT_EQ(s.offByMoreThanOne, 0);
  EXPECT_GT(f.darker, 200);
  // Flat faces keep their faces' orientation: the box and the floor are the same either way.
  EXPECT_EQ(f.blocked, s.blocked);
}

// The numbers docs/conformance.md gives for its picture (the scene as it is, no blocker).
TEST(Beyond, TheDefaultTerminatorBandsACoarseSphere) {
  SceneFixture faces = terminatorScene(false, false);
  const TerminatorCodes f = compareWithPhong(faces);
  SceneFixture smooth = terminatorScene(true, false);
  const TerminatorCodes s = compareWithPhong(smooth);
  std::printf("faces: %d of %d sphere cells darker by more than 1 code, by up to %d; smooth: %d\n",
              f.darker, f.sphereCells, f.worst, s.darker);
  EXPECT_EQ(f.sphereCells, 20094);
  EXPECT_EQ(f.darker, 279);
  EXPECT_EQ(f.worst, 23);
  EXPECT_EQ(s.darker, 0);
}

// The point sources inspect --trace reports as blocked at a cell of the sphere, under either
// terminator, are as many as the cell's darkness level, also on the band where they differ.
TEST(Beyond, InspectTracesTheTerminatorAsItIsDecided) {
  struct Counting : ShadowTrace {
    int blocked = 0;
    void pointSourceDone(int, int, bool b) override { blocked += b; }
  };
  SceneFixture smoothFx = terminatorScene(true, false), facesFx = terminatorScene(false, false);
  const Scene smooth = smoothFx.build(), faces = facesFx.build();
  const FrameGeometry gs = prepareFrame(smooth), gf = prepareFrame(faces);
  int band = 0, cells = 0;
  for (int y = 40; y < 220; y += 3) {
    for (int x = 40; x < 220; x += 3) {
      Counting ts, tf;
      ts.x = tf.x = x;
      ts.y = tf.y = y;
      const BufferBox bs = renderCell(smooth, gs, x, y, &ts), bf = renderCell(faces, gf, x, y, &tf);
      if (bs.object[0] != 1) continue;  // the ball
      const int dls = (bs.flags[0] & SF_EXISTS) ? int(bs.darkness[0]) : 0;
      const int dlf = (bf.flags[0] & SF_EXISTS) ? int(bf.darkness[0]) : 0;
      EXPECT_EQ(ts.blocked, dls) << x << ", " << y;
      EXPECT_EQ(tf.blocked, dlf) << x << ", " << y;
      band += dls != dlf;
      ++cells;
    }
  }
  EXPECT_GT(cells, 1000);
  EXPECT_GT(band, 5);
}

TEST(Beyond, SmoothTerminatorIsNotForCountedVolumes) {
  SceneFixture fx = terminatorScene(true, false);
  fx.option("volumes", "counting");
  EXPECT_NE(fx.buildErrors().find(
                "option terminator smooth decides a caster's own cells by their normals, which "
                "'option volumes counting' decides by counting: give only one of them"),
            std::string::npos);
}

}  // namespace
}  // namespace tempus
