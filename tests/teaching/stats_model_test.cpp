// The operation counts of the paper's algorithm per box (box_stats.h) and the VAX-11/780 cost
// model over them (vax_model.h).
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include <tempus/teaching/box_stats.h>
#include <tempus/teaching/vax_model.h>

#include "tempus/scene_fixture.h"

namespace tempus::testing {
namespace {

ScreenPolygon square(double x0, double y0, double x1, double y1) {
  ScreenPolygon p;
  EXPECT_TRUE(makeScreenPolygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, DepthPlane{0, 0, 1}, p));
  return p;
}

TEST(BoxStats, CoveredCentresOfASquareAreItsPixels) {
  // Corners on pixel edges: the centres X + 0.5 for X = 16 .. 47, 32 x 32 of them.
  EXPECT_EQ(coveredCentres(square(16, 16, 48, 48), PixelRect{0, 0, 64, 64}), 1024u);
  // Clipped by a box: the overlap 16..31 x 40..47 is 16 x 8.
  EXPECT_EQ(coveredCentres(square(16, 16, 48, 48), PixelRect{0, 40, 32, 64}), 128u);
  EXPECT_EQ(coveredCentres(square(16, 16, 48, 48), PixelRect{48, 0, 64, 64}), 0u);
}

TEST(BoxStats, CoveredCentresEqualWhatRasterizeVisits) {
  const std::vector<std::vector<glm::dvec2>> shapes = {
      {{3.3, 1.7}, {40.2, 9.9}, {12.5, 37.1}},
      {{-5, -5}, {70, 3}, {64.5, 70}, {2, 50}},
      {{10.5, 10.5}, {20.5, 10.5}, {20.5, 10.6}},
  };
  for (const auto& v : shapes) {
    ScreenPolygon p;
    if (!makeScreenPolygon(v, DepthPlane{0, 0, 1}, p)) continue;
    for (const PixelRect r : {PixelRect{0, 0, 64, 64}, PixelRect{8, 8, 24, 40}}) {
      std::uint64_t visits = 0;
      rasterize(p, r, [&](int, int, double) { ++visits; });
      EXPECT_EQ(coveredCentres(p, r), visits);
    }
  }
}

// A floor, a box and a square light of 6 points, 96 x 80: boxes of 16 and of 96 (one box).
Scene penumbraScene(int boxSize) {
  SceneFixture f(96, 80);
  f.floor();
  f.box("cube", {1, 1, 1});
  f.squareLight("lamp", 0.5, {0, 0, 3}, 6);
  f.camera({3, -4, 4}, {0, 0, 0}, 50);
  SceneOverrides o;
  o.boxSize = boxSize;
  return f.build(o);
}

// Every count per box summed over the frame.
BoxStats frameSums(const Scene& scene) {
  Frame frame;
  CollectSink collect;
  frame.geometry = prepareFrame(scene);
  RenderOptions options;
  options.exactRecords = true;  // the records the paper's steps create
  renderFrame(scene, frame.geometry, collect, options);
  BoxStats sum;
  for (const BufferBox& box : collect.boxes) {
    const BoxStats s = countBoxOperations(scene, frame.geometry, box);
    sum.cells += s.cells;
    sum.visibleCells += s.visibleCells;
    sum.tiledFragments += s.tiledFragments;
    sum.shadowFragments += s.shadowFragments;
    sum.sfRecords += s.sfRecords;
    sum.sbRecords += s.sbRecords;
    sum.lightTerms += s.lightTerms;
    sum.distanceTerms += s.distanceTerms;
    sum.casters = s.casters;
    sum.pointSources = s.pointSources;
    sum.volumes += s.volumes;
  }
  return sum;
}

TEST(BoxStats, PerPixelCountsDoNotDependOnTheBoxSize) {
  const BoxStats small = frameSums(penumbraScene(16));
  const BoxStats whole = frameSums(penumbraScene(96));
  EXPECT_EQ(small.cells, 96u * 80u);
  EXPECT_EQ(whole.cells, 96u * 80u);
  // Fragments, records and shading terms are per pixel: the same however the screen is cut.
  EXPECT_EQ(small.visibleCells, whole.visibleCells);
  EXPECT_EQ(small.tiledFragments, whole.tiledFragments);
  EXPECT_EQ(small.shadowFragments, whole.shadowFragments);
  EXPECT_EQ(small.sfRecords, whole.sfRecords);
  EXPECT_EQ(small.sbRecords, whole.sbRecords);
  EXPECT_GT(small.shadowFragments, 0u);
  EXPECT_GT(small.sfRecords, 0u);
  // One light, every visible cell (none is a drawn light): one term each, with a distance.
  EXPECT_EQ(small.lightTerms, small.visibleCells);
  EXPECT_EQ(small.distanceTerms, small.visibleCells);
  // One caster (the floor is open and casts nothing), six point sources.
  EXPECT_EQ(small.casters, 1u);
  EXPECT_EQ(small.pointSources, 6u);
  // The single box is reached by all six volumes; smaller boxes by some of them each.
  EXPECT_EQ(whole.volumes, 6u);
  EXPECT_GT(small.volumes, whole.volumes);
}

TEST(BoxStats, NoShadowsMeansNoShadowWork) {
  SceneFixture f(64, 64);
  f.floor();
  f.box("cube", {1, 1, 1});
  f.pointLight("bulb", {0, 0, 3});
  f.camera({3, -4, 4}, {0, 0, 0}, 50);
  SceneOverrides o;
  o.shadows = false;
  const BoxStats s = frameSums(f.build(o));
  EXPECT_EQ(s.casters, 0u);
  EXPECT_EQ(s.pointSources, 0u);
  EXPECT_EQ(s.shadowFragments, 0u);
  EXPECT_EQ(s.sfRecords + s.sbRecords, 0u);
  EXPECT_GT(s.tiledFragments, 0u);
}

TEST(FrameStats, CountsTheSetUp) {
  const Scene scene = penumbraScene(16);
  const FrameGeometry g = prepareFrame(scene);
  const FrameStats s = countFrameOperations(scene, g);
  // The floor's 4 vertices and the cube's 8.
  EXPECT_EQ(s.vertices, 12u);
  EXPECT_EQ(s.polygons, g.opaque.size());
  // The cube's 6 faces against each of the 6 point sources.
  EXPECT_EQ(s.faceTests, 36u);
  EXPECT_EQ(s.volumes, 6u);
  EXPECT_GE(s.volumeFaces, 6u * 5u);
  EXPECT_GE(s.volumeEdges, 3 * s.volumeFaces);
}

TEST(VaxModel, OperationTimesAddUp) {
  VaxWork w;
  w.integer = 3;
  w.floating = 2;
  w.divide = 1;
  w.root = 1;
  w.power = 1;
  w.call = 1;
  w.allocate = 1;
  w.word = 5;
  // 3 x 1 + 2 x 2 + 6 + 40 + 120 + 15 + 40 + 5 x 1 microseconds.
  EXPECT_DOUBLE_EQ(w.microseconds(VaxOperationTimes{}), 233.0);
}

TEST(VaxModel, BoxTimeByStage) {
  BoxStats s;
  s.cells = 100;            // 6 integer operations each: 600 us
  s.tiledFragments = 1000;  // 8 integer + 2 floating: 12 us each: 12 ms
  VaxTime t = vaxBoxTime(s);
  EXPECT_NEAR(t.tiling, 600e-6 + 12e-3, 1e-12);
  EXPECT_DOUBLE_EQ(t.shadows, 0.0);
  EXPECT_DOUBLE_EQ(t.shading, 0.0);

  BoxStats sh;
  sh.cells = 10;
  sh.casters = 2;           // 6 integer per caster and cell: 120 us
  sh.volumes = 3;           // 13 integer per volume and cell: 390 us
  sh.pointSources = 4;      // 10 integer and a call: 25 us each: 100 us
  sh.shadowFragments = 50;  // 12 us each: 600 us
  sh.sfRecords = 5;         // each touched per caster (6 integer): 60 us; created: 46 us each
  sh.sbRecords = 5;
  t = vaxBoxTime(sh);
  EXPECT_NEAR(t.shadows, (120 + 390 + 100 + 600 + 60 + 10 * 46) * 1e-6, 1e-12);

  BoxStats sd;
  sd.visibleCells = 1;   // 16 + 15 x 2 + 6 + 15 = 67 us
  sd.lightTerms = 1;     // 6 + 23 x 2 = 52 us
  sd.distanceTerms = 1;  // 12 x 2 + 2 x 6 + 40 = 76 us
  sd.specularTerms = 1;  // 24 x 2 + 6 + 40 + 120 = 214 us
  sd.words = 12507;      // one 64 x 64 box: 2 us a word
  t = vaxBoxTime(sd);
  EXPECT_NEAR(t.shading, (67 + 52 + 76 + 214) * 1e-6, 1e-12);
  EXPECT_NEAR(t.display, 12507 * 2e-6, 1e-12);
  EXPECT_NEAR(t.total(), t.shading + t.display, 1e-15);
}

TEST(VaxModel, FrameSetUp) {
  FrameStats f;
  f.vertices = 8;   // 6 + 22 x 2 + 2 x 6 = 62 us each
  f.faceTests = 6;  // 3 + 7 x 2 = 17 us each
  EXPECT_NEAR(vaxFrameSetupTime(f).setup, (8 * 62 + 6 * 17) * 1e-6, 1e-12);
}

TEST(VaxModel, EveryRowIsDocumented) {
  std::ifstream in(std::string(TEMPUS_SOURCE_DIR) + "/docs/vax-pace.md");
  ASSERT_TRUE(in) << "docs/vax-pace.md";
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const VaxWorkRow& row : vaxWorkTable()) {
    EXPECT_NE(doc.find("| " + row.name + " |"), std::string::npos) << row.name;
  }
}

TEST(VaxModel, Durations) {
  EXPECT_EQ(formatDuration(0.314159), "0.31 s");
  EXPECT_EQ(formatDuration(12.34), "12.3 s");
  EXPECT_EQ(formatDuration(252.0), "4 min 12 s");
  EXPECT_EQ(formatDuration(3.0 * 3600 + 25 * 60), "3 h 25 min");
}

}  // namespace
}  // namespace tempus::testing
