// 9. The shading formula evaluated by the test at known cells, and back-to-front compositing of
// transparent planes against its closed form.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "scene_fixture.h"
#include <tempus/encode8.h>
#include <tempus/lanes.h>
#include <tempus/shading.h>
#include <tempus/tiling.h>

namespace tempus {
namespace {

using testing::CollectSink;
using testing::SceneFixture;

// The shading formula of docs/renderer.md ("Shading"), written out again here for one channel.
double formula(
    double Ia, double ka, double C, double kd, double W, double g, double c,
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
  auto& nearPlane =
      fx.add("near", surfsup::primitives::rectangle(40, 40), testing::translate({0, 0, 2}));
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

// resolveCells's P and N, four cells at a time and one face lookup for four cells of one face, are
// the one-cell rule's to the bit: P = eye + (column + row) / w, the face's normal or the
// interpolated one, turned toward the eye on a two-sided surface; an uncovered cell's P and N are
// 0. Boxes 37 wide (not a multiple of four), a smooth ball beside flat faces, an open wall seen
// from behind and from in front.
TEST(Shading, ResolvedCellsKeepTheOneCellBits) {
  SceneFixture fx(101, 77);
  fx.table.boxSize = 37;
  fx.floor(9.0);
  fx.add("ball", surfsup::primitives::sphere(6, 10, 1.0), testing::translate({1.0, 0.5, 1.0}));
  fx.box("block", {1.5, 1.5, 1.5}, -1.5, 0.5);
  // An open wall standing across the view, turned so the eye sees its back (normal away).
  fx.add("wall", surfsup::primitives::rectangle(3.0, 2.0),
         testing::translate({-0.5, -2.0, 1.0}) *
             glm::rotate(glm::dmat4(1.0), glm::radians(-100.0), Vec3(1, 0, 0)));
  fx.camera({0, -9, 7}, {0, 0, 0.5}, 50.0);
  fx.pointLight("lamp", {3, -2, 6});
  const Scene scene = fx.build();
  CollectSink sink;
  renderFrame(scene, prepareFrame(scene), sink, RenderOptions{});
  const auto same = [](const Vec3& a, const Vec3& b) {
    for (int c = 0; c < 3; ++c) {
      if (std::bit_cast<std::uint64_t>(a[c]) != std::bit_cast<std::uint64_t>(b[c])) return false;
    }
    return true;
  };
  const Camera& camera = scene.camera;
  int uncovered = 0, smooth = 0, turned = 0, kept = 0, runs = 0;
  for (const BufferBox& b : sink.boxes) {
    for (int y = b.rect.y0; y < b.rect.y1; ++y) {
      for (int x = b.rect.x0; x < b.rect.x1; ++x) {
        const std::size_t i = b.index(x, y);
        Vec3 P(0.0), N(0.0);
        if (b.object[i] >= 0) {
          const SceneObject& o = scene.objects[std::size_t(b.object[i])];
          const std::size_t f = std::size_t(b.face[i]);
          P = camera.eye() + (camera.rayColumn(x + 0.5) + camera.rayRow(y + 0.5)) / b.w[i];
          N = surfaceNormal(o, b.face[i], P);
          const bool away = o.twoSided() && glm::dot(o.planes[f].normal, camera.eye() - P) < 0.0;
          if (away) N = -N;
          smooth += !flatFace(o.mesh.faces[f]);
          turned += away;
          kept += o.twoSided() && !away;
        } else {
          ++uncovered;
        }
        ASSERT_TRUE(same(b.P[i], P)) << "P at " << x << ", " << y;
        ASSERT_TRUE(same(b.N[i], N)) << "N at " << x << ", " << y;
        // Four cells of one face, starting where resolveCells's groups of four start.
        if ((x - b.rect.x0) % 4 == 0 && x + 4 <= b.rect.x1 && b.object[i] >= 0) {
          bool run = true;
          for (std::size_t k = 1; k < 4; ++k)
            run = run && b.object[i + k] == b.object[i] && b.face[i + k] == b.face[i];
          runs += run;
        }
      }
    }
  }
  EXPECT_GT(uncovered, 0);
  EXPECT_GT(smooth, 100);
  EXPECT_GT(turned, 100);
  EXPECT_GT(kept, 100);
  EXPECT_GT(runs, 200);
}

// encode8Row, four values at a time, codes every value as encode8 does: zeros of both signs, NaN,
// infinities, values just inside and outside [0, 1], the values nearest the halves between codes
// and their neighbours, in rows of every length from 0 to 13 at every offset.
TEST(Encode8, ARowGivesEachValuesCode) {
  std::vector<double> values = {0.0,
                                -0.0,
                                std::numeric_limits<double>::quiet_NaN(),
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::denorm_min(),
                                -1e-300,
                                1.0,
                                std::nextafter(1.0, 0.0),
                                std::nextafter(1.0, 2.0),
                                2.5,
                                -0.25};
  for (int code = 0; code < 255; ++code) {
    const double half = (code + 0.5) / 255.0;
    values.push_back(half);
    values.push_back(std::nextafter(half, 0.0));
    values.push_back(std::nextafter(half, 1.0));
    values.push_back(code / 255.0);
  }
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> unit(-0.1, 1.1);
  for (int k = 0; k < 2000; ++k) values.push_back(unit(rng));
  std::vector<std::uint8_t> out(values.size());
  encode8Row(values.data(), out.data(), values.size());
  for (std::size_t k = 0; k < values.size(); ++k) {
    ASSERT_EQ(int(out[k]), int(encode8(values[k]))) << "value " << values[k] << " at " << k;
  }
  for (std::size_t n = 0; n <= 13; ++n) {
    for (std::size_t at = 0; at < 8; ++at) {
      std::vector<std::uint8_t> row(n + 2, 0xAB);
      encode8Row(values.data() + at, row.data() + 1, n);
      EXPECT_EQ(row.front(), 0xAB);
      EXPECT_EQ(row.back(), 0xAB);  // nothing written past the row
      for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(row[k + 1], encode8(values[at + k]));
    }
  }
}

// A lane's square root and quotient are the scalar's to the bit, the IEEE operations being
// correctly rounded whatever carries them out: ordinary values, tiny and huge ones, subnormals,
// zeros of both signs, infinities.
TEST(Shading, ALaneGivesTheScalarsBits) {
  std::mt19937_64 rng(25);
  std::uniform_real_distribution<double> mantissa(1.0, 2.0);
  std::uniform_int_distribution<int> exponent(-1074, 1023);
  const auto value = [&] {
    return std::ldexp(mantissa(rng), exponent(rng)) * (rng() % 2 ? 1.0 : -1.0);
  };
  const double special[] = {0.0,
                            -0.0,
                            std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::denorm_min(),
                            std::numeric_limits<double>::min(),
                            std::numeric_limits<double>::max(),
                            1.0,
                            3.0};
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  int compared = 0;
  for (int round = 0; round < 4096; ++round) {
    double a[4], b[4];
    for (int k = 0; k < 4; ++k) {
      a[k] = round < 64 ? special[(round + k) % 8] : value();
      b[k] = round < 64 ? special[(round / 8 + 3 * k) % 8] : value();
    }
    const lanes::F64x4 va{a[0], a[1], a[2], a[3]}, vb{b[0], b[1], b[2], b[3]};
    const lanes::F64x4 q = va / vb, r = lanes::sqrt(va * va), s = va + vb * va;
    for (int k = 0; k < 4; ++k) {
      const double sq = std::sqrt(a[k] * a[k]);
      const double quotient = a[k] / b[k];
      const double sum = a[k] + b[k] * a[k];
      // A NaN's payload is the machine's; that both are NaN is what must agree.
      EXPECT_EQ(std::isnan(q[k]), std::isnan(quotient));
      EXPECT_EQ(std::isnan(s[k]), std::isnan(sum));
      if (!std::isnan(quotient)) {
        EXPECT_EQ(bits(q[k]), bits(quotient)) << a[k] << " / " << b[k];
      }
      if (!std::isnan(sum)) {
        EXPECT_EQ(bits(s[k]), bits(sum)) << a[k] << ", " << b[k];
      }
      EXPECT_EQ(bits(r[k]), bits(sq)) << a[k];
      ++compared;
    }
  }
  EXPECT_EQ(compared, 4 * 4096);
  const lanes::F64x4 picked =
      lanes::select(lanes::I64x4{-1, 0, 0, -1}, lanes::splat(1.0), lanes::splat(-0.0));
  EXPECT_EQ(bits(picked[0]), bits(1.0));
  EXPECT_EQ(bits(picked[1]), bits(-0.0));
  EXPECT_EQ(bits(picked[2]), bits(-0.0));
  EXPECT_EQ(bits(picked[3]), bits(1.0));
}

// shadeBox, which shades four neighbouring cells at once where it can, leaves every cell the bits
// shadeCell computes for it alone: boxes whose widths are not multiples of four, groups of four
// that mix objects, uncovered cells, a specular object and a light's shape (shaded one by one),
// a point, an infinite and a distributed light, under both fusions.
TEST(Shading, FourCellsAtOnceKeepEachCellsBits) {
  for (const bool unite : {false, true}) {
    SceneFixture fx(101, 77);
    fx.table.boxSize = 37;
    auto& floor = fx.floor(9.0);
    floor.material.colour = surfsup::Colour::fromRgb({0.9, 0.6, 0.3});
    fx.box("dull", {1.5, 1.5, 1.5}, -1.0, 0.5);
    auto& shiny = fx.box("shiny", {1.0, 1.0, 2.0}, 1.5, -0.5);
    shiny.material.specular = 0.5;
    shiny.material.glossiness = 12.0;
    fx.camera({0, -9, 7}, {0, 0, 0.5}, 45.0);
    fx.option("c", "1.5");
    if (unite) {
      fx.option("fusion", "union");
      fx.option("light-shading", "points");
    }
    fx.pointLight("point", {3, 2, 5}, 0.7);
    // Grey lights take one quotient for their three equal channels; coloured ones three.
    fx.pointLight("amber", {-3, -2, 4}).intensity = surfsup::Colour::fromRgb({0.6, 0.4, 0.2});
    fx.infiniteLight("sun", {-0.4, 0.3, -1.0}, 0.4);
    fx.squareLight("square", 1.0, {-2, -1, 4}, 12, surfsup::Sampling::Random, 7);
    const Scene scene = fx.build();
    CollectSink sink;
    renderFrame(scene, prepareFrame(scene), sink, RenderOptions{});
    int covered = 0, uncovered = 0, mixed = 0, specular = 0;
    for (const BufferBox& b : sink.boxes) {
      for (std::size_t i = 0; i < b.cells(); ++i) {
        const Vec3 want = shadeCell(b, scene, i);
        for (int c = 0; c < 3; ++c) {
          ASSERT_EQ(std::bit_cast<std::uint64_t>(b.intensity[i][c]),
                    std::bit_cast<std::uint64_t>(want[c]))
              << "box at " << b.rect.x0 << "," << b.rect.y0 << " cell " << i << " channel " << c;
        }
        const int o = b.object[i];
        (o >= 0 ? covered : uncovered) += 1;
        if (o >= 0 && scene.objects[std::size_t(o)].material.specular != 0.0) ++specular;
        if (i % 4 == 3 && (b.object[i] != b.object[i - 1] || b.object[i - 1] != b.object[i - 3]))
          ++mixed;
      }
    }
    EXPECT_GT(covered, 1000);
    EXPECT_GT(uncovered, 0);
    EXPECT_GT(mixed, 10);
    EXPECT_GT(specular, 50);
  }
}

}  // namespace
}  // namespace tempus
