// The teaching views (teaching_views.h) as indices against the records they show, and through
// the box writer and the device as the palette's colours (index_coder.h).
#include <gtest/gtest.h>

#include <grinnell/device/device.h>
#include <grinnell/device/device_sink.h>
#include <tempus/box_writer.h>
#include <tempus/shadows.h>
#include <tempus/teaching/teaching_views.h>
#include <tempus/teaching/volume_wireframe.h>
#include <tempus/tiling.h>

#include "tempus/scene_fixture.h"

namespace tempus::testing {
namespace {

// A floor, two boxes and two lights: a square light of 5 points and a point source; 64 x 48.
Scene viewScene() {
  SceneFixture f(64, 48);
  f.floor();
  f.box("near", {1, 1, 1});
  f.box("far", {0.6, 0.6, 1.5}, 1.6, 1.2);
  f.squareLight("lamp", 0.6, {0.2, -0.2, 3}, 5);
  f.pointLight("bulb", {-2, -1, 4});
  f.camera({3, -5, 4}, {0.3, 0.2, 0}, 45);
  SceneOverrides o;
  o.boxSize = 16;
  return f.build(o);
}

struct Rendered {
  Scene scene;
  FrameGeometry geometry;
  CollectSink boxes;
  explicit Rendered(Scene s) : scene(std::move(s)) {
    geometry = prepareFrame(scene);
    RenderOptions options;
    renderFrame(scene, geometry, boxes, options);
  }
  const BufferBox& box(int x, int y) const { return boxes.boxAt(x, y); }
};

std::unique_ptr<IndexCoder> coder(const Rendered& r, const std::string& spec,
                                  std::size_t mapSize = 256) {
  ViewSpec v;
  std::string error;
  EXPECT_TRUE(parseViewSpec(spec, v, error)) << error;
  auto c = makeViewCoder(v, r.scene, r.geometry, mapSize, error);
  EXPECT_NE(c, nullptr) << error;
  return c;
}

// The index of one pixel.
unsigned indexAt(const IndexCoder& c, const BufferBox& box, int x, int y) {
  std::vector<unsigned> out;
  c.indices(box, PixelRect{x, y, x + 1, y + 1}, out);
  EXPECT_EQ(out.size(), 1u);
  return out.empty() ? 0u : out[0];
}

unsigned dlOf(const BufferBox& b, int light, int x, int y) {
  const std::size_t r = b.record(light, b.index(x, y));
  return (b.flags[r] & SF_EXISTS) ? b.darkness[r] : 0u;
}

TEST(TeachingViews, ParseSpecs) {
  ViewSpec v;
  std::string e;
  ASSERT_TRUE(parseViewSpec("regions", v, e));
  EXPECT_EQ(v.kind, ViewKind::Regions);
  EXPECT_TRUE(v.light.empty());
  ASSERT_TRUE(parseViewSpec("darkness:lamp", v, e));
  EXPECT_EQ(v.light, "lamp");
  ASSERT_TRUE(parseViewSpec("flags:near:1:3", v, e));
  EXPECT_EQ(v.object, "near");
  EXPECT_EQ(v.point, "3");
  for (const char* bad :
       {"shade", "objects:1", "darkness:", "flags", "flags::0", "regions:a:b", "flags:o:l:p:q"}) {
    EXPECT_FALSE(parseViewSpec(bad, v, e)) << bad;
    EXPECT_NE(e.find("expected objects, darkness[:LIGHT], regions[:LIGHT] or flags:OBJECT"),
              std::string::npos)
        << e;
  }
}

TEST(TeachingViews, NamesAndNumbers) {
  const Rendered r(viewScene());
  std::string e;
  EXPECT_EQ(findLight(r.scene, "bulb", e), 1);
  EXPECT_EQ(findLight(r.scene, "0", e), 0);
  EXPECT_FALSE(findLight(r.scene, "sun", e));
  EXPECT_EQ(e, "no light 'sun': the scene's lights are 'lamp', 'bulb' (or their numbers, from 0)");
  EXPECT_EQ(findObject(r.scene, "far", e), 2);
  EXPECT_FALSE(findCaster(r.scene, r.geometry, 0, e));
  EXPECT_EQ(e, "object 'floor' casts no shadow (it is not a caster)");
}

// Each view's legend names the indices it uses, the background last, in the device's characters.
TEST(TeachingViews, LegendsNameTheIndices) {
  const Rendered r(viewScene());
  EXPECT_EQ(coder(r, "regions:lamp")->legend(),
            (std::vector<LegendEntry>{{view_index::LIT, "LIT (DL 0)"},
                                      {view_index::PENUMBRA, "PENUMBRA"},
                                      {view_index::UMBRA, "UMBRA (DL 5)"},
                                      {255, "NOTHING"}}));
  EXPECT_EQ(coder(r, "regions")->legend()[2].label, "UMBRA OF EVERY LIGHT");
  // Darkness of both lights: n = 5 + 1, every level dl 0..6 is its own index.
  const auto dark = coder(r, "darkness")->legend();
  ASSERT_EQ(dark.size(), 8u);
  for (unsigned i = 0; i <= 6; ++i) EXPECT_EQ(dark[i], (LegendEntry{i, "DL " + std::to_string(i)}));
  EXPECT_EQ(dark.back(), (LegendEntry{255, "NOTHING"}));
  const auto objects = coder(r, "objects")->legend();
  ASSERT_EQ(objects.size(), r.scene.objects.size() + 1);
  EXPECT_EQ(objects[1], (LegendEntry{2, "NEAR"}));
  EXPECT_EQ(objects.back(), (LegendEntry{0, "NOTHING"}));
  const auto flags = coder(r, "flags:near")->legend();
  ASSERT_EQ(flags.size(), 7u);
  EXPECT_EQ(flags[view_index::BOTH].index, view_index::BOTH);
  // Every entry a different colour of the palette.
  for (const std::string spec : {"regions:lamp", "darkness", "objects", "flags:near"}) {
    const auto c = coder(r, spec);
    const auto l = c->legend();
    for (std::size_t a = 0; a < l.size(); ++a) {
      for (std::size_t b = a + 1; b < l.size(); ++b) {
        EXPECT_FALSE(c->palette()[l[a].index] == c->palette()[l[b].index])
            << spec << ": " << l[a].label << ", " << l[b].label;
      }
    }
  }
}

TEST(TeachingViews, IndicesShowTheRecords) {
  const Rendered r(viewScene());
  const auto objects = coder(r, "objects");
  const auto regions = coder(r, "regions:lamp");
  const auto regionsAll = coder(r, "regions");
  const auto darkness = coder(r, "darkness:0");
  const auto darknessAll = coder(r, "darkness");
  int umbra = 0, penumbra = 0, lit = 0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      const BufferBox& b = r.box(x, y);
      const int o = b.object[b.index(x, y)];
      EXPECT_EQ(indexAt(*objects, b, x, y), o < 0 ? 0u : unsigned(o + 1));
      if (o < 0) {
        EXPECT_EQ(indexAt(*regions, b, x, y), 255u);
        EXPECT_EQ(indexAt(*darkness, b, x, y), 255u);
        continue;
      }
      const unsigned d0 = dlOf(b, 0, x, y), d1 = dlOf(b, 1, x, y);
      // n = 5 and 1: small enough that the index is dl itself.
      EXPECT_EQ(indexAt(*darkness, b, x, y), d0);
      EXPECT_EQ(indexAt(*darknessAll, b, x, y), d0 + d1);
      const unsigned want = d0 == 0   ? view_index::LIT
                            : d0 == 5 ? view_index::UMBRA
                                      : view_index::PENUMBRA;
      EXPECT_EQ(indexAt(*regions, b, x, y), want);
      umbra += want == view_index::UMBRA;
      penumbra += want == view_index::PENUMBRA;
      lit += want == view_index::LIT;
      const unsigned all = d0 == 0 && d1 == 0   ? view_index::LIT
                           : d0 == 5 && d1 == 1 ? view_index::UMBRA
                                                : view_index::PENUMBRA;
      EXPECT_EQ(indexAt(*regionsAll, b, x, y), all);
    }
  }
  EXPECT_GT(umbra, 0);
  EXPECT_GT(penumbra, 0);
  EXPECT_GT(lit, 0);
}

TEST(TeachingViews, FlagsAreThePaperStepFourLevels) {
  const Rendered r(viewScene());
  const int caster = 1, light = 0, point = 2;  // 'near', the lamp, its point source 2
  const auto flags = coder(r, "flags:near:lamp:2");
  std::string e;
  const std::size_t c = *findCaster(r.scene, r.geometry, caster, e);
  const VolumeOnScreen& vol = r.geometry.volumes[r.geometry.volumeIndex(c, light, point)];
  int both = 0;
  for (const BufferBox& done : r.boxes.boxes) {
    // The box tiled again and only this volume's faces rendered by the renderer's own step (4).
    BufferBox box;
    box.allocate(done.rect, int(r.scene.lights.size()));
    tilePolygons(box, r.geometry.opaque);
    resolveCells(box, r.scene);
    resetPointSourceLevels(box, light, done.rect);
    for (const VolumeFace& f : vol.faces) renderShadowFace(box, light, f, caster);
    for (int y = done.rect.y0; y < done.rect.y1; ++y) {
      for (int x = done.rect.x0; x < done.rect.x1; ++x) {
        const std::size_t i = box.index(x, y);
        const unsigned got = indexAt(*flags, done, x, y);
        if (box.object[i] < 0) {
          EXPECT_EQ(got, 255u);
        } else if (box.object[i] == caster) {
          EXPECT_EQ(got, vol.lit[std::size_t(box.face[i])] ? view_index::CASTER_LIT
                                                           : view_index::CASTER_DARK);
        } else {
          const bool sf = (box.flags[box.record(light, i)] & SF_EXISTS) && box.sfLevel(light, i);
          const bool sb = (box.flags[box.record(light, i)] & SB_EXISTS) && box.sbLevel(light, i);
          const unsigned want = sf && sb ? view_index::BOTH
                                : sf     ? view_index::SF_ONLY
                                : sb     ? view_index::SB_ONLY
                                         : view_index::NO_FLAGS;
          EXPECT_EQ(got, want) << x << ", " << y;
          both += want == view_index::BOTH;
        }
      }
    }
  }
  EXPECT_GT(both, 0);
}

TEST(TeachingViews, BadViews) {
  const Rendered r(viewScene());
  ViewSpec v;
  std::string e;
  ASSERT_TRUE(parseViewSpec("flags:floor", v, e));
  EXPECT_EQ(makeViewCoder(v, r.scene, r.geometry, 256, e), nullptr);
  EXPECT_EQ(e, "object 'floor' casts no shadow (it is not a caster)");
  ASSERT_TRUE(parseViewSpec("flags:near:lamp:5", v, e));
  EXPECT_EQ(makeViewCoder(v, r.scene, r.geometry, 256, e), nullptr);
  EXPECT_EQ(e, "no point source '5' of light 'lamp': it has 5 (0 to 4)");
}

// The view through the box writer and the device: each pixel shows its index's palette colour.
void throughDevice(DeviceLayout layout) {
  const Rendered r(viewScene());
  const std::size_t mapSize = layout == DeviceLayout::Default ? 256 : 4096;
  const auto view = coder(r, "darkness", mapSize);
  BoxWriterOptions options;
  options.layout = layout;
  options.indexCoder = view.get();
  ASSERT_FALSE(boxWriterRefusal(64, 48, options));
  grinnell::device::Device device(layout == DeviceLayout::Default
                                      ? grinnell::device::Config::standard()
                                      : grinnell::device::Config::maryland());
  grinnell::device::DeviceSink sink(device);
  BoxWriter writer(sink, options);
  writer.startFrame(64, 48);
  writer.writePrologue();
  // The default unit loads each gun's map on its own: LPA and 256 LPD three times instead of once.
  BoxWriterOptions plain;
  plain.layout = layout;
  EXPECT_EQ(BoxWriter::prologueWords(options) - BoxWriter::prologueWords(plain),
            layout == DeviceLayout::Default ? 2u * 257u : 0u);
  for (const BufferBox& b : r.boxes.boxes) {
    const std::uint64_t before = writer.words();
    writer.writeBox(BoxPlace{0, b.rect}, b);
    EXPECT_EQ(writer.words() - before,
              9u + std::uint64_t(b.height()) * std::uint64_t(b.width() + 1));
  }
  ASSERT_TRUE(writer.ok()) << writer.error();
  EXPECT_EQ(device.counters().totalEvents(), 0u);
  const grinnell::device::VideoFrame video = device.video();
  const std::vector<PaletteColour>& palette = view->palette();
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      const PaletteColour want = palette[indexAt(*view, r.box(x, y), x, y)];
      const std::uint8_t* got = video.pixel(x, video.height - 48 + y);
      if (layout == DeviceLayout::Default) {
        EXPECT_EQ(got[0], want.r);
        EXPECT_EQ(got[1], want.g);
        EXPECT_EQ(got[2], want.b);
      } else {
        // 4 bits a gun, shown as 17 n.
        EXPECT_EQ(got[0], (want.r >> 4) * 17);
        EXPECT_EQ(got[1], (want.g >> 4) * 17);
        EXPECT_EQ(got[2], (want.b >> 4) * 17);
      }
    }
  }
}

TEST(TeachingViews, ThroughTheDeviceDefault) { throughDevice(DeviceLayout::Default); }
TEST(TeachingViews, ThroughTheDeviceMaryland) { throughDevice(DeviceLayout::Maryland); }

TEST(TeachingViews, WriterRefusals) {
  const Rendered r(viewScene());
  const auto view = coder(r, "objects");
  BoxWriterOptions o;
  o.indexCoder = view.get();
  o.encoding = BoxEncoding::ByteUnpacker;
  EXPECT_EQ(boxWriterRefusal(64, 48, o),
            "a false-colour view is sent one index per WID word (no --unpacker)");
  o.encoding = BoxEncoding::PerPixel;
  o.colourMap = ColourMapKind::Gamma;
  EXPECT_EQ(boxWriterRefusal(64, 48, o),
            "a false-colour view loads its own palette into the colour maps (no --lut)");
}

// The coder as tempus render --view and the page put it into the box writer: the map of the
// writer's device, and the writer's own refusals.
TEST(TeachingViews, AttachedToTheWriter) {
  const Rendered r(viewScene());
  ViewSpec v;
  std::string e;
  ASSERT_TRUE(parseViewSpec("regions", v, e));
  for (const DeviceLayout layout : {DeviceLayout::Default, DeviceLayout::Maryland}) {
    BoxWriterOptions o;
    o.layout = layout;
    const auto view = attachViewCoder(v, r.scene, r.geometry, o, e);
    ASSERT_NE(view, nullptr) << e;
    EXPECT_EQ(o.indexCoder, view.get());
    // The background is the map's last entry: 256 on the default unit, 4096 on the Maryland one.
    EXPECT_EQ(view->palette().size(), layout == DeviceLayout::Default ? 256u : 4096u);
    EXPECT_EQ(view->palette(), coder(r, "regions", view->palette().size())->palette());
  }
  BoxWriterOptions o;
  o.encoding = BoxEncoding::ByteUnpacker;
  EXPECT_EQ(attachViewCoder(v, r.scene, r.geometry, o, e), nullptr);
  EXPECT_EQ(e, "a false-colour view is sent one index per WID word (no --unpacker)");
  EXPECT_EQ(o.indexCoder, nullptr);
  ASSERT_TRUE(parseViewSpec("flags:floor", v, e));
  BoxWriterOptions plain;
  EXPECT_EQ(attachViewCoder(v, r.scene, r.geometry, plain, e), nullptr);
  EXPECT_EQ(e, "--view: object 'floor' casts no shadow (it is not a caster)");
  EXPECT_EQ(plain.indexCoder, nullptr);
}

// The --volumes wireframe (volume_wireframe.h) as the program and the page draw it: for each
// light asked, each point source asked, the volume's edges and then its cross (none at infinity).
TEST(VolumesWireframe, TheVolumesAskedForInOrder) {
  const Scene scene = viewScene();
  FrameOptions keep;
  keep.keepSolids = true;
  const FrameGeometry geometry = prepareFrame(scene, keep);
  std::string error;
  const auto object = findObject(scene, "near", error);
  ASSERT_TRUE(object) << error;
  const auto caster = findCaster(scene, geometry, *object, error);
  ASSERT_TRUE(caster) << error;
  const auto expected = [&](int light, int point) {
    std::vector<DeviceSegment> out =
        solidWireframe(geometry.solids[geometry.volumeIndex(*caster, light, point)].solid,
                       scene.camera, scene.width, scene.height);
    EXPECT_FALSE(out.empty());
    const SceneLight& l = scene.lights[std::size_t(light)];
    for (const DeviceSegment& s :
         pointMarker(l.points[std::size_t(point)], scene.camera, scene.width, scene.height)) {
      out.push_back(s);
    }
    return out;
  };
  const auto same = [](const std::vector<DeviceSegment>& a, const std::vector<DeviceSegment>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a[i].x0 != b[i].x0 || a[i].y0 != b[i].y0 || a[i].x1 != b[i].x1 || a[i].y1 != b[i].y1)
        return false;
    }
    return true;
  };
  std::vector<std::string> parts;
  ASSERT_TRUE(parseVolumesSpec("near:lamp:2", parts, error)) << error;
  auto one = volumesWireframe(scene, geometry, parts, error);
  ASSERT_TRUE(one) << error;
  EXPECT_TRUE(same(*one, expected(0, 2)));
  // By number, and every point source of the light.
  std::vector<DeviceSegment> lamp;
  for (int k = 0; k < 5; ++k) {
    for (const DeviceSegment& s : expected(0, k)) lamp.push_back(s);
  }
  auto all = volumesWireframe(scene, geometry, {"1", "0"}, error);
  ASSERT_TRUE(all) << error;
  EXPECT_TRUE(same(*all, lamp));
  // Every light: the lamp's five, then the bulb's one.
  std::vector<DeviceSegment> both = lamp;
  for (const DeviceSegment& s : expected(1, 0)) both.push_back(s);
  auto every = volumesWireframe(scene, geometry, {"near"}, error);
  ASSERT_TRUE(every) << error;
  EXPECT_TRUE(same(*every, both));
}

TEST(VolumesWireframe, WhatItRefuses) {
  const Scene scene = viewScene();
  FrameOptions keep;
  keep.keepSolids = true;
  const FrameGeometry geometry = prepareFrame(scene, keep);
  std::vector<std::string> parts;
  std::string error;
  EXPECT_FALSE(parseVolumesSpec("near::0", parts, error));
  EXPECT_EQ(error, "--volumes 'near::0': expected OBJECT[:LIGHT[:POINT]]");
  EXPECT_FALSE(parseVolumesSpec("a:b:c:d", parts, error));
  EXPECT_FALSE(volumesWireframe(scene, geometry, {"near", "lamp", "5"}, error));
  EXPECT_EQ(error, "--volumes: no point source '5' of light 'lamp': it has 5 (0 to 4)");
  EXPECT_FALSE(volumesWireframe(scene, geometry, {"near", "lamp", "1.5"}, error));
  EXPECT_FALSE(volumesWireframe(scene, geometry, {"near", "sun"}, error));
  EXPECT_EQ(error.rfind("--volumes: no light 'sun'", 0), 0u) << error;
  EXPECT_FALSE(volumesWireframe(scene, geometry, {"floor"}, error));
  EXPECT_EQ(error.rfind("--volumes: object 'floor' casts no shadow", 0), 0u) << error;
}

}  // namespace
}  // namespace tempus::testing
