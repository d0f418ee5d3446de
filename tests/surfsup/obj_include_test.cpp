// Includes (relative paths, cycles, missing files, depth) and OBJ import.
#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/stat.h>

#include "surf_test_util.h"
#include "surfsup/obj_import.h"

namespace surfsup {
namespace {

using test::loadFiles;
using test::MemoryFiles;

TEST(Include, RelativeToTheIncludingFile) {
  MemoryFiles files;
  files.add("scene/main.surf", "include \"parts/crate.surf\"\ninstance c crate material wood\n")
      .add("scene/parts/crate.surf", "include \"../materials.surf\"\nobject crate box 1 1 1\n")
      .add("scene/materials.surf", "material wood colour rgb 0.6 0.4 0.2\n");
  const test::Loaded l = loadFiles(files, "scene/main.surf");
  ASSERT_TRUE(l.ok) << l.errors();
  EXPECT_EQ(l.table.files, (std::vector<std::string>{"scene/main.surf", "scene/parts/crate.surf",
                                                     "scene/materials.surf"}));
  EXPECT_EQ(l.table.instances[0].material.name, "wood");
  EXPECT_EQ(l.table.findObject("crate")->where.str(), "scene/parts/crate.surf:2:1");
}

TEST(Include, ErrorsNameTheIncludedFile) {
  MemoryFiles files;
  files.add("main.surf", "include \"part.surf\"\nobject b box 1 1 0\n")
      .add("part.surf", "object a box 1 1 1\nobject a box 1 1 1\n");
  const test::Loaded l = loadFiles(files, "main.surf");
  EXPECT_FALSE(l.ok);
  EXPECT_EQ(l.errors(),
            "part.surf:2:8: error: duplicate object name 'a' (first defined at part.surf:1:1)\n"
            "main.surf:2:18: error: the z size of 'box' must be > 0, found 0\n");
}

TEST(Include, MissingFile) {
  MemoryFiles files;
  files.add("main.surf", "include \"gone.surf\"\n");
  EXPECT_EQ(loadFiles(files, "main.surf").errors(),
            "main.surf:1:9: error: cannot read included file 'gone.surf': no such file\n");
}

TEST(Include, MissingMainFile) {
  EXPECT_EQ(loadFiles(MemoryFiles{}, "main.surf").errors(),
            "main.surf: error: cannot read file: no such file\n");
}

TEST(Include, CycleNamesTheChain) {
  MemoryFiles files;
  files.add("a.surf", "include \"sub/b.surf\"\n")
      .add("sub/b.surf", "include \"c.surf\"\n")
      .add("sub/c.surf", "object x box 1 1 1\ninclude \"../a.surf\"\n");
  const test::Loaded l = loadFiles(files, "a.surf");
  EXPECT_FALSE(l.ok);
  EXPECT_EQ(l.errors(),
            "sub/c.surf:2:9: error: include cycle: a.surf -> sub/b.surf -> sub/c.surf -> a.surf\n");
}

TEST(Include, FileIncludingItself) {
  MemoryFiles files;
  files.add("a.surf", "include \"./a.surf\"\n");
  EXPECT_EQ(loadFiles(files, "a.surf").errors(),
            "a.surf:1:9: error: include cycle: a.surf -> a.surf\n");
}

TEST(Include, SameFileTwiceIsNotACycle) {
  MemoryFiles files;
  files.add("a.surf", "include \"m.surf\"\ninclude \"m.surf\"\n")
      .add("m.surf", "option shadows off\n");
  EXPECT_EQ(loadFiles(files, "a.surf").errors(),
            "m.surf:1:8: error: option 'shadows' is given twice (first defined at m.surf:1:1)\n");
}

TEST(Include, DepthLimit) {
  MemoryFiles files;
  for (int i = 0; i < 40; ++i) {
    files.add("f" + std::to_string(i) + ".surf",
              "include \"f" + std::to_string(i + 1) + ".surf\"\n");
  }
  const test::Loaded l = loadFiles(files, "f0.surf");
  EXPECT_EQ(l.errors(), "f31.surf:1:9: error: includes are nested deeper than 32 files\n");
}

// 14 files that each include the next one twice would read 2^14 - 1 files: every read counts
// against MAX_FILES_READ, and every include past it is refused at its place.
TEST(Include, TotalFilesReadIsBounded) {
  MemoryFiles files;
  for (int i = 0; i < 14; ++i) {
    const std::string next = "\"f" + std::to_string(i + 1) + ".surf\"";
    files.add("f" + std::to_string(i) + ".surf", "include " + next + "\ninclude " + next + "\n");
  }
  files.add("f14.surf", "# the last\nobject x box 1 1 1\n");
  int reads = 0;
  const FileReader counting = [&](const std::string& path, std::string& error) {
    ++reads;
    return files.reader()(path, error);
  };
  test::Loaded l;
  l.ok = load("f0.surf", counting, l.table, l.diagnostics);
  EXPECT_FALSE(l.ok);
  EXPECT_EQ(reads, MAX_FILES_READ);
  const auto& all = l.diagnostics.all();
  EXPECT_TRUE(std::any_of(all.begin(), all.end(), [](const Diagnostic& x) {
    return x.message ==
           "more than 1024 files read for one scene (a file included twice counts twice)";
  })) << l.errors().substr(0, 2000);
}

TEST(Include, EmptyNameAndExtraTokens) {
  MemoryFiles files;
  files.add("a.surf", "include \"\"\ninclude \"b.surf\" now\ninclude b.surf\n");
  EXPECT_EQ(
      loadFiles(files, "a.surf").errors(),
      "a.surf:1:9: error: the included file's name is empty\n"
      "a.surf:2:18: error: unexpected 'now' after the included file\n"
      "a.surf:3:9: error: expected a double-quoted string for the included file, found 'b.surf'\n");
}

TEST(Include, ErrorCapIsPerFile) {
  std::string bad;
  for (int i = 0; i < 120; ++i) bad += "objekt\n";
  MemoryFiles files;
  files.add("a.surf", "include \"b.surf\"\nobjekt\n").add("b.surf", bad);
  const test::Loaded l = loadFiles(files, "a.surf");
  EXPECT_EQ(l.diagnostics.errorCount(), MAX_ERRORS_PER_FILE + 2);
  EXPECT_EQ(l.diagnostics.all().back().where.str(), "a.surf:2:1");
}

std::string readData(const std::string& name) {
  std::ifstream in(std::string(TEMPUS_SOURCE_DIR) + "/tests/surfsup/data/" + name,
                   std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ObjImport, CubeWithFaceNormals) {
  std::string error;
  const std::optional<Polyhedron> p = importObj(readData("cube.obj"), error);
  ASSERT_TRUE(p) << error;
  EXPECT_EQ(p->vertices.size(), 8u);  // the unused ninth vertex is dropped
  EXPECT_EQ(p->faces.size(), 6u);
  EXPECT_EQ(p->faces[0].vertices, (std::vector<int>{0, 3, 2, 1}));  // as written, not triangulated
  EXPECT_TRUE(p->hasVertexNormals());
  EXPECT_EQ(p->normals.size(), 6u);
  EXPECT_EQ(p->normals[std::size_t(p->faces[0].normals[0])], Vec3(0, 0, -1));
  EXPECT_DOUBLE_EQ(p->volume(), 1.0);
  EXPECT_TRUE(validate(*p, "cube").paperCaster());
}

TEST(ObjImport, NormalsDroppedWhenSomeFaceHasNone) {
  std::string error;
  const auto p = importObj(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\n"
      "f 1//1 3//1 2//1\nf 1 2 4\nf 1 4 3\nf 2 3 4\n",
      error);
  ASSERT_TRUE(p) << error;
  EXPECT_FALSE(p->hasVertexNormals());
  EXPECT_TRUE(p->normals.empty());
  EXPECT_TRUE(validate(*p, "tet").paperCaster());
}

TEST(ObjImport, NegativeIndicesAndSeveralShapes) {
  std::string error;
  const auto p = importObj(
      "o a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\no b\nv 0 0 1\nv 1 0 1\nv 0 1 1\nf 4 5 6\n",
      error);
  ASSERT_TRUE(p) << error;
  EXPECT_EQ(p->faces.size(), 2u);
  EXPECT_EQ(p->faces[0].vertices, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(p->faces[1].vertices, (std::vector<int>{3, 4, 5}));
  EXPECT_DOUBLE_EQ(p->vertices[1].x, 1.0);
}

TEST(ObjImport, DoublePrecisionCoordinates) {
  std::string error;
  const auto p = importObj("v 0.1234567890123 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", error);
  ASSERT_TRUE(p) << error;
  EXPECT_EQ(p->vertices[0].x, 0.1234567890123);
}

TEST(ObjImport, Errors) {
  std::string error;
  EXPECT_FALSE(importObj("v 0 0 0\n", error));
  EXPECT_EQ(error, "the file has no faces");
  EXPECT_FALSE(importObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n", error));
  EXPECT_EQ(error, "face 0 refers to vertex 7, but the file has 3 vertices");
  EXPECT_FALSE(importObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nf 1//1 2//1 3//1\n", error));
  EXPECT_EQ(error, "normal 1 has no direction (zero or not finite)");
}

// tinyobjloader reads "nan" as 0 and wraps an index past an int: both are refused at their place.
TEST(ObjImport, NumbersAreChecked) {
  std::string error;
  EXPECT_FALSE(importObj("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", error));
  EXPECT_EQ(error, "line 2, column 3: 'nan' is not a finite number");
  EXPECT_FALSE(importObj("v 0 0 0\nv 1 0 0\nv 0 1e999 0\nf 1 2 3\n", error));
  EXPECT_EQ(error, "line 3, column 5: '1e999' is not a finite number");
  EXPECT_FALSE(importObj("v 0 0 0\nv 1 0 0\nvn 0 0 inf\nv 0 1 0\nf 1 2 3\n", error));
  EXPECT_EQ(error, "line 3, column 8: 'inf' is not a finite number");
  EXPECT_FALSE(importObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4294967297\n", error));
  EXPECT_EQ(error,
            "line 4, column 7: index '4294967297' is out of range (at most 2147483647 vertices)");
  EXPECT_FALSE(importObj(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//99999999999999999999\n", error));
  EXPECT_EQ(error,
            "line 5, column 13: index '99999999999999999999' is out of range (at most 2147483647 "
            "normals)");
  EXPECT_FALSE(importObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", error));
  EXPECT_EQ(error, "line 4, column 7: index 'x' is not a whole number");
  // Comments, texture coordinates and negative indices are as before.
  EXPECT_TRUE(
      importObj("# c\nv 0 0 0 # a\nv 1 0 0\nv 0 1 0\nvt 0.5 0.5\nf -3/1 -2/1 -1/1\n", error))
      << error;
}

TEST(ObjImport, ThroughTheReaderRelativeToTheSceneFile) {
  MemoryFiles files;
  files
      .add("scene/main.surf",
           "object cube obj \"models/cube.obj\"\ninstance c cube translate 0 0 1\n")
      .add("scene/models/cube.obj", readData("cube.obj"));
  const test::Loaded l = loadFiles(files, "scene/main.surf");
  ASSERT_TRUE(l.ok) << l.errors();
  EXPECT_EQ(l.table.findObject("cube")->source, "obj \"models/cube.obj\"");
  EXPECT_EQ(l.table.files.back(), "scene/models/cube.obj");
  EXPECT_TRUE(l.table.instances[0].validation.paperCaster());
  EXPECT_EQ(l.table.instances[0].world.bounds().lo, Vec3(0, 0, 1));
}

TEST(ObjImport, ReaderErrorsPointAtTheFileName) {
  MemoryFiles files;
  files
      .add("main.surf",
           "object a obj \"none.obj\"\nobject b obj \"bad.obj\"\nobject c obj \"flat.obj\"\n")
      .add("bad.obj", "v 0 0 0\n")
      .add("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  EXPECT_EQ(
      loadFiles(files, "main.surf").errors(),
      "main.surf:1:14: error: cannot read OBJ file 'none.obj': no such file\n"
      "main.surf:2:14: error: cannot import OBJ file 'bad.obj': the file has no faces\n"
      "main.surf:3:1: error: object 'c': face 0 has no area (0, at most the tolerance 4e-14)\n");
}

TEST(ObjImport, NanThroughTheReaderNamesTheScene) {
  MemoryFiles files;
  files.add("main.surf", "object a obj \"nan.obj\"\n")
      .add("nan.obj", "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(loadFiles(files, "main.surf").errors(),
            "main.surf:1:14: error: cannot import OBJ file 'nan.obj': line 2, column 7: 'nan' is "
            "not a finite number\n");
}

// Where a file is expected, the disk reader takes a regular file only: a FIFO nobody writes is
// refused without waiting for a writer, and so are a directory and a device, each at the include.
TEST(Include, NotARegularFileIsRefusedAtTheInclude) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "include-not-a-file";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "folder");
  if (::mkfifo((dir / "pipe.surf").c_str(), 0666) != 0)
    GTEST_SKIP() << "cannot make a FIFO here: " << std::strerror(errno);
  std::ofstream(dir / "main.surf")
      << "include \"pipe.surf\"\ninclude \"folder\"\nobject b box 1 1 1\n";
  SymbolTable table;
  Diagnostics d;
  EXPECT_FALSE(load((dir / "main.surf").string(), table, d));
  const std::string main = (dir / "main.surf").string();
  EXPECT_EQ(d.str(), main + ":1:9: error: cannot read included file '" +
                         (dir / "pipe.surf").string() + "': it is a FIFO, not a file\n" + main +
                         ":2:9: error: cannot read included file '" + (dir / "folder").string() +
                         "': it is a directory\n");
  // The main scene itself, as a FIFO, is refused the same way.
  SymbolTable t2;
  Diagnostics d2;
  EXPECT_FALSE(load((dir / "pipe.surf").string(), t2, d2));
  EXPECT_EQ(d2.str(),
            (dir / "pipe.surf").string() + ": error: cannot read file: it is a FIFO, not a file\n");
}

TEST(ObjImport, FromDisk) {
  SymbolTable table;
  Diagnostics d;
  const std::string path = std::string(TEMPUS_SOURCE_DIR) + "/tests/surfsup/data/obj-scene.surf";
  EXPECT_TRUE(load(path, table, d)) << d.str();
  ASSERT_NE(table.findObject("cube"), nullptr);
  EXPECT_EQ(table.findObject("cube")->local.faces.size(), 6u);
}

}  // namespace
}  // namespace surfsup
