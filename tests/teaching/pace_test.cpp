// The boxes' pace (pace.h): what --pace accepts, and the VAX-11/780 model's time of a frame as its
// boxes arrive, which tempus render --pace vax waits and the browser page shows.
#include <string>

#include <gtest/gtest.h>

#include <tempus/box_writer.h>
#include <tempus/teaching/box_stats.h>
#include <tempus/teaching/pace.h>
#include <tempus/teaching/vax_model.h>

#include "tempus/scene_fixture.h"

namespace tempus::testing {
namespace {

TEST(Pace, SecondsVaxOrNone) {
  Pace p;
  std::string error;
  ASSERT_TRUE(parsePace("", p, error));
  EXPECT_EQ(p.kind, Pace::Kind::None);
  ASSERT_TRUE(parsePace("0", p, error));
  EXPECT_EQ(p.kind, Pace::Kind::None);
  ASSERT_TRUE(parsePace("0.25", p, error));
  EXPECT_EQ(p.kind, Pace::Kind::Seconds);
  EXPECT_EQ(p.seconds, 0.25);
  ASSERT_TRUE(parsePace("3600", p, error));
  EXPECT_EQ(p.seconds, MAX_PACE_SECONDS);
  ASSERT_TRUE(parsePace("vax", p, error));
  EXPECT_EQ(p.kind, Pace::Kind::Vax);
  EXPECT_EQ(p.scale, 1.0);
  ASSERT_TRUE(parsePace("vax:0.01", p, error));
  EXPECT_EQ(p.kind, Pace::Kind::Vax);
  EXPECT_EQ(p.scale, 0.01);
  EXPECT_TRUE(error.empty()) << error;
}

TEST(Pace, RefusalsNameTheOptionAndWhatWasExpected) {
  for (const char* text : {"fast", "-1", "3600.5", "nan", "inf", "0.25s", "vax:1:2", "1:2"}) {
    Pace p;
    std::string error;
    EXPECT_FALSE(parsePace(text, p, error)) << text;
    EXPECT_EQ(error, "--pace '" + std::string(text) +
                         "': expected seconds per box (0 to 3600, e.g. 0.25), vax, or vax:SCALE");
  }
  for (const char* text : {"vax:0", "vax:-2", "vax:", "vax:x"}) {
    Pace p;
    std::string error;
    EXPECT_FALSE(parsePace(text, p, error)) << text;
    EXPECT_NE(error.find("the scale after vax: must be a positive number"), std::string::npos)
        << error;
  }
}

Scene shadowScene() {
  SceneFixture f(96, 80);
  f.floor();
  f.box("cube", {1, 1, 1});
  f.squareLight("lamp", 0.5, {0, 0, 3}, 4);
  f.camera({3, -4, 4}, {0, 0, 0}, 50);
  SceneOverrides o;
  o.boxSize = 32;
  return f.build(o);
}

TEST(VaxFrameModel, StartsWithTheSetUpAndThePrologue) {
  const Scene scene = shadowScene();
  const FrameGeometry geometry = prepareFrame(scene);
  const BoxWriterOptions writer;
  VaxFrameModel model;
  model.begin(scene, geometry, writer);
  const VaxTime& start = model.start();
  EXPECT_EQ(start.setup, vaxFrameSetupTime(countFrameOperations(scene, geometry)).setup);
  EXPECT_GT(start.setup, 0.0);
  // A command word is 2 us: one integer operation to form it and one word through the DR11-B.
  EXPECT_NEAR(start.display, double(BoxWriter::prologueWords(writer)) * 2e-6, 1e-12);
  EXPECT_EQ(start.tiling + start.shadows + start.shading, 0.0);
  EXPECT_EQ(model.frame().total(), start.total());
}

TEST(VaxFrameModel, TheFirstBoxAlsoWaitsForTheStart) {
  const Scene scene = shadowScene();
  const FrameGeometry geometry = prepareFrame(scene);
  VaxFrameModel model;
  model.begin(scene, geometry, BoxWriterOptions{});
  BoxStats box;
  box.cells = 100;            // 6 integer operations each: 600 us of tiling
  box.tiledFragments = 1000;  // 12 us each: 12 ms
  box.words = 500;            // 2 us each: 1 ms of display
  const double own = 600e-6 + 12e-3 + 1e-3;
  EXPECT_NEAR(model.seconds(box, false), own, 1e-12);
  EXPECT_NEAR(model.seconds(box, true), model.start().total() + own, 1e-12);
  // seconds() leaves the frame as it is; add() gives the same wait and adds the box.
  EXPECT_EQ(model.frame().total(), model.start().total());
  EXPECT_EQ(model.add(box, true), model.seconds(box, true));
  EXPECT_EQ(model.add(box, false), model.seconds(box, false));
  const VaxTime& frame = model.frame();
  EXPECT_EQ(frame.setup, model.start().setup);
  EXPECT_NEAR(frame.tiling, 2 * (600e-6 + 12e-3), 1e-12);
  EXPECT_NEAR(frame.display, model.start().display + 2 * 1e-3, 1e-12);
  EXPECT_EQ(frame.shadows + frame.shading, 0.0);
  // The summary tempus render prints and the page shows, from the frame's stages.
  EXPECT_EQ(vaxModelSummary(frame, 2).rfind("VAX-11/780 model: ", 0), 0u);
}

}  // namespace
}  // namespace tempus::testing
