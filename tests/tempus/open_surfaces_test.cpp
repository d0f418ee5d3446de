// The note on open surfaces that let light through (tempus/open_surfaces.h), against the ray
// caster of tests/support: in the scene that brings the note some ray from the light to a visible
// cell of another object crosses the open wall, and in the scene that does not, none does.
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <surfsup/reader.h>
#include <tempus/open_surfaces.h>

#include "scene_fixture.h"
#include "support/polygon.h"
#include "support/raycast.h"

namespace tempus {
namespace {

using testing::CollectSink;
using testing::SceneFixture;
namespace sup = tests::support;

// A scene of tests/programs/scenes, loaded as tempus render loads it.
SceneFixture openWallScene(const std::string& name) {
  SceneFixture fx;
  surfsup::Diagnostics d;
  EXPECT_TRUE(
      surfsup::load(std::string(TEMPUS_SOURCE_DIR) + "/tests/programs/scenes/" + name, fx.table, d))
      << d.str();
  return fx;
}

int objectNamed(const Scene& scene, const std::string& name) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].name == name) return int(i);
  }
  return -1;
}

struct Watched {
  Scene scene;
  CollectSink cells;
  std::vector<int> passedThrough;
  std::string notes;
};

Watched renderWatched(SceneFixture& fx, const SceneOverrides& overrides = {}, int threads = 1,
                      BoxOrder order = BoxOrder::RowMajor) {
  Watched w;
  w.scene = fx.build(overrides);
  OpenSurfaceWatch watch(w.scene);
  TeeSink tee({&w.cells, &watch});
  RenderOptions ro;
  ro.threads = threads;
  ro.order = order;
  renderFrame(w.scene, prepareFrame(w.scene), tee, ro);
  w.passedThrough = watch.passedThrough();
  surfsup::Diagnostics d;
  watch.report(d);
  w.notes = d.str();
  return w;
}

// The ray caster's count of (visible cell of another object, point source) rays that cross the
// surface `object`: all of them, and those where the cell faces the source.
struct Crossings {
  int rays = 0, facing = 0;
};

Crossings rayCast(const Watched& w, int object) {
  Crossings c;
  const sup::CasterSet wall(sup::facePolygons(w.scene.objects[std::size_t(object)].mesh));
  for (int y = 0; y < w.scene.height; ++y) {
    for (int x = 0; x < w.scene.width; ++x) {
      const BufferBox& b = w.cells.boxAt(x, y);
      const std::size_t i = b.index(x, y);
      if (b.object[i] < 0 || b.object[i] == object) continue;
      for (const SceneLight& l : w.scene.lights) {
        for (const Vec3& q : l.points) {
          if (!sup::segmentBlocked(b.P[i], q, wall)) continue;
          ++c.rays;
          c.facing += glm::dot(q - b.P[i], b.N[i]) > 0.0;
        }
      }
    }
  }
  return c;
}

TEST(OpenSurfaces, LightThroughAnOpenWallIsSaidOnce) {
  SceneFixture fx = openWallScene("open_wall.surf");
  const Watched w = renderWatched(fx);
  const int wall = objectNamed(w.scene, "wall");
  const Crossings c = rayCast(w, wall);
  EXPECT_GT(c.facing, 1000) << c.rays;
  EXPECT_EQ(w.passedThrough, std::vector<int>{wall});
  EXPECT_NE(
      w.notes.find("open_wall.surf:5:1: note: light passes through the open surface 'wall', which "
                   "casts no shadow unless asked: to make it cast, give its instance 'casts on' "
                   "with 'option open-casters paste', or make it a closed solid (a thin box)\n"),
      std::string::npos)
      << w.notes;
  EXPECT_EQ(w.notes.find("note:"), w.notes.rfind("note:"));  // one note
  // The floor, open too, is crossed by no ray: it is not named.
  EXPECT_EQ(rayCast(w, objectNamed(w.scene, "floor")).rays, 0);
}

TEST(OpenSurfaces, NoRayThroughTheWallNoNote) {
  SceneFixture fx = openWallScene("open_wall_aside.surf");
  const Watched w = renderWatched(fx);
  const Crossings c = rayCast(w, objectNamed(w.scene, "wall"));
  EXPECT_EQ(c.rays, 0);
  EXPECT_EQ(rayCast(w, objectNamed(w.scene, "floor")).rays, 0);
  EXPECT_TRUE(w.passedThrough.empty());
  EXPECT_EQ(w.notes, "");
}

TEST(OpenSurfaces, AWallAskedToCastOrToldNotToIsNotNamed) {
  // Pasted: the wall casts, and the floor beyond it is in its shadow.
  SceneFixture pasted = openWallScene("open_wall_pasted.surf");
  const Watched p = renderWatched(pasted);
  EXPECT_TRUE(p.passedThrough.empty());
  int shadowed = 0;
  for (const BufferBox& b : p.cells.boxes) {
    for (std::size_t i = 0; i < b.cells(); ++i) {
      shadowed += b.object[i] == 0 && (b.flags[i] & SF_EXISTS) && b.darkness[i] > 0;
    }
  }
  EXPECT_GT(shadowed, 1000);
  // `casts off` said in so many words: the user knows.
  SceneFixture told = openWallScene("open_wall.surf");
  for (surfsup::Instance& inst : told.table.instances) {
    if (inst.name == "wall") inst.castsGiven = true;
  }
  EXPECT_TRUE(renderWatched(told).passedThrough.empty());
  // Shadows off: nothing casts, and nothing is said.
  SceneFixture dark = openWallScene("open_wall.surf");
  SceneOverrides off;
  off.shadows = false;
  EXPECT_TRUE(renderWatched(dark, off).passedThrough.empty());
}

// A folded screen of two faces in the wall's place: pasting gives two flat parts, which the
// paper's volumes refuse, so the note adds the counted volumes; and that advice renders.
TEST(OpenSurfaces, AScreenOfTwoFacesNeedsCountedVolumesToo) {
  surfsup::Polyhedron screen;
  screen.vertices = {{1, -1.5, 0}, {1.6, 0, 0}, {1, 1.5, 0},
                     {1, 1.5, 3},  {1.6, 0, 3}, {1, -1.5, 3}};
  screen.faces = {{{0, 1, 4, 5}, {}}, {{1, 2, 3, 4}, {}}};
  SceneFixture fx = openWallScene("open_wall_parts.surf");
  fx.add("screen", screen);
  const Watched w = renderWatched(fx);
  EXPECT_EQ(w.passedThrough, std::vector<int>{objectNamed(w.scene, "screen")});
  EXPECT_NE(w.notes.find(
                "give its instance 'casts on' with 'option open-casters paste' and 'option volumes "
                "counting', or make it a closed solid"),
            std::string::npos)
      << w.notes;
  fx.table.instances.back().castsShadows = true;
  fx.table.instances.back().castsGiven = true;
  fx.option("open-casters", "paste");
  EXPECT_NE(fx.buildErrors().find("is not convex"), std::string::npos);
  fx.option("volumes", "counting");
  EXPECT_TRUE(renderWatched(fx).passedThrough.empty());
}

TEST(OpenSurfaces, TheVerdictIsTheSameForAnyBoxSizeThreadsAndOrder) {
  for (int box : {8, 48, 160}) {
    SceneFixture fx = openWallScene("open_wall.surf");
    SceneOverrides o;
    o.boxSize = box;
    const Watched w = renderWatched(fx, o, 3, BoxOrder::Serpentine);
    EXPECT_EQ(w.passedThrough, std::vector<int>{objectNamed(w.scene, "wall")}) << box;
  }
}

}  // namespace
}  // namespace tempus
