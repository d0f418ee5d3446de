// The paper's shadow algorithm against answers worked out independently: hard shadow edges, the
// Figure 3 regions, the Figure 4 Max rule, the Sf/Sb records of one volume, and the caster's own
// faces (issue tests 1, 2, 3, 4 and 7).
#include <functional>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "geometry_answers.h"
#include "scene_fixture.h"
#include <tempus/shadows.h>

namespace tempus {
namespace {

using testing::Aabb;
using testing::Frame;
using testing::SceneFixture;

// Every cell of `object` whose rendered darkness differs from the expected one must lie within one
// pixel of a place where the expected value changes (the analytic edge). Returns the number of
// cells compared.
int expectDarknessUpToEdges(const Frame& f, int light, int object,
                            const std::function<int(const Vec3&)>& expected,
                            int* mismatches = nullptr) {
  const int w = f.records.width(), h = f.records.height();
  std::vector<int> want(std::size_t(w * h), -1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (f.object(x, y) == object) want[std::size_t(y * w + x)] = expected(f.P(x, y));
  int compared = 0, bad = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int e = want[std::size_t(y * w + x)];
      if (e < 0) continue;
      ++compared;
      const int got = f.dl(light, x, y);
      if (got == e) continue;
      ++bad;
      bool nearEdge = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
          const int n = want[std::size_t(yy * w + xx)];
          if (n >= 0 && n != e) nearEdge = true;
        }
      EXPECT_TRUE(nearEdge) << "cell (" << x << ", " << y << ") P " << f.P(x, y).x << " "
                            << f.P(x, y).y << ": darkness " << got << ", expected " << e;
    }
  }
  if (mismatches) *mismatches = bad;
  return compared;
}

// 1. A point source over a box on a floor: the hard shadow's edge lies where the box's projection
// from the light says, within one pixel, at several light positions.
TEST(PaperShadows, HardShadowEdgeMatchesTheProjection) {
  const Aabb box{{-1, -1, 0}, {1, 1, 2}};
  for (const Vec3 light : {Vec3{0, 0, 8}, Vec3{1.5, 0.5, 6}, Vec3{-2, 1, 5}, Vec3{3, -2, 4}}) {
    SceneFixture fx(160, 160);
    fx.floor(24.0);
    fx.box("box", {2, 2, 2});
    fx.camera({0, -11, 12}, {0, 0, 0}, 55.0);
    fx.pointLight("lamp", light);
    Frame f;
    renderInto(fx.build(), f);
    const auto shadow = testing::boxShadowOnFloor(box, light);
    int shadowCells = 0;
    const int n = expectDarknessUpToEdges(f, 0, 0, [&](const Vec3& P) {
      const int in = testing::insideConvex2d(shadow, {P.x, P.y}) ? 1 : 0;
      shadowCells += in;
      return in;
    });
    EXPECT_GT(n, 10000);
    EXPECT_GT(shadowCells, 100) << "light " << light.x << " " << light.y << " " << light.z;
  }
}

// 2. The paper's Figure 3: three point sources l1, l2, l3 and one silhouette; the regions A1 to A5
// get darkness levels 1, 2, 3, 2, 1.
TEST(PaperShadows, Figure3RegionsGetOneTwoThreeTwoOne) {
  SceneFixture fx(200, 120);
  fx.floor(30.0);
  // A long bar (a prism along y) so the situation is two-dimensional in x and z.
  const Aabb bar{{-0.5, -3, 3}, {0.5, 3, 3.5}};
  fx.add("bar", surfsup::primitives::box(1, 6, 0.5), testing::translate({0, 0, 3.25}));
  // L: a 3 x 0.1 rectangle modelled as a lattice of three point sources at x = -1, 0, 1.
  fx.distributedLight("L", surfsup::primitives::rectangle(3.0, 0.1),
                      testing::translate({0, 0, 8}) *
                          glm::rotate(glm::dmat4(1.0), glm::radians(180.0), Vec3(1, 0, 0)),
                      3, surfsup::Sampling::Lattice);
  // Look at the floor beyond the bar's end, where its shadow lies unhidden.
  fx.camera({0, 14, 10}, {0, 4.2, 0}, 22.0);
  const Scene scene = fx.build();
  ASSERT_EQ(scene.lights[0].points.size(), 3u);
  Frame f;
  renderInto(scene, f);
  const auto& pts = scene.lights[0].points;
  expectDarknessUpToEdges(f, 0, 0, [&](const Vec3& P) {
    int count = 0;
    for (const Vec3& l : pts) count += testing::segmentCrossesBox(P, l, bar);
    return count;
  });
  // Along the image row through y = 4.2 the levels read 0, 1, 2, 3, 2, 1, 0.
  const int row = 60;
  std::vector<int> runs;
  for (int x = 0; x < f.records.width(); ++x) {
    if (f.object(x, row) != 0) continue;
    const int d = f.dl(0, x, row);
    if (runs.empty() || runs.back() != d) runs.push_back(d);
  }
  EXPECT_EQ(runs, (std::vector<int>{0, 1, 2, 3, 2, 1, 0}));
}

// 3a. The paper's Figure 4: two objects blocking the same light source. Darkness is the Max of the
// object levels: the larger blocker prevails and no point source is counted twice.
TEST(PaperShadows, Figure4LargerBlockerPrevails) {
  SceneFixture fx(160, 160);
  fx.floor(30.0);
  const Aabb small{{-0.4, -0.4, 4.0}, {0.4, 0.4, 4.3}};
  const Aabb large{{-1.0, -1.0, 2.0}, {1.0, 1.0, 2.4}};
  fx.add("small", surfsup::primitives::box(0.8, 0.8, 0.3), testing::translate({0, 0, 4.15}));
  fx.add("large", surfsup::primitives::box(2.0, 2.0, 0.4), testing::translate({0, 0, 2.2}));
  fx.squareLight("L", 2.0, {0, 0, 8}, 10, surfsup::Sampling::Random, 5);
  fx.camera({0, -9, 7}, {0, 0, 0}, 50.0);
  const Scene scene = fx.build();
  Frame f;
  renderInto(scene, f);
  const auto& pts = scene.lights[0].points;
  int both = 0;
  expectDarknessUpToEdges(f, 0, 0, [&](const Vec3& P) {
    int a = 0, b = 0;
    for (const Vec3& l : pts) {
      a += testing::segmentCrossesBox(P, l, small);
      b += testing::segmentCrossesBox(P, l, large);
    }
    if (a > 0 && b > 0) ++both;
    return std::max(a, b);
  });
  EXPECT_GT(both, 100);  // the two volumes overlap on the floor
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 160; ++x) ASSERT_LE(f.dl(0, x, y), 10);
}

// 3b. Two casters blocking disjoint point sources at a cell (3 and 2 of n = 10): darkness 3 (Max),
// not 5.
TEST(PaperShadows, DisjointBlockersGiveTheMaxNotTheSum) {
  SceneFixture fx(128, 128);
  fx.floor(40.0);
  // Ten point sources in a row at x = -4.5 .. 4.5, height 10.
  fx.distributedLight("L", surfsup::primitives::rectangle(10.0, 0.1),
                      testing::translate({0, 0, 10}) *
                          glm::rotate(glm::dmat4(1.0), glm::radians(180.0), Vec3(1, 0, 0)),
                      10, surfsup::Sampling::Lattice);
  const Aabb a{{-2.5, -0.5, 4.9}, {-1.0, 0.5, 5.1}};
  const Aabb b{{1.0, -0.5, 4.9}, {2.0, 0.5, 5.1}};
  fx.add("A", surfsup::primitives::box(1.5, 1.0, 0.2), testing::translate({-1.75, 0, 5}));
  fx.add("B", surfsup::primitives::box(1.0, 1.0, 0.2), testing::translate({1.5, 0, 5}));
  fx.camera({0, -8, 2.5}, {0, 0, 0}, 30.0);
  const Scene scene = fx.build();
  Frame f;
  renderInto(scene, f);
  const auto& pts = scene.lights[0].points;
  int cellsThreeAndTwo = 0;
  for (int y = 0; y < 128; ++y) {
    for (int x = 0; x < 128; ++x) {
      if (f.object(x, y) != 0) continue;
      const Vec3 P = f.P(x, y);
      int ca = 0, cb = 0;
      for (const Vec3& l : pts) {
        ca += testing::segmentCrossesBox(P, l, a);
        cb += testing::segmentCrossesBox(P, l, b);
      }
      if (ca == 3 && cb == 2 && glm::length(glm::dvec2(P.x, P.y)) < 0.3) {
        ++cellsThreeAndTwo;
        EXPECT_EQ(f.dl(0, x, y), 3) << x << "," << y;
      }
    }
  }
  EXPECT_GT(cellsThreeAndTwo, 20);
}

// 4. With n = 1 and one box: a cell in front of the volume has only Sb set, a cell seen through
// the volume (the floor beyond it) only Sf, a cell inside both and darkness 1; every built volume
// passes SurfsUp's closed, outward and convex checks.
TEST(PaperShadows, RecordsOfOneVolume) {
  SceneFixture fx(128, 128);
  fx.floor(24.0);
  fx.box("caster", {2, 2, 2});
  // A floating receiver in front of the volume, casting nothing.
  auto& front =
      fx.add("front", surfsup::primitives::box(0.8, 0.8, 0.5), testing::translate({0, -5, 1.25}));
  front.castsShadows = false;
  fx.camera({0, -12, 3}, {0, 0, 1}, 45.0);
  fx.pointLight("lamp", {0, 0, 8});
  fx.table.boxSize = 128;  // one box
  const Scene scene = fx.build();
  FrameOptions fo;
  fo.keepSolids = true;
  const FrameGeometry g = prepareFrame(scene, fo);
  ASSERT_EQ(g.solids.size(), 1u);
  const ConvexSolid& solid = g.solids[0].solid;
  const auto v = surfsup::validate(solid.toPolyhedron(), "volume");
  EXPECT_TRUE(v.closed && v.outward && v.convex);
  testing::CollectSink sink;
  RenderOptions ro;
  ro.exactRecords = true;  // every Sf and Sb record as the paper's steps make them
  renderFrame(scene, g, sink, ro);
  const BufferBox& box = sink.boxes[0];
  int onlySb = 0, onlySf = 0, inside = 0, frontOnlySb = 0;
  for (int y = 0; y < 128; ++y) {
    for (int x = 0; x < 128; ++x) {
      const std::size_t i = box.index(x, y);
      if (box.object[i] < 0 || box.object[i] == 1) continue;
      // The ray's interval inside the solid, in units of view depth.
      const Vec3 d = scene.camera.rayDirection(x + 0.5, y + 0.5);
      double t0 = 0.0, t1 = INFINITY;
      for (const auto& face : solid.faces()) {
        const double num = -face.plane.distance(scene.camera.eye());
        const double den = glm::dot(face.plane.normal, d);
        if (den == 0.0) {
          if (num < 0.0) t1 = -1.0;
          continue;
        }
        const double t = num / den;
        if (den < 0.0)
          t0 = std::max(t0, t);
        else
          t1 = std::min(t1, t);
      }
      const double t = 1.0 / box.w[i];
      const double margin = 1e-6 * t;
      const std::uint8_t fl = box.flags[i];
      const bool sf = fl & SF_EXISTS, sb = fl & SB_EXISTS;
      if (!(t0 < t1)) {
        EXPECT_FALSE(sf || sb) << x << "," << y;
        continue;
      }
      if (t < t0 - margin) {
        EXPECT_TRUE(sb && !sf) << x << "," << y;
        ++onlySb;
        frontOnlySb += box.object[i] == 2;
      } else if (t > t1 + margin) {
        EXPECT_TRUE(sf && !sb) << x << "," << y;
        ++onlySf;
      } else if (t > t0 + margin && t < t1 - margin) {
        EXPECT_TRUE(sf && sb) << x << "," << y;
        EXPECT_EQ(box.darkness[i], 1u) << x << "," << y;
        ++inside;
      }
    }
  }
  EXPECT_GT(onlySb, 50);
  EXPECT_GT(frontOnlySb, 10);
  EXPECT_GT(onlySf, 50);
  EXPECT_GT(inside, 50);
}

// 7. The caster's own faces: every cell of the box's top face has darkness 0 and every cell of a
// face turned from all point sources darkness n, with a point source (Figure 6) and a square light
// (Figure 7); a source at infinity along an axis, whose volume's sides lie in the box's visible
// side faces, shows no speckle.
TEST(PaperShadows, CasterOwnFaces) {
  struct Case {
    const char* name;
    std::function<void(SceneFixture&)> light;
    int n;
  };
  const std::vector<Case> cases = {
      {"figure 6",
       [](SceneFixture& fx) {
         fx.pointLight("p", {0, 0, 8});
       },
       1},
      {"figure 7",
       [](SceneFixture& fx) {
         fx.squareLight("L", 1.414, {0, 0, 8}, 10, surfsup::Sampling::Random, 3);
       },
       10},
      {"infinity -z",
       [](SceneFixture& fx) {
         fx.infiniteLight("sun", {0, 0, -1});
       },
       1},
  };
  for (const Case& c : cases) {
    SceneFixture fx(128, 128);
    fx.floor(24.0);
    fx.box("box", {2, 2, 2});
    fx.camera({3, -9, 7}, {0, 0, 1}, 40.0);
    c.light(fx);
    Frame f;
    renderInto(fx.build(), f);
    int top = 0, sides = 0;
    for (int y = 0; y < 128; ++y) {
      for (int x = 0; x < 128; ++x) {
        const int o = f.object(x, y);
        const int face = int(f.at("face", x, y));
        if (o == 1 && face == 1) {  // the top face
          ++top;
          ASSERT_EQ(f.dl(0, x, y), 0) << c.name << " " << x << "," << y;
        } else if (o == 1) {  // a side face, turned from every point source
          ++sides;
          ASSERT_EQ(f.dl(0, x, y), c.n) << c.name << " " << x << "," << y;
        } else if (o == 0 && c.n == 1 && std::string(c.name) == "infinity -z") {
          // The shadow straight down lies under the box: no floor cell is dark.
          ASSERT_EQ(f.dl(0, x, y), 0) << c.name << " " << x << "," << y;
        }
      }
    }
    EXPECT_GT(top, 200) << c.name;
    EXPECT_GT(sides, 200) << c.name;
  }
}

// 7b. Sources at infinity along an axis: faces coplanar with visible faces. With rays along +x the
// volume's bottom face lies in the floor and with rays along -y in nothing but its sides; the
// floor stays exactly lit (no speckle), the box's edge-on faces are dark, and the wall facing the
// -y rays carries the box's exact silhouette.
TEST(PaperShadows, SourcesAtInfinityAlongAxesHaveNoSpeckle) {
  for (const Vec3 dir : {Vec3{1, 0, 0}, Vec3{0, -1, 0}}) {
    SceneFixture fx(128, 128);
    fx.floor(24.0);
    fx.box("box", {2, 2, 2});
    // A wall in the plane y = -5 facing +y, struck face-on by the -y rays.
    fx.add("wall", surfsup::primitives::rectangle(12.0, 6.0),
           testing::translate({0, -5, 3}) *
               glm::rotate(glm::dmat4(1.0), glm::radians(-90.0), Vec3(1, 0, 0)));
    fx.camera({6, 6, 7}, {0, -2, 1}, 60.0);
    fx.infiniteLight("sun", dir);
    Frame f;
    renderInto(fx.build(), f);
    int floorCells = 0, wallShadow = 0;
    for (int y = 0; y < 128; ++y) {
      for (int x = 0; x < 128; ++x) {
        const int o = f.object(x, y), face = int(f.at("face", x, y));
        if (o == 0) {
          ++floorCells;
          ASSERT_EQ(f.dl(0, x, y), 0) << "floor " << x << "," << y;
        } else if (o == 1) {
          // Lit only the face whose normal points against the rays.
          const bool lit = (dir.x > 0 && face == 4) || (dir.y < 0 && face == 3);
          ASSERT_EQ(f.dl(0, x, y), lit ? 0 : 1) << "box face " << face;
        } else if (o == 2) {
          wallShadow += f.dl(0, x, y);
        }
      }
    }
    EXPECT_GT(floorCells, 1000);
    if (dir.y < 0) {
      EXPECT_GT(wallShadow, 100);
      const Aabb box{{-1, -1, 0}, {1, 1, 2}};
      expectDarknessUpToEdges(f, 0, 2, [&](const Vec3& P) {
        return testing::segmentCrossesBox(P, P + 100.0 * (-dir), box) ? 1 : 0;
      });
    }
  }
}

}  // namespace
}  // namespace tempus
