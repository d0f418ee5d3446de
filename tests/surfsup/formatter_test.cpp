// The formatter: its canonical layout, idempotence, refusal of files with syntax errors, and the
// round trip read -> format -> read, on small texts and on every scene in scenes/.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>

#include "surf_test_util.h"
#include "surfsup/formatter.h"
#include "surfsup/print.h"

namespace surfsup {
namespace {

std::string format(const std::string& text) {
  Diagnostics d;
  const std::optional<std::string> out = formatText("t.surf", text, d);
  EXPECT_TRUE(out) << d.str();
  return out.value_or("");
}

TEST(Formatter, CanonicalLayout) {
  const std::string messy =
      "\n\n   # a scene\n"
      "object   crate\tbox 2   2 1    # the crate   \n"
      "object m mesh\n"
      "vertex 0 0 0\n"
      "        vertex 1.50 0 0\n"
      "# inside the block\n"
      "\n\n\n"
      "vertex 0 1e0 0\n"
      "face 0 1 2\n"
      "   end\n"
      "include   \"parts/a \\\"b\\\".surf\"\n"
      "option c +2.0\n\n\n";
  EXPECT_EQ(format(messy),
            "# a scene\n"
            "object crate box 2 2 1 # the crate\n"
            "object m mesh\n"
            "  vertex 0 0 0\n"
            "  vertex 1.50 0 0\n"
            "  # inside the block\n"
            "\n"
            "  vertex 0 1e0 0\n"
            "  face 0 1 2\n"
            "end\n"
            "include \"parts/a \\\"b\\\".surf\"\n"
            "option c +2.0\n");
}

TEST(Formatter, Idempotent) {
  const std::string once = format("object a box 1 1 1   #x\n\n\ninstance  i a\n");
  EXPECT_EQ(format(once), once);
}

TEST(Formatter, CrLfBecomesLf) {
  EXPECT_EQ(format("object a box 1 1 1\r\ninstance i a\r\n"), "object a box 1 1 1\ninstance i a\n");
}

TEST(Formatter, RefusesSyntaxErrors) {
  const std::vector<std::string> texts = {"object a box 1 1 \"1\n", "objekt a\n",
                                          "object m mesh\nvertex 0 0 0\n", "end\n",
                                          std::string("object a\0 box", 13)};
  for (const std::string& text : texts) {
    Diagnostics d;
    EXPECT_FALSE(formatText("t.surf", text, d)) << text;
    EXPECT_TRUE(d.hasErrors());
  }
  Diagnostics d;
  formatText("t.surf", "objekt a\n", d);
  EXPECT_EQ(d.str(), "t.surf:1:1: error: unknown statement 'objekt'\n");
}

TEST(Formatter, KeepsIncludesUnexpanded) {
  EXPECT_EQ(format("include \"x.surf\"\n"), "include \"x.surf\"\n");
}

// Formats every file of a loaded scene in memory, reads the result, and compares the tables.
void expectRoundTrip(const test::MemoryFiles& original, const std::string& main,
                     const std::function<std::optional<std::string>(const std::string&)>& text) {
  const test::Loaded before = test::loadFiles(original, main);
  ASSERT_TRUE(before.ok) << before.errors();
  test::MemoryFiles formatted;
  for (const std::string& file : before.table.files) {
    const std::string content = text(file).value();
    if (file.size() > 5 && file.substr(file.size() - 5) == ".surf") {
      Diagnostics d;
      const std::optional<std::string> f = formatText(file, content, d);
      ASSERT_TRUE(f) << file << "\n" << d.str();
      Diagnostics d2;
      EXPECT_EQ(formatText(file, *f, d2), f) << "not idempotent: " << file;
      formatted.add(file, *f);
    } else {
      formatted.add(file, content);
    }
  }
  const test::Loaded after = test::loadFiles(formatted, main);
  ASSERT_TRUE(after.ok) << after.errors();
  std::string why;
  EXPECT_TRUE(equivalent(before.table, after.table, &why)) << main << ": " << why;
  std::ostringstream a, b;
  printSymbolTable(before.table, a, PrintOptions{false});
  printSymbolTable(after.table, b, PrintOptions{false});
  EXPECT_EQ(a.str(), b.str());
}

TEST(Formatter, RoundTripKeepsTheSymbolTable) {
  test::MemoryFiles files;
  files
      .add("main.surf",
           "include   \"part.surf\"   # materials\n"
           "object  m   mesh\n vertex 0 0 0 normal 0 0 1\nvertex 1 0 0   normal 0 0 1\n"
           "  vertex 0 1 0 normal 0 0 1\n face 0 1 2\nend\n"
           "instance   i m   material   red translate 1 2 3   rotate z 45 scale 2\n"
           "light l point position 0 0 5 intensity hsv 30 0.5 1\n"
           "camera eye 0 -5 5 look 0 0 0 up 0 0 1 fov 30\n  option   fusion union\n")
      .add("part.surf", "material red colour rgb 1 0 0   ka 0.25\n");
  const auto text = [&files](const std::string& path) {
    std::string error;
    return files.reader()(path, error);
  };
  expectRoundTrip(files, "main.surf", text);
}

TEST(Formatter, EquivalenceNoticesADifference) {
  const test::Loaded a = test::loadText("object b box 1 1 1\ninstance i b translate 1 0 0\n");
  const test::Loaded b = test::loadText("object b box 1 1 1\ninstance i b translate 1.5 0 0\n");
  std::string why;
  EXPECT_FALSE(equivalent(a.table, b.table, &why));
  EXPECT_EQ(why, "instance 'i'.transform[0].v differs");
  EXPECT_TRUE(equivalent(a.table, a.table));
}

std::optional<std::string> readDisk(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::filesystem::path> sceneFiles() {
  std::vector<std::filesystem::path> out;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(TEMPUS_SOURCE_DIR) + "/scenes")) {
    if (e.is_regular_file() && e.path().extension() == ".surf") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Scenes, EverySceneLoadsWithoutError) {
  const auto scenes = sceneFiles();
  ASSERT_FALSE(scenes.empty());
  for (const auto& path : scenes) {
    SymbolTable table;
    Diagnostics d;
    EXPECT_TRUE(load(path.string(), table, d)) << d.str();
    EXPECT_FALSE(d.hasErrors()) << d.str();
  }
}

TEST(Scenes, EverySceneSurvivesTheFormatter) {
  for (const auto& path : sceneFiles()) {
    // The disk through a memory map: the same paths, formatted text in place of the files.
    test::MemoryFiles original;
    SymbolTable table;
    Diagnostics d;
    ASSERT_TRUE(load(path.string(), table, d)) << d.str();
    for (const std::string& f : table.files) original.add(f, readDisk(f).value());
    expectRoundTrip(original, path.string(), readDisk);
  }
}

TEST(Scenes, EverySceneIsAlreadyFormatted) {
  for (const auto& path : sceneFiles()) {
    const std::string text = readDisk(path.string()).value();
    Diagnostics d;
    EXPECT_EQ(formatText(path.string(), text, d), text) << path << " is not in canonical layout";
  }
}

}  // namespace
}  // namespace surfsup
