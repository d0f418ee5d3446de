// Reading every statement of the .surf format into the symbol table.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "surf_test_util.h"
#include "surfsup/primitives.h"

namespace surfsup {
namespace {

using test::Loaded;
using test::loadText;

Loaded loadOk(const std::string& text) {
  Loaded l = loadText(text);
  EXPECT_TRUE(l.ok) << l.errors();
  EXPECT_EQ(l.diagnostics.all().size(), 0u) << l.errors();
  return l;
}

void expectSameSurface(const Polyhedron& a, const Polyhedron& b) {
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.normals, b.normals);
  ASSERT_EQ(a.faces.size(), b.faces.size());
  for (std::size_t i = 0; i < a.faces.size(); ++i) {
    EXPECT_EQ(a.faces[i].vertices, b.faces[i].vertices);
    EXPECT_EQ(a.faces[i].normals, b.faces[i].normals);
  }
}

TEST(Reader, EveryPrimitiveShape) {
  const Loaded l = loadOk(
      "object b box 2 3 4\n"
      "object r rectangle 2 1\n"
      "object p polygon 0 0 0 1 0 0 0 1 0\n"
      "object n ngon 6 1.5\n"
      "object pr prism 5 1 2\n"
      "object c cylinder 8 1 2\n"
      "object py pyramid 4 1 3\n"
      "object s sphere 4 8 2\n");
  const SymbolTable& t = l.table;
  ASSERT_EQ(t.objects.size(), 8u);
  expectSameSurface(t.findObject("b")->local, primitives::box(2, 3, 4));
  expectSameSurface(t.findObject("r")->local, primitives::rectangle(2, 1));
  expectSameSurface(t.findObject("p")->local,
                    primitives::polygon({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
  expectSameSurface(t.findObject("n")->local, primitives::ngon(6, 1.5));
  expectSameSurface(t.findObject("pr")->local, primitives::prism(5, 1, 2));
  expectSameSurface(t.findObject("c")->local, primitives::cylinder(8, 1, 2));
  expectSameSurface(t.findObject("py")->local, primitives::pyramid(4, 1, 3));
  expectSameSurface(t.findObject("s")->local, primitives::sphere(4, 8, 2));
  EXPECT_EQ(t.findObject("b")->source, "box 2 3 4");
  EXPECT_EQ(t.findObject("p")->source, "polygon 0 0 0 1 0 0 0 1 0");
  EXPECT_EQ(t.findObject("b")->where.str(), "t.surf:1:1");
  EXPECT_EQ(t.findObject("s")->where.str(), "t.surf:8:1");
  EXPECT_TRUE(t.findObject("b")->validation.paperCaster());
  EXPECT_FALSE(t.findObject("r")->validation.closed);
}

TEST(Reader, MeshBlock) {
  const Loaded l = loadOk(
      "object tet mesh  # a tetrahedron\n"
      "  vertex 0 0 0\n"
      "  vertex 1 0 0\n"
      "  # comments and blank lines may stand inside\n"
      "\n"
      "  vertex 0 1 0\n"
      "  vertex 0 0 1\n"
      "  face 0 2 1\n"
      "  face 0 1 3\n"
      "  face 0 3 2\n"
      "  face 1 2 3\n"
      "end\n");
  const ObjectDef* tet = l.table.findObject("tet");
  ASSERT_NE(tet, nullptr);
  EXPECT_EQ(tet->source, "mesh");
  EXPECT_EQ(tet->local.vertices.size(), 4u);
  EXPECT_EQ(tet->local.faces[3].vertices, (std::vector<int>{1, 2, 3}));
  EXPECT_FALSE(tet->local.hasVertexNormals());
  EXPECT_TRUE(tet->validation.paperCaster());
  EXPECT_DOUBLE_EQ(tet->local.volume(), 1.0 / 6.0);
}

TEST(Reader, MeshVertexNormalsAreNormalised) {
  const Loaded l = loadOk(
      "object tri mesh\n"
      "  vertex 0 0 0 normal 0 0 2\n"
      "  vertex 1 0 0 normal 0 0 1\n"
      "  vertex 0 1 0 normal 3 0 4\n"
      "  face 0 1 2\n"
      "end\n");
  const Polyhedron& p = l.table.findObject("tri")->local;
  EXPECT_TRUE(p.hasVertexNormals());
  EXPECT_EQ(p.normals[0], Vec3(0, 0, 1));
  EXPECT_EQ(p.normals[2], Vec3(0.6, 0, 0.8));
  EXPECT_EQ(p.faces[0].normals, (std::vector<int>{0, 1, 2}));
}

TEST(Reader, MaterialsInHsvAndRgb) {
  const Loaded l = loadOk(
      "material red colour hsv 0 1 1 ka 0.1 kd 0.7 specular 0.5 glossiness 20 transmittance 0.25\n"
      "material grey kd 0.5 colour rgb 0.5 0.5 0.5\n"
      "material plain\n");
  const Material& red = l.table.materials.at("red");
  EXPECT_EQ(red.colour.form, Colour::Form::HSV);
  EXPECT_EQ(red.colour.rgb(), Rgb(1, 0, 0));
  EXPECT_EQ(red.ka, 0.1);
  EXPECT_EQ(red.kd, 0.7);
  EXPECT_EQ(red.specular, 0.5);
  EXPECT_EQ(red.glossiness, 20.0);
  EXPECT_EQ(red.transmittance, 0.25);
  const Material& grey = l.table.materials.at("grey");
  EXPECT_EQ(grey.colour.form, Colour::Form::RGB);
  EXPECT_EQ(grey.colour.rgb(), Rgb(0.5, 0.5, 0.5));
  EXPECT_EQ(grey.kd, 0.5);
  const Material& plain = l.table.materials.at("plain");
  EXPECT_EQ(plain.ka, Material{}.ka);
  EXPECT_EQ(plain.colour.rgb(), Rgb(1, 1, 1));
}

TEST(Reader, InstanceTransformsInOrderAndWorldValidation) {
  const Loaded l = loadOk(
      "object crate box 2 2 2\n"
      "object floor rectangle 10 10\n"
      "material red colour rgb 1 0 0\n"
      "instance a crate material red translate 1 0 0 rotate z 90 scale 2\n"
      "instance b floor drawn off\n"
      "instance c floor casts on\n"
      "instance d crate casts off scale 1 2 3\n");
  const SymbolTable& t = l.table;
  ASSERT_EQ(t.instances.size(), 4u);
  const Instance& a = t.instances[0];
  EXPECT_EQ(a.object, "crate");
  EXPECT_EQ(a.material.name, "red");
  ASSERT_EQ(a.transform.size(), 3u);
  EXPECT_EQ(a.transform[1].kind, TransformStep::Kind::Rotate);
  EXPECT_EQ(a.transform[1].axis, 'z');
  EXPECT_EQ(a.transform[2].v, Vec3(2, 2, 2));
  EXPECT_EQ(a.transform[2].where.str(), "t.surf:4:59");
  // The crate's centre goes to (1, 0, 0), then to (0, 1, 0), then to (0, 2, 0).
  const Vec3 c = a.world.centroid();
  EXPECT_NEAR(c.x, 0.0, 1e-12);
  EXPECT_NEAR(c.y, 2.0, 1e-12);
  EXPECT_NEAR(a.world.volume(), 64.0, 1e-9);
  EXPECT_TRUE(a.castsShadows);  // closed: casts by default
  EXPECT_FALSE(a.castsGiven);
  EXPECT_TRUE(a.validation.paperCaster());
  const Instance& b = t.instances[1];
  EXPECT_FALSE(b.castsShadows);  // open: casts nothing unless asked
  EXPECT_FALSE(b.drawn);
  EXPECT_EQ(b.material.name, "");
  EXPECT_EQ(b.validation.messages[0],
            "instance 'b': edge 0-1 is used by 1 face (face 0): the surface is not closed");
  EXPECT_TRUE(t.instances[2].castsShadows);
  EXPECT_TRUE(t.instances[2].castsGiven);
  EXPECT_FALSE(t.instances[3].castsShadows);
  EXPECT_EQ(t.instances[3].transform[0].v, Vec3(1, 2, 3));
  EXPECT_EQ(t.findInstance("d"), &t.instances[3]);
}

TEST(Reader, MirroredInstanceStaysOutward) {
  const Loaded l = loadOk("object p pyramid 3 1 1\ninstance m p scale -1 1 1\n");
  const Instance& m = l.table.instances[0];
  EXPECT_TRUE(m.validation.outward);
  EXPECT_GT(m.world.volume(), 0.0);
}

TEST(Reader, EachKindOfLight) {
  const Loaded l = loadOk(
      "object panel rectangle 2 2\n"
      "light sun infinite direction 0 0 -2 intensity hsv 0 0 1\n"
      "light bulb point position 1 2 3 intensity rgb 2 2 2\n"
      "light area distributed panel rotate x 180 translate 0 0 4 intensity hsv 60 0.5 1.5 points "
      "20\n"
      "light grid distributed panel intensity rgb 1 1 1 points 9 sampling lattice drawn on casts "
      "on\n"
      "light strata distributed panel intensity rgb 1 1 1 points 16 sampling stratified seed 7\n");
  const SymbolTable& t = l.table;
  ASSERT_EQ(t.lights.size(), 5u);
  EXPECT_EQ(t.lights[0].kind, LightKind::Infinite);
  EXPECT_EQ(t.lights[0].direction, Vec3(0, 0, -1));
  EXPECT_EQ(t.lights[1].kind, LightKind::Point);
  EXPECT_EQ(t.lights[1].position, Vec3(1, 2, 3));
  EXPECT_EQ(t.lights[1].intensity.rgb(), Rgb(2, 2, 2));
  const Light& area = t.lights[2];
  EXPECT_EQ(area.kind, LightKind::Distributed);
  EXPECT_EQ(area.shapeObject, "panel");
  EXPECT_EQ(area.points, 20);
  EXPECT_EQ(area.sampling, Sampling::Random);
  EXPECT_EQ(area.seed, 1u);
  EXPECT_FALSE(area.drawn);
  EXPECT_FALSE(area.castsShadows);
  EXPECT_DOUBLE_EQ(area.shape.area(), 4.0);
  EXPECT_EQ(area.shape.centroid(), Vec3(0, 0, 4));
  EXPECT_NEAR(area.shape.faceNormal(0).z, -1.0, 1e-12);  // turned to face down
  EXPECT_EQ(area.intensity.rgb(), Rgb(1.5, 1.5, 0.75));
  EXPECT_EQ(t.lights[3].sampling, Sampling::Lattice);
  EXPECT_TRUE(t.lights[3].drawn);
  EXPECT_TRUE(t.lights[3].castsShadows);
  EXPECT_EQ(t.lights[4].sampling, Sampling::Stratified);
  EXPECT_EQ(t.lights[4].seed, 7u);
  EXPECT_EQ(t.findLight("grid"), &t.lights[3]);
}

TEST(Reader, CameraImageBoxAmbientOptions) {
  const Loaded l = loadOk(
      "camera eye 0 -10 5 look 0 0 0 up 0 0 1 fov 35 near 0.5\n"
      "image 640 480\n"
      "box 32\n"
      "ambient hsv 0 0 0.1\n"
      "option volumes counting\n");
  const SymbolTable& t = l.table;
  EXPECT_TRUE(t.camera.given);
  EXPECT_EQ(t.camera.eye, Vec3(0, -10, 5));
  EXPECT_EQ(t.camera.fovDegrees, 35.0);
  EXPECT_EQ(t.camera.nearPlane, 0.5);
  EXPECT_EQ(t.width, 640);
  EXPECT_EQ(t.height, 480);
  EXPECT_EQ(t.boxSize, 32);
  EXPECT_EQ(t.ambient.rgb(), Rgb(0.1, 0.1, 0.1));
  EXPECT_EQ(t.option("volumes"), "counting");
  EXPECT_EQ(t.options[0].where.str(), "t.surf:5:1");
}

TEST(Reader, DefaultsWhenNotGiven) {
  const Loaded l = loadOk("object b box 1 1 1\n");
  EXPECT_FALSE(l.table.camera.given);
  EXPECT_EQ(l.table.width, 512);
  EXPECT_EQ(l.table.boxSize, 64);
  EXPECT_EQ(l.table.files, (std::vector<std::string>{"t.surf"}));
}

TEST(Reader, NumbersAsWritten) {
  const Loaded l = loadOk("object b box +2 .5 1e-1\nobject c box 2. 0.25E1 3\n");
  expectSameSurface(l.table.findObject("b")->local, primitives::box(2, 0.5, 0.1));
  expectSameSurface(l.table.findObject("c")->local, primitives::box(2, 2.5, 3));
}

TEST(Reader, CrLfLineEndingsAndTabs) {
  const Loaded l = loadOk("object\tb box 1 1 1\r\ninstance i b\r\n");
  EXPECT_EQ(l.table.instances.size(), 1u);
}

TEST(Reader, UnusedMeshVertexIsAWarning) {
  const Loaded l = loadText(
      "object tri mesh\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n  vertex 5 5 5\n"
      "  face 0 1 2\nend\n");
  EXPECT_TRUE(l.ok);
  EXPECT_EQ(l.errors(), "t.surf:5:3: warning: vertex 3 is not used by any face\n");
}

}  // namespace
}  // namespace surfsup
