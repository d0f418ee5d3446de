// Bad scenes: each gets a clear error naming the statement, and nothing is rendered.
#include <gtest/gtest.h>

#include "scene_fixture.h"

namespace tempus {
namespace {

using testing::SceneFixture;

SceneFixture basic() {
  SceneFixture fx(64, 64);
  fx.floor(20.0);
  fx.box("box", {2, 2, 2});
  fx.camera({0, -10, 5}, {0, 0, 0});
  fx.pointLight("lamp", {0, 0, 8});
  return fx;
}

TEST(SceneErrors, NonConvexCasterIsRefusedWithThePapersMessage) {
  SceneFixture fx = basic();
  surfsup::Polyhedron l = surfsup::primitives::prism(4, 1.0, 1.0);
  // An L-shaped prism: a non-convex closed solid.
  surfsup::Polyhedron ell;
  ell.vertices = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0},
                  {0, 0, 1}, {2, 0, 1}, {2, 1, 1}, {1, 1, 1}, {1, 2, 1}, {0, 2, 1}};
  ell.faces = {{{5, 4, 3, 2, 1, 0}, {}}, {{6, 7, 8, 9, 10, 11}, {}}};
  for (int i = 0; i < 6; ++i) ell.faces.push_back({{i, (i + 1) % 6, 6 + (i + 1) % 6, 6 + i}, {}});
  auto& inst = fx.add("L", ell, testing::translate({3, 3, 0}));
  ASSERT_TRUE(inst.validation.closed);
  ASSERT_FALSE(inst.validation.convex);
  EXPECT_EQ(
      fx.buildErrors(),
      "fixture.surf:3:1: error: object 'L' is not convex: the paper's shadow volumes need "
      "convex closed casters\n"
      "fixture.surf:3:1: note: 'option volumes counting' renders shadows of any closed mesh\n");
}

TEST(SceneErrors, OpenCasterIsRefused) {
  SceneFixture fx = basic();
  auto& sheet =
      fx.add("sheet", surfsup::primitives::rectangle(1, 1), testing::translate({3, 0, 2}));
  sheet.castsShadows = true;
  sheet.castsGiven = true;
  EXPECT_EQ(
      fx.buildErrors(),
      "fixture.surf:3:1: error: object 'sheet' is not closed: the paper's shadow volumes need "
      "convex closed casters\n"
      "fixture.surf:3:1: note: 'option open-casters paste' closes it by pasting back faces\n");
}

TEST(SceneErrors, EyeInsideAClosedOpaqueCaster) {
  SceneFixture fx = basic();
  fx.table.camera.eye = {0.2, 0.1, 1.0};
  EXPECT_NE(fx.buildErrors().find("fixture.surf:100:1: error: the eye (0.2, 0.1, 1) is inside the "
                                  "closed opaque object 'box'"),
            std::string::npos);
}

TEST(SceneErrors, DegenerateCameras) {
  SceneFixture fx = basic();
  fx.table.camera.lookAt = fx.table.camera.eye;
  EXPECT_NE(fx.buildErrors().find(
                "fixture.surf:100:1: error: degenerate camera: the eye is at the look-at point"),
            std::string::npos);
  SceneFixture fx2 = basic();
  fx2.table.camera.up = fx2.table.camera.lookAt - fx2.table.camera.eye;
  EXPECT_NE(fx2.buildErrors().find(
                "degenerate camera: the up vector is zero or along the view direction"),
            std::string::npos);
}

TEST(SceneErrors, PointSourceInsideOrOnACaster) {
  SceneFixture fx = basic();
  fx.pointLight("inside", {0.5, 0.5, 1.0});
  EXPECT_NE(fx.buildErrors().find("fixture.surf:201:1: error: light 'inside': point source 0 (0.5, "
                                  "0.5, 1) is inside or on caster 'box'"),
            std::string::npos);
  SceneFixture fx2 = basic();
  fx2.pointLight("on", {1.0, 0.0, 1.0});
  EXPECT_NE(fx2.buildErrors().find("is inside or on caster 'box'"), std::string::npos);
}

TEST(SceneErrors, PointCountsAndAreas) {
  SceneFixture fx = basic();
  fx.squareLight("L", 1.0, {0, 0, 8}, 0);
  EXPECT_NE(fx.buildErrors().find("light 'L' has 0 point sources: expected 1 to 65535"),
            std::string::npos);
  SceneFixture fx2 = basic();
  fx2.distributedLight("flat", surfsup::primitives::polygon({{0, 0, 9}, {1, 0, 9}, {2, 0, 9}}),
                       glm::dmat4(1.0), 4);
  EXPECT_NE(fx2.buildErrors().find("light 'flat': the light's shape has no area"),
            std::string::npos);
}

TEST(SceneErrors, ImageAndBoxSizes) {
  SceneFixture fx = basic();
  SceneOverrides o;
  o.width = 0;
  EXPECT_NE(fx.buildErrors(o).find("image size 0x64 is out of range"), std::string::npos);
  o = {};
  o.boxSize = 0;
  EXPECT_NE(fx.buildErrors(o).find("box size 0 is out of range: expected 1 to 1024"),
            std::string::npos);
  o.boxSize = 5000;
  EXPECT_NE(fx.buildErrors(o).find("box size 5000 is out of range"), std::string::npos);
  // A box larger than the image is the whole image.
  o.boxSize = 600;
  EXPECT_EQ(fx.buildErrors(o), "");
  EXPECT_EQ(fx.build(o).boxSize, 64);
}

TEST(SceneErrors, ConstantCMustBePositive) {
  SceneFixture fx = basic();
  fx.option("c", "0");
  EXPECT_NE(fx.buildErrors().find("fixture.surf:300:1: error: option c must be greater than 0"),
            std::string::npos);
}

}  // namespace
}  // namespace tempus
