// Each validation rule, passing and failing, with the exact message text.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "surfsup/primitives.h"
#include "surfsup/validation.h"

namespace surfsup {
namespace {

using ::testing::ElementsAre;
using ::testing::MatchesRegex;

Polyhedron mesh(std::vector<Vec3> vertices, std::vector<std::vector<int>> faces) {
  Polyhedron p;
  p.vertices = std::move(vertices);
  for (auto& f : faces) p.faces.push_back(Face{std::move(f), {}});
  return p;
}

void expectAllPass(const Validation& v) {
  EXPECT_TRUE(v.finite);
  EXPECT_TRUE(v.nonDegenerate);
  EXPECT_TRUE(v.planar);
  EXPECT_TRUE(v.closed);
  EXPECT_TRUE(v.outward);
  EXPECT_TRUE(v.convex);
  EXPECT_TRUE(v.messages.empty()) << v.messages.front();
  EXPECT_TRUE(v.renderable());
  EXPECT_TRUE(v.paperCaster());
}

TEST(Validation, BoxPassesEveryCheck) {
  expectAllPass(validate(primitives::box(2, 3, 4), "crate"));
}

TEST(Validation, TetrahedronPassesEveryCheck) {
  expectAllPass(validate(mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                              {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}),
                         "tet"));
}

TEST(Validation, OpenSurfaceIsNotClosedAndNamesEachEdge) {
  const Validation v = validate(primitives::rectangle(1, 1), "panel");
  EXPECT_FALSE(v.closed);
  EXPECT_FALSE(v.outward);
  EXPECT_TRUE(v.planar);
  EXPECT_TRUE(v.convex);
  EXPECT_TRUE(v.renderable());  // open surfaces load
  EXPECT_FALSE(v.paperCaster());
  EXPECT_THAT(
      v.messages,
      ElementsAre(
          "object 'panel': edge 0-1 is used by 1 face (face 0): the surface is not closed",
          "object 'panel': edge 0-3 is used by 1 face (face 0): the surface is not closed",
          "object 'panel': edge 1-2 is used by 1 face (face 0): the surface is not closed",
          "object 'panel': edge 2-3 is used by 1 face (face 0): the surface is not closed"));
  EXPECT_EQ(v.issues[0].check, Check::Closed);
  EXPECT_EQ(v.issues[0].edgeA, 0);
  EXPECT_EQ(v.issues[0].edgeB, 1);
  EXPECT_EQ(v.issues[0].face, 0);
}

TEST(Validation, BoxWithoutTopIsOpen) {
  Polyhedron p = primitives::box(1, 1, 1);
  p.faces.erase(p.faces.begin() + 1);  // the +z face {4, 5, 7, 6}
  const Validation v = validate(p, "tray");
  EXPECT_FALSE(v.closed);
  EXPECT_FALSE(v.outward);
  EXPECT_TRUE(v.renderable());
  ASSERT_EQ(v.messages.size(), 4u);
  EXPECT_EQ(v.messages[0],
            "object 'tray': edge 4-5 is used by 1 face (face 1): the surface is not closed");
}

TEST(Validation, EdgeUsedByThreeFaces) {
  Polyhedron p = primitives::box(1, 1, 1);
  p.vertices.push_back({0, -2, 0});
  p.faces.push_back(Face{{0, 1, 8}, {}});
  const Validation v = validate(p, "fin");
  EXPECT_FALSE(v.closed);
  EXPECT_EQ(v.messages[0],
            "object 'fin': edge 0-1 is used by 3 faces (faces 0, 2, 6): the surface is not closed");
}

TEST(Validation, FlippedFaceIsClosedButNotOutwardAndNotRenderable) {
  Polyhedron p = primitives::box(2, 2, 2);
  std::reverse(p.faces[1].vertices.begin(), p.faces[1].vertices.end());
  const Validation v = validate(p, "crate");
  EXPECT_TRUE(v.closed);
  EXPECT_FALSE(v.outward);
  EXPECT_FALSE(v.renderable());
  EXPECT_THAT(v.messages,
              ElementsAre("object 'crate': edge 4-5 is walked from 5 to 4 by both faces 1 and 2: "
                          "the faces are not consistently oriented",
                          "object 'crate': edge 4-6 is walked from 4 to 6 by both faces 1 and 4: "
                          "the faces are not consistently oriented",
                          "object 'crate': edge 5-7 is walked from 7 to 5 by both faces 1 and 5: "
                          "the faces are not consistently oriented",
                          "object 'crate': edge 6-7 is walked from 6 to 7 by both faces 1 and 3: "
                          "the faces are not consistently oriented"));
}

TEST(Validation, InsideOutBoxEnclosesNegativeVolume) {
  Polyhedron p = primitives::box(2, 2, 2);
  for (Face& f : p.faces) std::reverse(f.vertices.begin(), f.vertices.end());
  const Validation v = validate(p, "crate");
  EXPECT_TRUE(v.closed);
  EXPECT_FALSE(v.outward);
  EXPECT_FALSE(v.renderable());
  EXPECT_THAT(v.messages, ElementsAre("object 'crate': the surface encloses negative volume (-8): "
                                      "its faces are wound clockwise seen from outside"));
}

TEST(Validation, HollowShellIsOutward) {
  // An outer box and an inner box wound inward: a solid with a cavity, volume 8 - 1.
  Polyhedron outer = primitives::box(2, 2, 2);
  Polyhedron inner = primitives::box(1, 1, 1);
  const int base = int(outer.vertices.size());
  for (const Vec3& v : inner.vertices) outer.vertices.push_back(v);
  for (Face f : inner.faces) {
    std::reverse(f.vertices.begin(), f.vertices.end());
    for (int& i : f.vertices) i += base;
    outer.faces.push_back(f);
  }
  const Validation v = validate(outer, "shell");
  EXPECT_TRUE(v.closed);
  EXPECT_TRUE(v.outward);
  EXPECT_DOUBLE_EQ(outer.volume(), 7.0);
  EXPECT_FALSE(v.convex);  // the cavity's faces have the outer box in front of them
}

TEST(Validation, NonPlanarFaceIsReportedWithItsDistance) {
  // A skew quadrilateral: each vertex is h / (2 sqrt(2 h^2 + 4)) from the Newell plane.
  const double h = 0.1;
  const Validation v =
      validate(mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, h}}, {{0, 1, 2, 3}}), "q");
  EXPECT_FALSE(v.planar);
  EXPECT_FALSE(v.renderable());
  ASSERT_EQ(v.messages.size(), 5u);  // planar, then the four open edges
  EXPECT_THAT(v.messages[0],
              MatchesRegex("object 'q': face 0 is not planar: vertex [0-3] is 0\\.0249377 from the "
                           "face's plane \\(tolerance 1\\.41774e-06\\)"));
  EXPECT_EQ(v.issues[0].check, Check::Planar);
  EXPECT_EQ(v.issues[0].face, 0);
}

TEST(Validation, PlanarityWithinToleranceIsAccepted) {
  // 1e-8 off a unit square's plane is within 1e-6 of the diagonal.
  const Validation v =
      validate(mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 1e-8}}, {{0, 1, 2, 3}}), "q");
  EXPECT_TRUE(v.planar);
  EXPECT_TRUE(v.nonDegenerate);
}

TEST(Validation, FaceWithTwoDistinctVertices) {
  const Validation v = validate(mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 0}}), "d");
  EXPECT_FALSE(v.nonDegenerate);
  EXPECT_FALSE(v.renderable());
  EXPECT_EQ(v.messages[0], "object 'd': face 0 has 2 distinct vertices: a face needs at least 3");
}

TEST(Validation, FaceUsingAVertexTwice) {
  const Validation v =
      validate(mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2, 1, 3}}), "d");
  EXPECT_FALSE(v.nonDegenerate);
  EXPECT_EQ(v.messages[0], "object 'd': face 0 uses vertex 1 more than once");
}

TEST(Validation, FaceWithNoArea) {
  const Validation v = validate(mesh({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{0, 1, 2}}), "line");
  EXPECT_FALSE(v.nonDegenerate);
  EXPECT_EQ(v.messages[0], "object 'line': face 0 has no area (0, at most the tolerance 4e-14)");
}

TEST(Validation, FaceWithAZeroLengthEdge) {
  const Validation v =
      validate(mesh({{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2, 3}}), "d");
  EXPECT_FALSE(v.nonDegenerate);
  EXPECT_EQ(v.messages[0], "object 'd': face 0 has an edge of zero length, 0-1");
}

TEST(Validation, FaceIndexOutOfRange) {
  const Validation v = validate(mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 9}}), "d");
  EXPECT_FALSE(v.nonDegenerate);
  EXPECT_EQ(v.messages[0], "object 'd': face 0 refers to vertex 9, but there are 3 vertices");
}

TEST(Validation, NoFaces) {
  const Validation v = validate(Polyhedron{}, "e");
  EXPECT_FALSE(v.nonDegenerate);
  EXPECT_FALSE(v.renderable());
  EXPECT_EQ(v.messages[0], "object 'e': the surface has no faces");
}

TEST(Validation, NotFinite) {
  Polyhedron p = primitives::box(1, 1, 1);
  p.vertices[3].y = std::nan("");
  p.vertices[5].z = HUGE_VAL;
  const Validation v = validate(p, "bad");
  EXPECT_FALSE(v.finite);
  EXPECT_FALSE(v.renderable());
  EXPECT_FALSE(v.planar);  // geometry of non-finite points is not trusted
  EXPECT_THAT(v.messages, ElementsAre("object 'bad': vertex 3 (0.5, nan, -0.5) has a coordinate "
                                      "that is not finite (2 vertices are not finite)"));
}

TEST(Validation, NonFiniteNormal) {
  Polyhedron p = primitives::cylinder(6, 1, 1);
  p.normals[2].x = std::nan("");
  const Validation v = validate(p, "c");
  EXPECT_FALSE(v.finite);
  EXPECT_EQ(v.messages[0],
            "object 'c': normal 2 (nan, 0.866025, 0) has a component that is not finite");
}

TEST(Validation, DentedBoxIsClosedOutwardButNotConvex) {
  // The top of a unit box replaced by four triangles to a centre pushed down to z = 0.25.
  Polyhedron p = primitives::box(1, 1, 1);
  p.faces.erase(p.faces.begin() + 1);
  p.vertices.push_back({0, 0, 0.25});  // vertex 8
  for (auto [a, b] : {std::pair{4, 5}, {5, 7}, {7, 6}, {6, 4}})
    p.faces.push_back(Face{{a, b, 8}, {}});
  const Validation v = validate(p, "dent");
  EXPECT_TRUE(v.closed);
  EXPECT_TRUE(v.outward);
  EXPECT_TRUE(v.renderable());
  EXPECT_FALSE(v.convex);
  EXPECT_FALSE(v.paperCaster());
  ASSERT_FALSE(v.messages.empty());
  EXPECT_THAT(v.messages[0],
              MatchesRegex("object 'dent': vertex [0-9] is [0-9.e-]+ in front of the "
                           "plane of face [0-9]: the object is not convex"));
}

TEST(Validation, NonConvexPolygonFace) {
  // An L-shaped hexagon, counter-clockwise: it turns right at (1, 1).
  const Validation v =
      validate(mesh({{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}},
                    {{0, 1, 2, 3, 4, 5}}),
               "ell");
  EXPECT_TRUE(v.planar);
  EXPECT_TRUE(v.renderable());
  EXPECT_FALSE(v.convex);
  EXPECT_EQ(v.messages[0],
            "object 'ell': face 0 is not a convex polygon: it turns the other way at vertex 3");
}

TEST(Validation, StarPolygonWindsTwice) {
  std::vector<Vec3> star;
  for (int k = 0; k < 5; ++k) {
    const double a = 2.0 * std::numbers::pi * (2 * k) / 5.0;
    star.push_back({std::cos(a), std::sin(a), 0.0});
  }
  const Validation v = validate(mesh(star, {{0, 1, 2, 3, 4}}), "star");
  EXPECT_FALSE(v.convex);
  EXPECT_EQ(
      v.messages[0],
      "object 'star': face 0 is not a convex polygon: its boundary winds around more than once");
}

TEST(Validation, MessagesAreCappedPerCheck) {
  const Validation v = validate(primitives::ngon(20, 1), "disc");
  EXPECT_FALSE(v.closed);
  ASSERT_EQ(v.messages.size(), std::size_t(MAX_ISSUES_PER_CHECK) + 1);
  EXPECT_EQ(v.messages.back(), "object 'disc': 12 more problems (closed) are not listed");
}

TEST(Validation, SubjectNamesTheInstance) {
  const Validation v = validateAs(primitives::rectangle(1, 1), "instance 'floor'");
  EXPECT_EQ(v.messages[0],
            "instance 'floor': edge 0-1 is used by 1 face (face 0): the surface is not closed");
}

TEST(Validation, ToleranceIsRelativeToTheObjectSize) {
  // The same skew quadrilateral at two scales: the verdict does not depend on the units.
  for (double s : {1e-3, 1.0, 1e3}) {
    const Polyhedron p = mesh({{0, 0, 0}, {s, 0, 0}, {s, s, 0}, {0, s, 1e-5 * s}}, {{0, 1, 2, 3}});
    EXPECT_FALSE(validate(p, "q").planar) << s;
    const Polyhedron flat =
        mesh({{0, 0, 0}, {s, 0, 0}, {s, s, 0}, {0, s, 1e-7 * s}}, {{0, 1, 2, 3}});
    EXPECT_TRUE(validate(flat, "q").planar) << s;
  }
}

TEST(Validation, CheckNames) {
  EXPECT_STREQ(checkName(Check::Finite), "finite");
  EXPECT_STREQ(checkName(Check::NonDegenerate), "non-degenerate");
  EXPECT_STREQ(checkName(Check::Planar), "planar");
  EXPECT_STREQ(checkName(Check::Closed), "closed");
  EXPECT_STREQ(checkName(Check::Outward), "outward");
  EXPECT_STREQ(checkName(Check::Convex), "convex");
}

TEST(Validation, LargeConvexMeshIsConvex) {
  // Exercises the support tree on many vertices: a fine sphere is convex, and pushing its
  // north pole (a vertex of triangles only, so every face stays planar) out by 1% tilts the
  // pole's triangles, which then have the vertices below in front of them (or the pole is in
  // front of the next band's faces).
  Polyhedron p = primitives::sphere(64, 128, 1.0);
  EXPECT_TRUE(validate(p, "ball").convex);
  p.vertices[0] *= 1.01;
  const Validation v = validate(p, "ball");
  EXPECT_TRUE(v.planar);
  EXPECT_FALSE(v.convex);
  ASSERT_FALSE(v.issues.empty());
  for (const ValidationIssue& i : v.issues) {
    EXPECT_EQ(i.check, Check::Convex);
    if (i.face >= 0) {
      EXPECT_TRUE(i.face < 128 || i.vertex == 0) << i.message;
    }
  }
}

}  // namespace
}  // namespace surfsup
