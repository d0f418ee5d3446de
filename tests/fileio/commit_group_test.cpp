// Several outputs of one run: all or none, and what was there before comes back when a later
// output fails.
#include <fileio/commit_group.h>

#include "fileio_fixture.h"

namespace fileio::test {
namespace {

using CommitGroupTest = FileioTest;

using Outputs = std::vector<std::unique_ptr<OutputFile>>;

std::unique_ptr<OutputFile> make(const std::string& path, const std::string& content) {
  std::string error;
  auto out = OutputFile::create(path, error);
  EXPECT_TRUE(out) << error;
  if (out) out->write(content);
  return out;
}

// Commits the outputs as one group, then drops them (an output not committed is abandoned).
bool commitAll(Outputs& outputs, std::string& error) {
  CommitGroup group;
  for (const auto& o : outputs) group.add(*o);
  const bool ok = group.commit(error);
  outputs.clear();
  return ok;
}

TEST_F(CommitGroupTest, AllOutputsAppearTogether) {
  put(path("a.png"), "old a");
  Outputs outputs;
  outputs.push_back(make(path("a.png"), "image"));
  outputs.push_back(make(path("b.exr"), "records"));
  outputs.push_back(make(path("c.gmr"), "trace"));
  std::string error;
  ASSERT_TRUE(commitAll(outputs, error)) << error;
  EXPECT_EQ(get(path("a.png")), "image");
  EXPECT_EQ(get(path("b.exr")), "records");
  EXPECT_EQ(get(path("c.gmr")), "trace");
  EXPECT_TRUE(leftovers().empty());  // the backup of the old a.png is gone too
}

TEST_F(CommitGroupTest, LastOutputFailingToWriteLeavesNone) {
  put(path("a.png"), "old a");
  Outputs outputs;
  outputs.push_back(make(path("a.png"), "image"));
  outputs.push_back(make(path("b.gmr"), "trace"));
  outputs.push_back(make(path("c.exr"), "half the records"));
  outputs.back()->fail("the encoder stopped");
  std::string error;
  EXPECT_FALSE(commitAll(outputs, error));
  EXPECT_EQ(error, "cannot write '" + path("c.exr") + "': the encoder stopped");
  EXPECT_EQ(get(path("a.png")), "old a");
  EXPECT_FALSE(fs::exists(path("b.gmr")));
  EXPECT_FALSE(fs::exists(path("c.exr")));
  EXPECT_TRUE(leftovers().empty());
}

// The last rename fails (its name has become a folder): the outputs renamed before it are taken
// back, the old file restored from its backup and the new one removed.
TEST_F(CommitGroupTest, LastRenameFailingTakesBackTheOthers) {
  put(path("a.png"), "old a");
  Outputs outputs;
  outputs.push_back(make(path("a.png"), "image"));
  outputs.push_back(make(path("b.gmr"), "trace"));
  outputs.push_back(make(path("c.exr"), "records"));
  fs::create_directories(m_dir / "c.exr" / "inside");
  std::string error;
  EXPECT_FALSE(commitAll(outputs, error));
  EXPECT_NE(error.find("cannot write '" + path("c.exr") + "': Is a directory"), std::string::npos)
      << error;
  EXPECT_EQ(get(path("a.png")), "old a");
  EXPECT_FALSE(fs::exists(path("b.gmr")));
  EXPECT_TRUE(fs::is_directory(path("c.exr")));
  EXPECT_TRUE(leftovers().empty());
}

// A target written through cannot be taken back, so it goes last: when it fails, the renames
// before it are taken back.
TEST_F(CommitGroupTest, TargetWrittenThroughGoesLast) {
  std::string why;
  const std::string full = device("full", 1, 7, why);
  if (full.empty()) GTEST_SKIP() << why;
  put(path("a.png"), "old a");
  Outputs outputs;
  outputs.push_back(make(full, "trace"));
  outputs.push_back(make(path("a.png"), "image"));
  std::string error;
  EXPECT_FALSE(commitAll(outputs, error));
  EXPECT_EQ(error, "cannot write '" + full + "': No space left on device");
  EXPECT_EQ(get(path("a.png")), "old a");
  EXPECT_TRUE(leftovers().empty());
}

}  // namespace
}  // namespace fileio::test
