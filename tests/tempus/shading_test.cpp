// 9. The shading formula evaluated by the test at known cells, and back-to-front compositing of
// transparent planes against its closed form.
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "scene_fixture.h"
#include <tempus/encode8.h>

namespace tempus {
namespace {

using testing::CollectSink;
using testing::SceneFixture;

// The shading formula of docs/renderer.md ("Shading"), written out again here for one channel.
double formula(double Ia, double ka, double C, double kd, double W, double g, double c,
               const std::vector<std::tuple<double, int, int, Vec3, double>>& lights,  // I, n, dl, L, d
               const Vec3& N, const Vec3& E) {
  double I = Ia * ka * C;
  for (const auto& [Ii, n, dl, L, d] : lights) {
    const double LN = glm::dot(L, N);
    if (LN <= 0.0) continue;
    const Vec3 R = 2.0 * LN * N - L;
    const double spec = W * std::pow(std::max(0.0, glm::dot(R, E)), g);
    I += (Ii / n * (n - dl)) / (c + d) * (kd * C * LN + spec);
  }
  return I;
}

TEST(Shading, FormulaAtThreeKindsOfLight) {
  SceneFixture fx(96, 96);
  auto& floor = fx.floor(24.0);
  floor.material.colour = surfsup::Colour::fromRgb({0.9, 0.6, 0.3});
  floor.material.ka = 0.3;
  floor.material.kd = 0.6;
  floor.material.specular = 0.4;
  floor.material.glossiness = 8.0;
  fx.box("box", {2, 2, 2});
  fx.camera({0, -10, 9}, {0, 0, 0}, 50.0);
  fx.option("c", "2.5");
  fx.table.ambient = surfsup::Colour::fromRgb({0.2, 0.25, 0.3});
  fx.pointLight("point", {4, 3, 6}, 0.8);
  fx.infiniteLight("sun", {-0.3, 0.2, -1.0}, 0.5);
  fx.squareLight("square", 1.0, {-3, -2, 7}, 16, surfsup::Sampling::Random, 9);
  const Scene scene = fx.build();
  CollectSink sink;
  const FrameGeometry g = prepareFrame(scene);
  RenderOptions ro;
  renderFrame(scene, g, sink, ro);
  int checked = 0, withShadow = 0;
  for (int y = 0; y < 96; y += 3) {
    for (int x = 0; x < 96; x += 3) {
      const BufferBox& b = sink.boxAt(x, y);
      const std::size_t i = b.index(x, y);
      if (b.object[i] != 0) continue;
      const Vec3 P = b.P[i], N = b.N[i];
      const Vec3 E = glm::normalize(scene.camera.eye() - P);
      std::vector<std::tuple<double, int, int, Vec3, double>> ls;
      for (int l = 0; l < 3; ++l) {
        const SceneLight& light = scene.lights[std::size_t(l)];
        const int dl = int(b.darkness[b.record(l, i)]);
        withShadow += dl > 0;
        Vec3 L;
        double d = 0.0;
        if (light.atInfinity()) {
          L = -light.direction;
        } else {
          d = glm::length(light.position - P);
          L = (light.position - P) / d;
        }
        ls.push_back({light.intensity.x, light.n(), dl, L, d});
      }
      const double want = formula(0.2, 0.3, 0.9, 0.6, 0.4, 8.0, 2.5, ls, N, E);
      const int code = encode8(b.intensity[i].x);
      EXPECT_NEAR(double(code), 255.0 * std::clamp(want, 0.0, 1.0), 1.0) << x << "," << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 300);
  EXPECT_GT(withShadow, 5);
}

TEST(Shading, TwoTransparentPlanesCompositeBackToFront) {
  // No lights: every surface shows Ia ka C, so the composite has a closed form.
  SceneFixture fx(64, 64);
  auto& back = fx.add("back", surfsup::primitives::rectangle(40, 40));
  back.material.colour = surfsup::Colour::fromRgb({1.0, 0.5, 0.25});
  back.material.ka = 1.0;
  auto& far = fx.add("far", surfsup::primitives::rectangle(40, 40), testing::translate({0, 0, 1}));
  far.material.colour = surfsup::Colour::fromRgb({0.0, 1.0, 0.0});
  far.material.ka = 1.0;
  far.material.transmittance = 0.6;
  auto& nearPlane = fx.add("near", surfsup::primitives::rectangle(40, 40), testing::translate({0, 0, 2}));
  nearPlane.material.colour = surfsup::Colour::fromRgb({0.0, 0.0, 1.0});
  nearPlane.material.ka = 1.0;
  nearPlane.material.transmittance = 0.3;
  fx.table.ambient = surfsup::Colour::fromRgb({0.8, 0.8, 0.8});
  fx.camera({0, 0, 10}, {0, 0, 0}, 30.0, {0, 1, 0});
  CollectSink sink;
  const Scene scene = fx.build();
  const FrameGeometry g = prepareFrame(scene);
  RenderOptions ro;
  renderFrame(scene, g, sink, ro);
  const Vec3 I0 = 0.8 * Vec3(1.0, 0.5, 0.25), I1 = 0.8 * Vec3(0, 1, 0), I2 = 0.8 * Vec3(0, 0, 1);
  const Vec3 want = 0.3 * (0.6 * I0 + 0.4 * I1) + 0.7 * I2;
  const BufferBox& b = sink.boxAt(32, 32);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(b.intensity[b.index(32, 32)][k], want[k], 1e-12);
  EXPECT_EQ(b.object[b.index(32, 32)], 0);  // the records keep the opaque cell
}

// The normal in a cell's record is its face's vertex normals interpolated at the cell's world
// point P, after tiling (docs/conformance.md): on the triangles of a sphere's polar fans,
// barycentric coordinates of P, computed here from the triangle's corners.
TEST(Shading, NormalsAreInterpolatedAtTheCellsPoint) {
  SceneFixture fx(96, 96);
  fx.add("ball", surfsup::primitives::sphere(4, 8, 1.0), testing::translate({0, 0, 1}));
  fx.camera({0.5, -1.5, 5}, {0, 0, 1}, 40.0);
  fx.pointLight("lamp", {2, -2, 6});
  const Scene scene = fx.build();
  CollectSink sink;
  renderFrame(scene, prepareFrame(scene), sink, RenderOptions{});
  const surfsup::Polyhedron& mesh = scene.objects[0].mesh;
  int triangles = 0;
  for (int y = 0; y < 96; ++y) {
    for (int x = 0; x < 96; ++x) {
      const BufferBox& b = sink.boxAt(x, y);
      const std::size_t i = b.index(x, y);
      if (b.object[i] != 0) continue;
      const surfsup::Face& f = mesh.faces[std::size_t(b.face[i])];
      if (f.vertices.size() != 3) continue;
      const Vec3 A = mesh.vertices[std::size_t(f.vertices[0])];
      const Vec3 B = mesh.vertices[std::size_t(f.vertices[1])];
      const Vec3 C = mesh.vertices[std::size_t(f.vertices[2])];
      const Vec3 n = glm::cross(B - A, C - A);
      const double whole = glm::dot(n, n);
      const double a = glm::dot(glm::cross(B - b.P[i], C - b.P[i]), n) / whole;
      const double c = glm::dot(glm::cross(A - b.P[i], B - b.P[i]), n) / whole;
      const Vec3 want = glm::normalize(a * mesh.normals[std::size_t(f.normals[0])] +
                                       (1.0 - a - c) * mesh.normals[std::size_t(f.normals[1])] +
                                       c * mesh.normals[std::size_t(f.normals[2])]);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(b.N[i][k], want[k], 1e-9) << x << ", " << y;
      ++triangles;
    }
  }
  EXPECT_GT(triangles, 300);
}

}  // namespace
}  // namespace tempus
