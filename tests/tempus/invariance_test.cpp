// 10. Box size and thread count change no byte; shadows off gives exactly the unshadowed shading.
#include <cstring>

#include <gtest/gtest.h>

#include "scene_fixture.h"

namespace tempus {
namespace {

using testing::Frame;
using testing::SceneFixture;

SceneFixture busyScene() {
  SceneFixture fx(160, 120);
  fx.floor(30.0);
  fx.box("a", {2, 2, 2});
  fx.box("b", {1, 3, 1}, 2.5, 1.0);
  auto& s =
      fx.add("ball", surfsup::primitives::sphere(8, 12, 0.8), testing::translate({-2.5, -1, 2.5}));
  s.material.specular = 0.5;
  auto& glass = fx.box("glass", {1.5, 0.2, 1.5}, 0.5, -2.5);
  glass.material.transmittance = 0.5;
  fx.camera({3, -10, 6}, {0, 0, 1}, 50.0);
  fx.pointLight("p", {5, -3, 9}, 0.6);
  fx.squareLight("L", 1.5, {-1, 1, 8}, 20, surfsup::Sampling::Random, 4);
  fx.infiniteLight("sun", {0.3, 0.5, -1}, 0.3);
  return fx;
}

class NullSinkForPool : public BoxSink {
 public:
  void deliver(const BoxPlace&, const BufferBox&) override {}
};

bool sameRecords(const Frame& a, const Frame& b) {
  if (a.records.channels().size() != b.records.channels().size()) return false;
  for (std::size_t c = 0; c < a.records.channels().size(); ++c) {
    const auto& x = a.records.channels()[c];
    const auto& y = b.records.channels()[c];
    if (x.name != y.name || x.uints != y.uints) return false;
    if (x.floats.size() != y.floats.size()) return false;
    if (!x.floats.empty() &&
        std::memcmp(x.floats.data(), y.floats.data(), x.floats.size() * sizeof(float)) != 0) {
      return false;
    }
  }
  return true;
}

TEST(Invariance, BoxSizeAndThreadsChangeNoByte) {
  SceneFixture fx = busyScene();
  SceneOverrides o;
  o.boxSize = 64;
  Frame reference;
  renderInto(fx.build(o), reference);
  for (int box : {8, 64, 160}) {
    for (int threads : {1, 2, 3}) {
      o.boxSize = box;
      Frame f;
      renderInto(fx.build(o), f, threads);
      EXPECT_EQ(f.image.rgb(), reference.image.rgb()) << "box " << box << " threads " << threads;
      EXPECT_TRUE(sameRecords(f, reference)) << "box " << box << " threads " << threads;
    }
  }
  // A different delivery order changes nothing either.
  Frame serpentine;
  o.boxSize = 16;
  renderInto(fx.build(o), serpentine, 2, BoxOrder::Serpentine);
  EXPECT_EQ(serpentine.image.rgb(), reference.image.rgb());
}

TEST(Invariance, SmoothTerminatorBoxSizeAndThreadsChangeNoByte) {
  // The ball's faces have vertex normals, so `terminator smooth` decides its own cells by them;
  // under both fusions the frame is the same bytes for any box size, thread count and shortcut.
  for (const char* fusion : {"max", "union"}) {
    SceneFixture fx = busyScene();
    fx.option("terminator", "smooth");
    fx.option("fusion", fusion);
    SceneOverrides o;
    o.boxSize = 64;
    Frame reference;
    renderInto(fx.build(o), reference);
    for (int box : {8, 160}) {
      for (int threads : {1, 3}) {
        o.boxSize = box;
        Frame f;
        renderInto(fx.build(o), f, threads);
        EXPECT_EQ(f.image.rgb(), reference.image.rgb())
            << fusion << " box " << box << " threads " << threads;
        EXPECT_TRUE(sameRecords(f, reference))
            << fusion << " box " << box << " threads " << threads;
      }
    }
    Frame exact;
    const Scene scene = fx.build();
    exact.geometry = prepareFrame(scene);
    TeeSink tee({&exact.image, &exact.records});
    RenderOptions ro;
    ro.exactRecords = true;
    renderFrame(scene, exact.geometry, tee, ro);
    EXPECT_EQ(exact.image.rgb(), reference.image.rgb()) << fusion;
    EXPECT_TRUE(sameRecords(exact, reference)) << fusion;
    Frame faces;
    renderInto(busyScene().build(), faces);
    EXPECT_NE(faces.image.rgb(), reference.image.rgb()) << fusion;
  }
}

TEST(Invariance, BoxesKeptBetweenFramesChangeNoByte) {
  // A pool that served another scene, another box size and another fusion (so its boxes hold
  // other sizes, other lights' records and union bit sets) gives the same frame as fresh boxes.
  SceneFixture fx = busyScene();
  SceneOverrides o;
  o.boxSize = 40;
  const Scene scene = fx.build(o);
  Frame fresh;
  renderInto(scene, fresh, 2);
  SceneFixture other = busyScene();
  other.option("fusion", "union");
  SceneOverrides big;
  big.boxSize = 96;
  const Scene otherScene = other.build(big);
  BoxPool pool;
  for (int threads : {2, 1, 3}) {
    NullSinkForPool discard;
    const FrameGeometry og = prepareFrame(otherScene);
    RenderOptions ro;
    ro.threads = threads;
    ro.pool = &pool;
    renderFrame(otherScene, og, discard, ro);
    EXPECT_GE(pool.kept(), 1u);
    Frame again;
    again.geometry = prepareFrame(scene);
    TeeSink tee({&again.image, &again.records});
    renderFrame(scene, again.geometry, tee, ro);
    EXPECT_EQ(again.image.rgb(), fresh.image.rgb()) << "threads " << threads;
    EXPECT_TRUE(sameRecords(again, fresh)) << "threads " << threads;
  }
}

TEST(Invariance, TheRaysPartsAddUpToTheRayToTheBit) {
  // resolveCells adds the ray's column and row parts it computed once per column and row: the
  // sum must be the ray itself, bit for bit, or the cells' points would move.
  const Scene scene = busyScene().build();
  const Camera& camera = scene.camera;
  for (double sy : {0.5, 17.5, 255.5, 511.5}) {
    for (double sx : {0.5, 3.5, 100.5, 511.5}) {
      const Vec3 whole = camera.rayDirection(sx, sy);
      const Vec3 parts = camera.rayColumn(sx) + camera.rayRow(sy);
      EXPECT_EQ(std::memcmp(&whole, &parts, sizeof whole), 0) << sx << ", " << sy;
      const double w = 0.37;
      const Vec3 P = camera.worldPoint(sx, sy, w);
      const Vec3 Q = camera.eye() + parts / w;
      EXPECT_EQ(std::memcmp(&P, &Q, sizeof P), 0) << sx << ", " << sy;
    }
  }
}

TEST(Invariance, TheShadowShortcutsChangeNoDarkness) {
  // Boxes and tiles wholly inside a volume, or wholly outside it, skip the paper's per-cell steps;
  // the records the inspector shows keep them. Images and record channels are the same.
  for (const char* fusion : {"max", "union"}) {
    SceneFixture fx = busyScene();
    fx.option("fusion", fusion);
    const Scene scene = fx.build();
    Frame fast, exact;
    for (Frame* f : {&fast, &exact}) {
      f->geometry = prepareFrame(scene);
      TeeSink tee({&f->image, &f->records});
      RenderOptions ro;
      ro.exactRecords = f == &exact;
      renderFrame(scene, f->geometry, tee, ro);
    }
    EXPECT_EQ(fast.image.rgb(), exact.image.rgb()) << fusion;
    EXPECT_TRUE(sameRecords(fast, exact)) << fusion;
  }
}

TEST(Invariance, ShadowsOffIsExactlyTheUnshadowedShading) {
  SceneFixture fx = busyScene();
  SceneOverrides off;
  off.shadows = false;
  Frame noShadows;
  renderInto(fx.build(off), noShadows);
  // The same scene with every caster turned off: no volume at all, so no darkness anywhere.
  SceneFixture fx2 = busyScene();
  for (auto& inst : fx2.table.instances) inst.castsShadows = false;
  Frame noCasters;
  renderInto(fx2.build(), noCasters);
  EXPECT_EQ(noShadows.image.rgb(), noCasters.image.rgb());
  Frame withShadows;
  renderInto(busyScene().build(), withShadows);
  EXPECT_NE(withShadows.image.rgb(), noShadows.image.rgb());
}

// RenderOptions::proceed ends a frame at once (a stopped run): exactly the boxes it allowed are
// delivered, in order, endFrame is not called, and the boxes delivered are those of a whole
// frame, byte for byte, whatever the thread count.
class CountingSink : public BoxSink {
 public:
  void deliver(const BoxPlace& place, const BufferBox& box) override {
    indices.push_back(place.index);
    intensities.push_back(box.intensity[box.index(place.rect.x0, place.rect.y0)]);
  }
  void endFrame() override { ended = true; }
  std::vector<int> indices;
  std::vector<Vec3> intensities;
  bool ended = false;
};

TEST(Invariance, AFrameEndedByProceedDeliversExactlyTheBoxesAllowed) {
  SceneFixture fx = busyScene();
  const Scene scene = fx.build();
  const FrameGeometry geometry = prepareFrame(scene);
  CountingSink whole;
  RenderOptions all;
  EXPECT_TRUE(renderFrame(scene, geometry, whole, all));
  ASSERT_EQ(whole.indices.size(), 6u);  // 160 x 120 in 64 x 64 boxes
  EXPECT_TRUE(whole.ended);
  for (int threads : {1, 2, 4}) {
    CountingSink part;
    RenderOptions ro;
    ro.threads = threads;
    std::vector<int> asked;
    ro.proceed = [&](int delivered, int total) {
      EXPECT_EQ(total, 6);
      asked.push_back(delivered);
      return delivered < 3;
    };
    EXPECT_FALSE(renderFrame(scene, geometry, part, ro)) << threads << " threads";
    EXPECT_EQ(asked, (std::vector<int>{0, 1, 2, 3})) << threads << " threads";
    ASSERT_EQ(part.indices.size(), 3u) << threads << " threads";
    EXPECT_FALSE(part.ended);
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(part.indices[k], whole.indices[k]);
      EXPECT_EQ(std::memcmp(&part.intensities[k], &whole.intensities[k], sizeof(Vec3)), 0);
    }
  }
}

}  // namespace
}  // namespace tempus
