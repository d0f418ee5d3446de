// Each diagnostic of the reader: its exact text and the line:col of the token it points at.
#include <gtest/gtest.h>

#include "surf_test_util.h"

namespace surfsup {
namespace {

// The diagnostics of loading `text` as t.surf, one per line.
std::string errorsOf(const std::string& text) {
  const test::Loaded l = test::loadText(text);
  EXPECT_FALSE(l.ok);
  return l.errors();
}

const std::string BOX = "object b box 1 1 1\n";

// Numbers.
TEST(Diagnostics, MalformedNumber) {
  EXPECT_EQ(errorsOf("object b box 1.2.3 1 1\n"),
            "t.surf:1:14: error: malformed number '1.2.3' for the x size of 'box'\n");
}
TEST(Diagnostics, HexadecimalIsMalformed) {
  EXPECT_EQ(errorsOf("object b box 0x10 1 1\n"),
            "t.surf:1:14: error: malformed number '0x10' for the x size of 'box'\n");
}
TEST(Diagnostics, WordWhereANumberIsExpected) {
  EXPECT_EQ(errorsOf("object b box 1 one 1\n"),
            "t.surf:1:16: error: expected a number for the y size of 'box', found 'one'\n");
}
TEST(Diagnostics, NaN) {
  EXPECT_EQ(errorsOf("object b box 1 1 nan\n"),
            "t.surf:1:18: error: 'nan' is not a finite number (for the z size of 'box')\n");
}
TEST(Diagnostics, Infinity) {
  EXPECT_EQ(
      errorsOf("instance i b translate -inf 0 0\n"),
      "t.surf:1:12: error: undefined object 'b' (an object must be defined before it is used)\n"
      "t.surf:1:24: error: '-inf' is not a finite number (for 'translate')\n");
}
TEST(Diagnostics, NumberOutOfRange) {
  EXPECT_EQ(errorsOf("object b box 1e999 1 1\n"),
            "t.surf:1:14: error: number '1e999' for the x size of 'box' is out of range: it is "
            "not a finite double-precision value\n");
}
TEST(Diagnostics, NumbersAtTheEdgesOfTheDoubles) {
  // Below the smallest subnormal and above the largest double are out of range; a subnormal and
  // a number with trailing characters is malformed (the reader parses with strtod in every build).
  EXPECT_EQ(errorsOf("object b box 1e-400 1 1\n"),
            "t.surf:1:14: error: number '1e-400' for the x size of 'box' is out of range: it is "
            "not a finite double-precision value\n");
  EXPECT_EQ(errorsOf("object b box 1.7976931348623159e308 1 1\n"),
            "t.surf:1:14: error: number '1.7976931348623159e308' for the x size of 'box' is out of "
            "range: it is not a finite double-precision value\n");
  EXPECT_EQ(errorsOf("object b box 1e-310 1 -.5e\n"),
            "t.surf:1:23: error: malformed number '-.5e' for the z size of 'box'\n");
  EXPECT_EQ(errorsOf("object b box 2 - 1\n"),
            "t.surf:1:16: error: malformed number '-' for the y size of 'box'\n");
}
TEST(Diagnostics, IntegerExpected) {
  EXPECT_EQ(
      errorsOf("object n ngon 5.5 1\n"),
      "t.surf:1:15: error: expected an integer for the number of sides of 'ngon', found '5.5'\n");
}
TEST(Diagnostics, MissingNumberAtTheEndOfTheLine) {
  EXPECT_EQ(
      errorsOf("object b box 1 1\n"),
      "t.surf:1:18: error: expected a number for the z size of 'box', found the end of the line\n");
}
TEST(Diagnostics, ExtraNumber) {
  EXPECT_EQ(errorsOf("object b box 1 1 1 1\n"),
            "t.surf:1:20: error: unexpected '1' after the size of 'box'\n");
}

// Statements and parameters.
TEST(Diagnostics, UnknownStatement) {
  EXPECT_EQ(errorsOf("objekt b box 1 1 1\n"),
            "t.surf:1:1: error: unknown statement 'objekt'; expected one of: object, material, "
            "instance, light, camera, image, box, ambient, option, include\n");
}
TEST(Diagnostics, UnknownShape) {
  EXPECT_EQ(errorsOf("object w wedge 1\n"),
            "t.surf:1:10: error: unknown shape 'wedge' for object 'w'; expected one of: box, "
            "rectangle, polygon, ngon, prism, cylinder, pyramid, sphere, obj, mesh\n");
}
TEST(Diagnostics, UnknownParameter) {
  EXPECT_EQ(errorsOf("material m shine 3 kd 0.5\n"),
            "t.surf:1:12: error: unknown parameter 'shine' for material 'm'; expected one of: "
            "colour, ka, kd, specular, glossiness, transmittance\n");
}
TEST(Diagnostics, RepeatedParameter) {
  EXPECT_EQ(errorsOf("material m ka 0.1 kd 0.5 ka 0.2\n"),
            "t.surf:1:26: error: parameter 'ka' is given twice (first at column 12)\n");
}
TEST(Diagnostics, ParameterUnusedForThisKindOfLight) {
  EXPECT_EQ(errorsOf("light l point position 0 0 1 intensity rgb 1 1 1 points 3\n"),
            "t.surf:1:50: error: parameter 'points' is unused for a point light\n");
}
TEST(Diagnostics, SeedIsUnusedWithALattice) {
  EXPECT_EQ(
      errorsOf("object p rectangle 1 1\n"
               "light l distributed p intensity rgb 1 1 1 points 4 sampling lattice seed 3\n"),
      "t.surf:2:69: error: parameter 'seed' is unused with 'sampling lattice' (a lattice "
      "has no randomness)\n");
}
TEST(Diagnostics, MissingRequiredParameters) {
  EXPECT_EQ(errorsOf("light l point intensity rgb 1 1 1\n"),
            "t.surf:1:1: error: light 'l' needs 'position' (a point light)\n");
  EXPECT_EQ(errorsOf("camera eye 0 0 1 look 0 0 0\n"),
            "t.surf:1:1: error: camera needs 'up'\nt.surf:1:1: error: camera needs 'fov'\n");
}
TEST(Diagnostics, BadValueThenTheNextParameterIsStillRead) {
  EXPECT_EQ(errorsOf("material m ka kd 0.5 specular -1\n"),
            "t.surf:1:15: error: expected a number for 'ka', found 'kd'\n"
            "t.surf:1:31: error: 'specular' must be >= 0, found -1\n");
}
TEST(Diagnostics, OnOrOff) {
  EXPECT_EQ(errorsOf(BOX + "instance i b casts yes\n"),
            "t.surf:2:20: error: expected on or off for 'casts', found 'yes'\n");
}

// Names.
TEST(Diagnostics, MissingName) {
  EXPECT_EQ(errorsOf("object\n"),
            "t.surf:1:8: error: expected a name for the object, found the end of the line\n");
}
TEST(Diagnostics, InvalidName) {
  EXPECT_EQ(errorsOf("object 3d box 1 1 1\n"),
            "t.surf:1:8: error: expected a name for the object, found '3d' (a name is a letter "
            "or '_', then letters, digits, '_', '-' or '.')\n");
}
TEST(Diagnostics, DuplicateObject) {
  EXPECT_EQ(errorsOf(BOX + "object b box 2 2 2\n"),
            "t.surf:2:8: error: duplicate object name 'b' (first defined at t.surf:1:1)\n");
}
TEST(Diagnostics, DuplicateOfAFailedDefinitionIsStillADuplicate) {
  EXPECT_EQ(errorsOf("object b box 1 1 -1\nobject b box 2 2 2\n"),
            "t.surf:1:18: error: the z size of 'box' must be > 0, found -1\n"
            "t.surf:2:8: error: duplicate object name 'b' (first defined at t.surf:1:1)\n");
}
TEST(Diagnostics, DuplicateMaterialInstanceLight) {
  EXPECT_EQ(errorsOf("material m\nmaterial m\n"),
            "t.surf:2:10: error: duplicate material name 'm' (first defined at t.surf:1:1)\n");
  EXPECT_EQ(errorsOf(BOX + "instance i b\ninstance i b\n"),
            "t.surf:3:10: error: duplicate instance name 'i' (first defined at t.surf:2:1)\n");
  EXPECT_EQ(errorsOf("light l point position 0 0 1 intensity rgb 1 1 1\n"
                     "light l point position 0 0 2 intensity rgb 1 1 1\n"),
            "t.surf:2:7: error: duplicate light name 'l' (first defined at t.surf:1:1)\n");
}
TEST(Diagnostics, UndefinedObjectAndMaterial) {
  EXPECT_EQ(errorsOf("instance i crate material red\n"),
            "t.surf:1:12: error: undefined object 'crate' (an object must be defined before it "
            "is used)\n"
            "t.surf:1:27: error: undefined material 'red' (a material must be defined before it "
            "is used)\n");
}
TEST(Diagnostics, UseOfAFailedObjectIsNotASecondError) {
  EXPECT_EQ(errorsOf("object b box 0 1 1\ninstance i b\n"),
            "t.surf:1:14: error: the x size of 'box' must be > 0, found 0\n");
}

// Ranges.
TEST(Diagnostics, PointsOutOfRange) {
  EXPECT_EQ(
      errorsOf("object p rectangle 1 1\nlight l distributed p intensity rgb 1 1 1 points 70000\n"),
      "t.surf:2:50: error: 'points' must be from 1 to 65535, found 70000\n");
  // The renderer's own limit (a level counts point sources in 16 bits): check refuses what render would.
  EXPECT_EQ(
      errorsOf("object p rectangle 1 1\nlight l distributed p intensity rgb 1 1 1 points 65536\n"),
      "t.surf:2:50: error: 'points' must be from 1 to 65535, found 65536\n");
}
TEST(Diagnostics, ImageAndBoxSides) {
  EXPECT_EQ(errorsOf("image 0 10\n"),
            "t.surf:1:7: error: the image width must be from 1 to 16384, found 0\n");
  EXPECT_EQ(errorsOf("image 10 20000\n"),
            "t.surf:1:10: error: the image height must be from 1 to 16384, found 20000\n");
  EXPECT_EQ(errorsOf("box 0\n"),
            "t.surf:1:5: error: the buffer box side must be from 1 to 1024, found 0\n");
  // The renderer's limit on a box, refused by the reader too.
  EXPECT_EQ(errorsOf("box 2000\n"),
            "t.surf:1:5: error: the buffer box side must be from 1 to 1024, found 2000\n");
}
TEST(Diagnostics, NgonNeedsThreeSides) {
  EXPECT_EQ(errorsOf("object n ngon 2 1\n"),
            "t.surf:1:15: error: the number of sides of 'ngon' must be from 3 to 65536, found 2\n");
}
TEST(Diagnostics, SphereFaceLimit) {
  EXPECT_EQ(
      errorsOf("object s sphere 300 300 1\n"),
      "t.surf:1:21: error: 'sphere' has too many faces: rings x segments must be at most 65536\n");
}
// A 16,384-face caster is read; a 65,536-face one is refused at its shape, with the reason.
TEST(Diagnostics, ObjectFaceLimit) {
  const test::Loaded ok = test::loadText("object s sphere 128 128 1\n");
  EXPECT_TRUE(ok.ok) << ok.errors();
  EXPECT_EQ(
      errorsOf("object s sphere 256 256 1\n"),
      "t.surf:1:10: error: object 's' has 65536 faces, more than the 16384 an object may have: its "
      "shadow volume's cost grows with the square of its faces\n");
  EXPECT_EQ(
      errorsOf("object p prism 20000 1 1\n"),
      "t.surf:1:10: error: object 'p' has 20002 faces, more than the 16384 an object may have: its "
      "shadow volume's cost grows with the square of its faces\n");
}
TEST(Diagnostics, PositiveSizes) {
  EXPECT_EQ(errorsOf("object c cylinder 8 1 -2\n"),
            "t.surf:1:23: error: the height of 'cylinder' must be > 0, found -2\n");
}
TEST(Diagnostics, ColourRanges) {
  EXPECT_EQ(errorsOf("material m colour hsv 0 1.5 1\n"),
            "t.surf:1:25: error: the saturation of 'colour' must be from 0 to 1, found 1.5\n");
  EXPECT_EQ(errorsOf("material m colour rgb 1 -0.5 1\n"),
            "t.surf:1:25: error: the green of 'colour' must be >= 0, found -0.5\n");
  EXPECT_EQ(errorsOf("ambient cmyk 1 1 1 1\n"),
            "t.surf:1:9: error: expected hsv or rgb for 'ambient', found 'cmyk'\n");
}
TEST(Diagnostics, TransmittanceAtMostOne) {
  EXPECT_EQ(errorsOf("material glass transmittance 1.5\n"),
            "t.surf:1:30: error: 'transmittance' must be from 0 to 1, found 1.5\n");
}
TEST(Diagnostics, ZeroScale) {
  EXPECT_EQ(errorsOf(BOX + "instance i b scale 1 0 1\n"),
            "t.surf:2:22: error: a scale factor must not be zero\n");
}
TEST(Diagnostics, RotateAxis) {
  EXPECT_EQ(errorsOf(BOX + "instance i b rotate w 10\n"),
            "t.surf:2:21: error: expected x, y or z for the axis of 'rotate', found 'w'\n");
}
TEST(Diagnostics, ZeroDirection) {
  EXPECT_EQ(errorsOf("light s infinite direction 0 0 0 intensity rgb 1 1 1\n"),
            "t.surf:1:32: error: 'direction' must have a finite, nonzero length\n");
}
TEST(Diagnostics, CameraGeometry) {
  EXPECT_EQ(errorsOf("camera eye 1 1 1 look 1 1 1 up 0 0 1 fov 40\n"),
            "t.surf:1:18: error: the camera's 'look' point must differ from its 'eye'\n");
  EXPECT_EQ(errorsOf("camera eye 0 0 5 look 0 0 0 up 0 0 1 fov 40\n"),
            "t.surf:1:29: error: the camera's 'up' must not be zero or parallel to the view "
            "direction (look - eye)\n");
  EXPECT_EQ(errorsOf("camera eye 0 -5 0 look 0 0 0 up 0 0 1 fov 180\n"),
            "t.surf:1:43: error: 'fov' (the vertical full angle in degrees) must be between 0 "
            "and 180, found 180\n");
}
TEST(Diagnostics, SettingsAtMostOnce) {
  EXPECT_EQ(errorsOf("image 10 10\nimage 20 20\n"),
            "t.surf:2:1: error: 'image' is given twice (first defined at t.surf:1:1)\n");
  EXPECT_EQ(errorsOf("ambient rgb 0 0 0\nambient rgb 0 0 0\n"),
            "t.surf:2:1: error: 'ambient' is given twice (first defined at t.surf:1:1)\n");
}

// Options.
TEST(Diagnostics, UnknownOption) {
  EXPECT_EQ(errorsOf("option softness 3\n"),
            "t.surf:1:8: error: unknown option 'softness'; known options: shadows, c, fusion, "
            "volumes, open-casters, light-shading, transparent-shadows, terminator, zoom, zoom-x, "
            "zoom-y\n");
}
TEST(Diagnostics, InvalidOptionValue) {
  EXPECT_EQ(errorsOf("option c 0\n"),
            "t.surf:1:10: error: invalid value '0' for option 'c': expected a number > 0\n");
  EXPECT_EQ(errorsOf("option fusion min\n"),
            "t.surf:1:15: error: invalid value 'min' for option 'fusion': expected max or union\n");
}
TEST(Diagnostics, RepeatedOption) {
  EXPECT_EQ(errorsOf("option shadows on\noption shadows off\n"),
            "t.surf:2:8: error: option 'shadows' is given twice (first defined at t.surf:1:1)\n");
}
TEST(Diagnostics, OptionWithoutValueOrWithTwo) {
  EXPECT_EQ(
      errorsOf("option shadows\n"),
      "t.surf:1:16: error: expected a word for option 'shadows', found the end of the line\n");
  EXPECT_EQ(errorsOf("option shadows on off\n"),
            "t.surf:1:19: error: unexpected 'off' after the value of option 'shadows'\n");
}

// Lexical problems.
TEST(Diagnostics, UnterminatedString) {
  EXPECT_EQ(errorsOf("include \"parts.surf\n"),
            "t.surf:1:9: error: unterminated string: expected a closing '\"' on the same line\n");
}
TEST(Diagnostics, StringMustStandAlone) {
  EXPECT_EQ(errorsOf("include \"a.surf\"x\n"),
            "t.surf:1:17: error: expected a space after the closing '\"' of a string\n");
}
TEST(Diagnostics, UnknownEscape) {
  EXPECT_EQ(errorsOf("include \"a\\n.surf\"\n"),
            "t.surf:1:11: error: unknown escape in string: only \\\" and \\\\ are allowed\n");
}
TEST(Diagnostics, BinaryGarbageGivesOneError) {
  std::string garbage = "object b box 1 1 1\n";
  for (int i = 0; i < 5000; ++i) garbage += char(i % 256);
  EXPECT_EQ(errorsOf(garbage),
            "t.surf:2:1: error: file is not text: byte 0x00 is a control character (binary "
            "data?); nothing in this file was read\n");
}
TEST(Diagnostics, InvalidUtf8) {
  EXPECT_EQ(errorsOf("# caf\xC3\xA9 is fine\nobject b box 1 1 1 # \xC3\x28\n"),
            "t.surf:2:22: error: file is not text: byte 0xC3 is not valid UTF-8 (binary data?); "
            "nothing in this file was read\n");
}
TEST(Diagnostics, EmptyFile) {
  EXPECT_EQ(errorsOf(""), "t.surf:1:1: error: file is empty: expected at least one statement\n");
  EXPECT_EQ(errorsOf("# only a comment\n\n"),
            "t.surf:1:1: error: file is empty: expected at least one statement\n");
}
TEST(Diagnostics, FileOverTheLimit) {
  std::string big(MAX_FILE_BYTES + 1, ' ');
  EXPECT_EQ(errorsOf(big),
            "t.surf:1:1: error: file is larger than the limit of 16777216 bytes; "
            "nothing in it was read\n");
}

// Mesh blocks.
TEST(Diagnostics, MeshWithoutEnd) {
  EXPECT_EQ(errorsOf("object m mesh\n  vertex 0 0 0\ninstance i m\n"),
            "t.surf:1:1: error: object 'm': the surface has no faces\n"
            "t.surf:3:1: error: expected 'end' to close the mesh block opened at line 1\n");
}
TEST(Diagnostics, EndWithoutMesh) {
  EXPECT_EQ(errorsOf(BOX + "end\n"), "t.surf:2:1: error: 'end' without a mesh block to close\n");
}
TEST(Diagnostics, VertexOutsideAMesh) {
  EXPECT_EQ(errorsOf("vertex 0 0 0\n"),
            "t.surf:1:1: error: 'vertex' is only allowed inside a mesh block (object NAME mesh ... "
            "end)\n");
}
TEST(Diagnostics, FaceNamesAnUndefinedVertex) {
  EXPECT_EQ(errorsOf("object m mesh\n  vertex 0 0 0\n  vertex 1 0 0\n  face 0 1 2\nend\n"),
            "t.surf:4:12: error: vertex 2 is not defined (vertices are numbered from 0; 2 are "
            "written before this face)\n");
}
TEST(Diagnostics, FaceNeedsThreeVertices) {
  EXPECT_EQ(errorsOf("object m mesh\n  vertex 0 0 0\n  vertex 1 0 0\n  face 0 1\nend\n"),
            "t.surf:4:3: error: a face needs at least 3 vertices, found 2\n");
}
TEST(Diagnostics, SomeVerticesWithNormals) {
  EXPECT_EQ(errorsOf("object m mesh\n  vertex 0 0 0 normal 0 0 1\n  vertex 1 0 0\n"
                     "  vertex 0 1 0 normal 0 0 1\n  face 0 1 2\nend\n"),
            "t.surf:3:3: error: vertex 1 has no normal, but vertex 0 has one: give every vertex a "
            "normal or none\n");
}
TEST(Diagnostics, NonPlanarFaceIsRefusedAtItsLine) {
  EXPECT_EQ(errorsOf("object q mesh\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 1 1 0\n"
                     "  vertex 0 1 1\n  face 0 1 2 3\nend\n"),
            "t.surf:6:3: error: object 'q': face 0 is not planar: vertex 0 is 0.204124 from the "
            "face's plane (tolerance 1.73205e-06)\n");
}
TEST(Diagnostics, InconsistentOrientationIsRefusedAtTheFace) {
  // A tetrahedron with its last face wound the wrong way.
  EXPECT_EQ(
      errorsOf("object t mesh\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n  vertex 0 0 1\n"
               "  face 0 2 1\n  face 0 1 3\n  face 0 3 2\n  face 1 3 2\nend\n"),
      "t.surf:9:3: error: object 't': edge 1-2 is walked from 2 to 1 by both faces 0 and 3: the "
      "faces are not consistently oriented\n"
      "t.surf:9:3: error: object 't': edge 1-3 is walked from 1 to 3 by both faces 1 and 3: the "
      "faces are not consistently oriented\n"
      "t.surf:9:3: error: object 't': edge 2-3 is walked from 3 to 2 by both faces 2 and 3: the "
      "faces are not consistently oriented\n");
}
TEST(Diagnostics, DegeneratePolygonIsRefused) {
  EXPECT_EQ(
      errorsOf("object line polygon 0 0 0 1 0 0 2 0 0\n"),
      "t.surf:1:1: error: object 'line': face 0 has no area (0, at most the tolerance 4e-14)\n");
}
TEST(Diagnostics, TransformOverflowIsNotFinite) {
  EXPECT_EQ(errorsOf(BOX + "instance i b scale 1e300 scale 1e300\n"),
            "t.surf:2:1: error: instance 'i': vertex 0 (-inf, -inf, -inf) has a coordinate that is "
            "not finite (8 vertices are not finite)\n");
}
TEST(Diagnostics, OpenAndNonConvexObjectsLoad) {
  const test::Loaded l =
      test::loadText("object ell polygon 0 0 0 2 0 0 2 1 0 1 1 0 1 2 0 0 2 0\ninstance i ell\n");
  EXPECT_TRUE(l.ok) << l.errors();
  EXPECT_FALSE(l.table.instances[0].validation.convex);
}
TEST(Diagnostics, LightShapeWithoutArea) {
  // Scaled by 1e-200 the panel's edges and area underflow to zero: it cannot emit light.
  EXPECT_EQ(errorsOf("object p rectangle 1 1\n"
                     "light l distributed p scale 1e-200 intensity rgb 1 1 1 points 4\n"),
            "t.surf:2:1: error: light 'l': face 0 has an edge of zero length, 0-1\n");
}

// The per-file error cap.
TEST(Diagnostics, TooManyErrors) {
  std::string text;
  for (int i = 0; i < 150; ++i) text += "objekt\n";
  const test::Loaded l = test::loadText(text);
  EXPECT_EQ(l.diagnostics.errorCount(), MAX_ERRORS_PER_FILE + 1);
  EXPECT_EQ(l.diagnostics.all().back().str(),
            "t.surf:101:1: error: too many errors in this file (100); the rest of it is not read");
}
TEST(Diagnostics, AllErrorsOfAFileInLineOrder) {
  EXPECT_EQ(errorsOf("object a box 1 1 -1\ninclude \"x\nmaterial m ka -1\n"),
            "t.surf:1:18: error: the z size of 'box' must be > 0, found -1\n"
            "t.surf:2:9: error: unterminated string: expected a closing '\"' on the same line\n"
            "t.surf:3:15: error: 'ka' must be >= 0, found -1\n");
}

TEST(Diagnostics, DiagnosticFormat) {
  Diagnostics d;
  d.error({"a.surf", 3, 7}, "bad");
  d.warning({"a.surf", 4, 0}, "odd");
  d.note({"a.surf", 0, 0}, "see");
  EXPECT_EQ(d.str(), "a.surf:3:7: error: bad\na.surf:4:1: warning: odd\na.surf: note: see\n");
  EXPECT_EQ(d.errorCount(), 1);
  d.clear();
  EXPECT_FALSE(d.hasErrors());
}

}  // namespace
}  // namespace surfsup
