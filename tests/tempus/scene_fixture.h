#pragma once
// Scenes for the renderer's tests, built in code: a SurfsUp symbol table filled directly (no data
// file), then the tempus scene and its frame records rendered in memory.
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <surfsup/primitives.h>
#include <surfsup/symbol_table.h>
#include <surfsup/validation.h>
#include <tempus/frame_geometry.h>
#include <tempus/frame_sinks.h>
#include <tempus/renderer.h>
#include <tempus/scene.h>

namespace tempus::testing {

using Vec3 = glm::dvec3;

inline glm::dmat4 translate(const Vec3& t) { return glm::translate(glm::dmat4(1.0), t); }

class SceneFixture {
 public:
  explicit SceneFixture(int width = 128, int height = 128) {
    table.width = width;
    table.height = height;
    table.boxSize = 64;
    table.files = {"fixture.surf"};
    table.ambient = surfsup::Colour::fromRgb(Vec3(0.1));
  }

  // An instance of `local` placed by `m`, white, diffuse.
  surfsup::Instance& add(const std::string& name, const surfsup::Polyhedron& local,
                         const glm::dmat4& m = glm::dmat4(1.0)) {
    surfsup::Instance inst;
    inst.name = name;
    inst.object = name;
    inst.matrix = m;
    inst.world = local.transformed(m);
    inst.validation = surfsup::validate(inst.world, name);
    inst.castsShadows = inst.validation.closed;
    inst.material.colour = surfsup::Colour::fromRgb(Vec3(1.0));
    inst.material.ka = 0.2;
    inst.material.kd = 0.8;
    inst.where = {"fixture.surf", int(table.instances.size()) + 1, 1};
    table.instances.push_back(std::move(inst));
    return table.instances.back();
  }
  // A floor: a w x w rectangle in z = 0, normal +z.
  surfsup::Instance& floor(double w = 20.0) {
    return add("floor", surfsup::primitives::rectangle(w, w));
  }
  // A box of size s standing on z = 0, centred at (x, y).
  surfsup::Instance& box(const std::string& name, const Vec3& s, double x = 0.0, double y = 0.0,
                         double z0 = 0.0) {
    return add(name, surfsup::primitives::box(s.x, s.y, s.z), translate({x, y, z0 + 0.5 * s.z}));
  }

  void camera(const Vec3& eye, const Vec3& look, double fov = 40.0, const Vec3& up = {0, 0, 1},
              double nearPlane = 0.0) {
    table.camera.given = true;
    table.camera.eye = eye;
    table.camera.lookAt = look;
    table.camera.up = up;
    table.camera.fovDegrees = fov;
    table.camera.nearPlane = nearPlane;
    table.camera.where = {"fixture.surf", 100, 1};
  }

  surfsup::Light& pointLight(const std::string& name, const Vec3& p, double intensity = 1.0) {
    surfsup::Light l;
    l.name = name;
    l.kind = surfsup::LightKind::Point;
    l.position = p;
    l.intensity = surfsup::Colour::fromRgb(Vec3(intensity));
    l.where = {"fixture.surf", 200 + int(table.lights.size()), 1};
    table.lights.push_back(l);
    return table.lights.back();
  }
  surfsup::Light& infiniteLight(const std::string& name, const Vec3& dir, double intensity = 1.0) {
    surfsup::Light& l = pointLight(name, Vec3(0.0), intensity);
    l.kind = surfsup::LightKind::Infinite;
    l.direction = dir;
    return l;
  }
  // A distributed light whose shape is `local` placed by `m`.
  surfsup::Light& distributedLight(const std::string& name, const surfsup::Polyhedron& local,
                                   const glm::dmat4& m, int n,
                                   surfsup::Sampling sampling = surfsup::Sampling::Random,
                                   std::uint64_t seed = 1, double intensity = 1.0) {
    surfsup::Light& l = pointLight(name, Vec3(0.0), intensity);
    l.kind = surfsup::LightKind::Distributed;
    l.shape = local.transformed(m);
    l.shapeValidation = surfsup::validate(l.shape, name);
    l.points = n;
    l.sampling = sampling;
    l.seed = seed;
    return l;
  }
  // A square light of side `side` centred at c, facing down (-z).
  surfsup::Light& squareLight(const std::string& name, double side, const Vec3& c, int n,
                              surfsup::Sampling sampling = surfsup::Sampling::Random,
                              std::uint64_t seed = 1) {
    return distributedLight(
        name, surfsup::primitives::rectangle(side, side),
        translate(c) * glm::rotate(glm::dmat4(1.0), glm::radians(180.0), Vec3(1, 0, 0)), n,
        sampling, seed);
  }

  void option(const std::string& name, const std::string& value) {
    table.options.push_back({name, value, {"fixture.surf", 300, 1}});
  }

  Scene build(const SceneOverrides& overrides = {}) {
    surfsup::Diagnostics d;
    auto scene = buildScene(table, overrides, d);
    EXPECT_TRUE(scene.has_value()) << d.str();
    EXPECT_FALSE(d.hasErrors()) << d.str();
    return scene ? std::move(*scene) : Scene{};
  }
  // The errors buildScene reports (empty when it succeeds).
  std::string buildErrors(const SceneOverrides& overrides = {}) {
    surfsup::Diagnostics d;
    auto scene = buildScene(table, overrides, d);
    return d.str();
  }

  surfsup::SymbolTable table;
};

// A whole frame rendered in memory: its 8-bit image and its records.
struct Frame {
  ImageSink image;
  RecordsSink records;
  FrameGeometry geometry;

  float at(const std::string& channel, int x, int y) const {
    const RecordChannel* c = records.find(channel);
    EXPECT_NE(c, nullptr) << channel;
    return c ? c->floats[std::size_t(y) * std::size_t(records.width()) + std::size_t(x)] : 0.0f;
  }
  int object(int x, int y) const { return int(at("object", x, y)); }
  int dl(int light, int x, int y) const {
    return int(at("light" + std::to_string(light) + ".dl", x, y));
  }
  Vec3 P(int x, int y) const { return {at("P.x", x, y), at("P.y", x, y), at("P.z", x, y)}; }
};

inline void renderInto(const Scene& scene, Frame& f, int threads = 1,
                       BoxOrder order = BoxOrder::RowMajor, bool keepSolids = false) {
  FrameOptions fo;
  fo.keepSolids = keepSolids;
  f.geometry = prepareFrame(scene, fo);
  TeeSink tee({&f.image, &f.records});
  RenderOptions options;
  options.threads = threads;
  options.order = order;
  renderFrame(scene, f.geometry, tee, options);
}

// Collects every box's full BufferBox (for tests that need double-precision P or the flags).
class CollectSink : public BoxSink {
 public:
  void beginFrame(const Scene& scene, const std::vector<BoxPlace>&) override {
    m_width = scene.width;
    m_boxSize = scene.boxSize;
    m_across = scene.boxesAcross();
    boxes.assign(std::size_t(scene.boxCount()), BufferBox{});
  }
  void deliver(const BoxPlace& place, const BufferBox& box) override {
    boxes[std::size_t(place.index)] = box;
  }
  const BufferBox& boxAt(int x, int y) const {
    return boxes[std::size_t((y / m_boxSize) * m_across + x / m_boxSize)];
  }
  std::vector<BufferBox> boxes;

 private:
  int m_width = 0, m_boxSize = 64, m_across = 1;
};

}  // namespace tempus::testing
