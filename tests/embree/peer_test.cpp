// The ray tracer beside TEMPUS (bench/embree/peer.h) finds, cell by cell, the darkness levels
// TEMPUS finds, away from the shadow faces: Figure 15 under the paper's Max rule (one caster), the
// same light as 1,024 point sources under the union fusion, and several casters with a point
// source and a source at infinity under the union. The comparison itself is checked: a changed
// count is caught, and darkness levels that are not counts (the Max rule over several casters)
// are refused.
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include <surfsup/reader.h>
#include <tempus/frame_geometry.h>
#include <tempus/renderer.h>

#include "bench_scenes.h"
#include "peer.h"

namespace {

using bench::fig15With;
using bench::peer::Comparison;
using bench::peer::FrameCounts;

tempus::Scene sceneFrom(const std::string& text, int side = 0) {
  tempus::SceneOverrides o;
  if (side > 0) o.width = o.height = side;
  return bench::sceneFromText(text, o);
}

// Four boxes of different heights on a floor, a square light of 24 points, a point source and a
// sun, under `fusion` (max or union).
std::string severalCasters(const std::string& fusion) {
  return "object floor rectangle 30 30\nobject cube box 1 1 1\nobject tall box 0.6 0.8 2.5\n"
         "object panel rectangle 2 2\nmaterial grey colour hsv 0 0 0.8 ka 0.3 kd 0.8\n"
         "instance ground floor material grey\n"
         "instance a cube material grey translate -1.2 0.4 0.5\n"
         "instance b tall material grey translate 0.9 -0.3 1.25 rotate z 30\n"
         "instance c cube material grey scale 1.5 0.7 0.4 translate 0.2 1.9 0.2\n"
         "instance d tall material grey translate -0.4 -1.8 1.25\n"
         "light lamp distributed panel rotate x 180 translate 0.5 0.5 6 intensity hsv 0 0 6 points "
         "24 seed 3\n"
         "light spot point position 4 -3 7 intensity hsv 0 0 2\n"
         "light sun infinite direction 0.4 0.3 -1 intensity hsv 0 0 0.6\n"
         "camera eye 1 -11 9 look 0 0 0 up 0 0 1 fov 45\nambient hsv 0 0 0.4\noption c 2\n"
         "option fusion " +
         fusion + "\n";
}

FrameCounts renderWithTempus(const tempus::Scene& scene) {
  FrameCounts out;
  bench::peer::RecordsSink sink(out);
  tempus::RenderOptions ro;
  ro.threads = 2;
  tempus::renderFrame(scene, tempus::prepareFrame(scene), sink, ro);
  return out;
}

FrameCounts trace(const tempus::Scene& scene, int threads,
                  bench::peer::Rays rays = bench::peer::Rays::Packets) {
  FrameCounts out;
  bench::peer::EmbreeFrame peer(scene, threads, rays);
  peer.trace(out, threads);
  return out;
}

std::string describe(const Comparison& c) {
  std::string s = std::to_string(c.cells) + " cells, " + std::to_string(c.seenDifferently) +
                  " seen differently, " + std::to_string(c.compared) + " compared, " +
                  std::to_string(c.shadowed) + " in shadow, " + std::to_string(c.onShadowFace) +
                  " differing on a shadow face, " + std::to_string(c.mismatches) + " mismatches";
  for (const auto& f : c.first)
    s += "\n  (" + std::to_string(f.x) + ", " + std::to_string(f.y) + ") light " +
         std::to_string(f.light) + ": TEMPUS " + std::to_string(f.tempus) + ", Embree " +
         std::to_string(f.peer);
  return s;
}

// The counts agree away from the shadow faces; what is set aside is a sliver.
Comparison expectAgreement(const tempus::Scene& scene, std::int64_t minShadowed) {
  const FrameCounts ours = renderWithTempus(scene);
  const FrameCounts theirs = trace(scene, 2);
  const Comparison c = bench::peer::compare(scene, ours, theirs);
  std::printf("%s\n", describe(c).c_str());
  EXPECT_EQ(c.mismatches, 0) << describe(c);
  EXPECT_GT(c.shadowed, minShadowed) << describe(c);
  EXPECT_LT(c.onShadowFace, 0.01 * double(c.shadowed)) << describe(c);
  EXPECT_LT(c.seenDifferently, 0.001 * double(c.cells)) << describe(c);
  EXPECT_EQ(c.cells, c.compared + c.seenDifferently);
  return c;
}

TEST(EmbreePeer, Figure15CountsEqualTheDarknessLevels) {
  const tempus::Scene scene = sceneFrom(fig15With(30, false));
  const Comparison c = expectAgreement(scene, 20000);
  EXPECT_GT(c.cells, 250000);  // the floor fills nearly the whole frame
}

TEST(EmbreePeer, AThousandPointSourcesUnderUnion) {
  const tempus::Scene scene = sceneFrom(fig15With(1024, true), 128);
  expectAgreement(scene, 1000);
}

TEST(EmbreePeer, SeveralCastersAndThreeKindsOfLightUnderUnion) {
  const tempus::Scene scene = sceneFrom(severalCasters("union"), 256);
  ASSERT_EQ(scene.lights.size(), 3u);
  expectAgreement(scene, 5000);
}

TEST(EmbreePeer, TheTraceIsTheSameOnOneAndTwoThreads) {
  const tempus::Scene scene = sceneFrom(severalCasters("union"), 128);
  const FrameCounts one = trace(scene, 1);
  const FrameCounts two = trace(scene, 2);
  EXPECT_EQ(one.object, two.object);
  EXPECT_EQ(one.face, two.face);
  EXPECT_EQ(one.blocked, two.blocked);
}

TEST(EmbreePeer, SingleRaysCountAsPackets) {
  for (const std::string& text : {fig15With(30, false), severalCasters("union")}) {
    const tempus::Scene scene = sceneFrom(text, 128);
    const FrameCounts packets = trace(scene, 1);
    const FrameCounts single = trace(scene, 1, bench::peer::Rays::Single);
    EXPECT_EQ(packets.object, single.object);
    EXPECT_EQ(packets.blocked, single.blocked);
    EXPECT_EQ(bench::peer::compare(scene, renderWithTempus(scene), single).mismatches, 0);
  }
}

TEST(EmbreePeer, TheComparisonCatchesAChangedCount) {
  const tempus::Scene scene = sceneFrom(fig15With(30, false), 128);
  FrameCounts ours = renderWithTempus(scene);
  const FrameCounts theirs = trace(scene, 1);
  ASSERT_EQ(bench::peer::compare(scene, ours, theirs).mismatches, 0);
  // A cell in the umbra, far from every shadow face: every point source blocked.
  std::size_t umbra = ours.pixels();
  for (std::size_t p = 0; p < ours.pixels() && umbra == ours.pixels(); ++p) {
    const bool floor = ours.object[p] == 0;
    if (floor && ours.blocked[p] == 30 && p % 128 > 2 && ours.blocked[p - 2] == 30 &&
        ours.blocked[p + 2] == 30)
      umbra = p;
  }
  ASSERT_LT(umbra, ours.pixels());
  ours.blocked[umbra] = 29;
  const Comparison c = bench::peer::compare(scene, ours, theirs);
  EXPECT_EQ(c.mismatches, 1);
  ASSERT_EQ(c.first.size(), 1u);
  EXPECT_EQ(std::size_t(c.first[0].y) * 128 + std::size_t(c.first[0].x), umbra);
  EXPECT_EQ(c.first[0].tempus, 29u);
  EXPECT_EQ(c.first[0].peer, 30u);
}

TEST(EmbreePeer, TheMaxRuleOverSeveralCastersIsNotACount) {
  const tempus::Scene scene = sceneFrom(severalCasters("max"), 32);
  const FrameCounts ours = renderWithTempus(scene);
  const FrameCounts theirs = trace(scene, 1);
  EXPECT_THROW(bench::peer::compare(scene, ours, theirs), std::invalid_argument);
}

}  // namespace
