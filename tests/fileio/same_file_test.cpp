// Outputs that are inputs, found by device and inode whatever the name.
#include <fileio/same_file.h>

#include "fileio_fixture.h"

namespace fileio::test {
namespace {

using SameFileTest = FileioTest;

TEST_F(SameFileTest, OutputNamingAnInputIsFoundByInode) {
  put(path("s.surf"), "scene");
  put(path("part.surf"), "part");
  fs::create_hard_link(path("part.surf"), path("alias.gmr"));
  fs::create_symlink("s.surf", path("link.png"));
  const std::vector<NamedFile> inputs{{path("s.surf"), "the scene"},
                                      {path("part.surf"), "a file the scene reads"}};
  EXPECT_EQ(
      findSameFile({{path("s.surf"), "--trace"}}, inputs),
      "--trace '" + path("s.surf") + "' is the scene '" + path("s.surf") + "' (the same file)");
  EXPECT_EQ(findSameFile({{(m_dir / "." / "s.surf").string(), "-o"}}, inputs).has_value(), true);
  EXPECT_NE(
      findSameFile({{path("alias.gmr"), "--trace"}}, inputs)->find("is a file the scene reads"),
      std::string::npos);
  EXPECT_NE(findSameFile({{path("link.png"), "-o"}}, inputs)->find("is the scene"),
            std::string::npos);
  EXPECT_FALSE(findSameFile({{path("new.png"), "-o"}, {path("t.gmr"), "--trace"}}, inputs));
}

TEST_F(SameFileTest, TwoOutputsNamingOneFile) {
  put(path("old.png"), "x");
  fs::create_hard_link(path("old.png"), path("other.exr"));
  EXPECT_EQ(
      findSameFile(
          {{path("a.png"), "-o"}, {(m_dir / "sub" / ".." / "a.png").string(), "--records"}}, {}),
      "--records '" + (m_dir / "sub" / ".." / "a.png").string() + "' is -o '" + path("a.png") +
          "' (the same file)");
  EXPECT_TRUE(findSameFile({{path("old.png"), "-o"}, {path("other.exr"), "--records"}}, {}));
}

TEST_F(SameFileTest, DevicesNeverConflict) {
  std::string why;
  const std::string null = device("null", 1, 3, why);
  if (null.empty()) GTEST_SKIP() << why;
  EXPECT_FALSE(findSameFile({{null, "-o"}, {null, "--trace"}}, {{null, "the scene"}}));
}

}  // namespace
}  // namespace fileio::test
