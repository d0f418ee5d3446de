// Transforms applied in the order written, mirrors that keep a surface outward, and normals by
// the inverse transpose; and the polyhedron measures the transforms rely on.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "surfsup/primitives.h"
#include "surfsup/transform.h"
#include "surfsup/validation.h"

namespace surfsup {
namespace {

TransformStep translate(double x, double y, double z) {
  TransformStep s;
  s.kind = TransformStep::Kind::Translate;
  s.v = {x, y, z};
  return s;
}
TransformStep rotate(char axis, double degrees) {
  TransformStep s;
  s.kind = TransformStep::Kind::Rotate;
  s.axis = axis;
  s.degrees = degrees;
  return s;
}
TransformStep scale(double x, double y, double z) {
  TransformStep s;
  s.kind = TransformStep::Kind::Scale;
  s.v = {x, y, z};
  return s;
}

Vec3 apply(const glm::dmat4& m, const Vec3& p) { return Vec3(m * glm::dvec4(p, 1.0)); }

void expectNear(const Vec3& a, const Vec3& b) {
  EXPECT_NEAR(a.x, b.x, 1e-12);
  EXPECT_NEAR(a.y, b.y, 1e-12);
  EXPECT_NEAR(a.z, b.z, 1e-12);
}

TEST(Transform, EmptyIsIdentity) { EXPECT_EQ(composeTransform({}), glm::dmat4(1.0)); }

TEST(Transform, StepsApplyInTheOrderWritten) {
  // "translate 1 0 0 rotate z 90": move first, then rotate the moved point about the origin.
  expectNear(apply(composeTransform({translate(1, 0, 0), rotate('z', 90)}), {0, 0, 0}), {0, 1, 0});
  // "rotate z 90 translate 1 0 0": rotating the origin leaves it, then it moves.
  expectNear(apply(composeTransform({rotate('z', 90), translate(1, 0, 0)}), {0, 0, 0}), {1, 0, 0});
  // "scale 2 translate 1 0 0" and the other way round.
  expectNear(apply(composeTransform({scale(2, 2, 2), translate(1, 0, 0)}), {1, 0, 0}), {3, 0, 0});
  expectNear(apply(composeTransform({translate(1, 0, 0), scale(2, 2, 2)}), {1, 0, 0}), {4, 0, 0});
}

TEST(Transform, RotationsAreRightHanded) {
  expectNear(apply(composeTransform({rotate('x', 90)}), {0, 1, 0}), {0, 0, 1});
  expectNear(apply(composeTransform({rotate('y', 90)}), {0, 0, 1}), {1, 0, 0});
  expectNear(apply(composeTransform({rotate('z', 90)}), {1, 0, 0}), {0, 1, 0});
  expectNear(apply(composeTransform({rotate('z', -90), rotate('z', 90)}), {1, 2, 3}), {1, 2, 3});
}

TEST(Transform, TransformedMovesVerticesAndKeepsMeasures) {
  const Polyhedron box = primitives::box(1, 2, 3);
  const Polyhedron moved =
      box.transformed(composeTransform({rotate('x', 30), rotate('z', 45), translate(5, -1, 2)}));
  EXPECT_NEAR(moved.volume(), 6.0, 1e-12);
  EXPECT_NEAR(moved.area(), box.area(), 1e-12);
  expectNear(moved.centroid(), {5, -1, 2});
  const Validation v = validate(moved, "moved");
  EXPECT_TRUE(v.paperCaster()) << (v.messages.empty() ? "" : v.messages[0]);
}

TEST(Transform, NonUniformScaleScalesVolume) {
  const Polyhedron p =
      primitives::prism(8, 1.0, 1.0).transformed(composeTransform({scale(2, 3, 0.5)}));
  EXPECT_NEAR(p.volume(), primitives::prism(8, 1.0, 1.0).volume() * 3.0, 1e-12);
  EXPECT_TRUE(validate(p, "squashed").paperCaster());
}

TEST(Transform, MirrorKeepsTheSurfaceOutward) {
  for (const TransformStep& mirror : {scale(-1, 1, 1), scale(1, -2, 1), scale(-1, -1, -1)}) {
    const Polyhedron p = primitives::pyramid(5, 1.0, 2.0);
    const glm::dmat4 m = composeTransform({mirror, translate(0, 0, 1)});
    const Polyhedron q = p.transformed(m);
    EXPECT_GT(q.volume(), 0.0);
    const Validation v = validate(q, "mirrored");
    EXPECT_TRUE(v.closed && v.outward && v.convex) << (v.messages.empty() ? "" : v.messages[0]);
    const Vec3 c = q.centroid();
    for (std::size_t f = 0; f < q.faceCount(); ++f) {
      EXPECT_GT(glm::dot(q.faceNormal(f), q.faceCentroid(f) - c), 0.0);
    }
  }
}

TEST(Transform, MirroredVertexNormalsStayOutward) {
  const Polyhedron q =
      primitives::sphere(6, 12, 1.0).transformed(composeTransform({scale(-1, 1, 1)}));
  for (const Face& f : q.faces) {
    for (std::size_t k = 0; k < f.vertices.size(); ++k) {
      const Vec3 v = q.vertices[std::size_t(f.vertices[k])];
      const Vec3 n = q.normals[std::size_t(f.normals[k])];
      EXPECT_NEAR(glm::length(n - v), 0.0, 1e-12);  // a unit sphere's outward normal is its point
    }
  }
}

TEST(Transform, NormalsByInverseTranspose) {
  // A cylinder stretched to an elliptic one: each side normal must stay perpendicular to the
  // stretched circle's tangent, which only the inverse transpose gives.
  const int n = 16;
  const glm::dmat4 m = composeTransform({scale(2, 1, 1)});
  const Polyhedron c = primitives::cylinder(n, 1.0, 1.0).transformed(m);
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * 3.14159265358979323846 * k / n;
    const Vec3 tangent = Vec3(m * glm::dvec4(-std::sin(a), std::cos(a), 0.0, 0.0));
    const Vec3 normal = c.normals[std::size_t(k)];
    EXPECT_NEAR(glm::length(normal), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(normal, tangent), 0.0, 1e-12) << k;
    const Vec3 expected = glm::normalize(Vec3(std::cos(a) / 2.0, std::sin(a), 0.0));
    EXPECT_NEAR(glm::length(normal - expected), 0.0, 1e-12) << k;
  }
}

TEST(Polyhedron, CentroidOfAnOpenSurfaceIsItsAreaCentroid) {
  // A rectangle lifted to z = 4: its centroid is its centre, not the centre of a cone from the
  // origin (which a signed "volume" would give).
  const Polyhedron p =
      primitives::rectangle(2, 1).transformed(composeTransform({translate(1, 0, 4)}));
  EXPECT_EQ(p.centroid(), Vec3(1, 0, 4));
}

TEST(Polyhedron, EdgesListEachUse) {
  const Polyhedron p = primitives::box(1, 1, 1);
  const std::vector<Edge> edges = p.edges();
  ASSERT_EQ(edges.size(), 12u);
  EXPECT_EQ(edges[0].a, 0);
  EXPECT_EQ(edges[0].b, 1);
  ASSERT_EQ(edges[0].uses.size(), 2u);
  EXPECT_EQ(edges[0].uses[0].face, 0);  // -z face walks 1 -> 0
  EXPECT_FALSE(edges[0].uses[0].forward);
  EXPECT_EQ(edges[0].uses[1].face, 2);  // -y face walks 0 -> 1
  EXPECT_TRUE(edges[0].uses[1].forward);
}

TEST(Polyhedron, FacePlaneContainsTheFace) {
  const Polyhedron p =
      primitives::box(2, 2, 2).transformed(composeTransform({rotate('y', 37), translate(1, 2, 3)}));
  for (std::size_t f = 0; f < p.faceCount(); ++f) {
    const auto [n, d] = p.facePlane(f);
    for (int i : p.faces[f].vertices)
      EXPECT_NEAR(glm::dot(n, p.vertices[std::size_t(i)]) + d, 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace surfsup
