// DCHECK where it is checked, as in the Debug build type and the asan preset: a failure prints as
// CHECK's does, under its own name. This file turns it on whatever the build.
#undef NDEBUG
#define TEMPUS_DCHECK 1
#include <check/check.h>

#include <cstddef>
#include <string>

#include <gtest/gtest.h>

static_assert(TEMPUS_DCHECK_IS_ON, "this file checks DCHECK where it is on");

namespace {

std::string at() { return "^tests/check/dcheck_on_test\\.cpp:[0-9]+: "; }
std::string at(int line) {
  return "^tests/check/dcheck_on_test\\.cpp:" + std::to_string(line) + ": ";
}

TEST(DcheckOn, PassingChecksDoNothingAndEvaluateOnce) {
  int calls = 0;
  DCHECK(++calls == 1);
  DCHECK_LT(++calls, 3);
  EXPECT_EQ(calls, 2);
}

TEST(DcheckOnDeathTest, NamesTheFileAndLine) {
  const int line = __LINE__ + 1;
  const auto fail = [] { DCHECK(false); };
  EXPECT_DEATH(fail(), at(line) + "DCHECK failed: false\n$");
}

TEST(DcheckOnDeathTest, FailuresPrintAsCheckDoes) {
  const std::size_t cell = 4096, cells = 4096;
  EXPECT_DEATH(DCHECK(cell < cells), at() + "DCHECK failed: cell < cells\n$");
  EXPECT_DEATH(DCHECK_LT(cell, cells),
               at() + "DCHECK_LT failed: cell < cells \\(4096 vs\\. 4096\\)\n$");
  EXPECT_DEATH(DCHECK_EQ(cell, 0u), at() + "DCHECK_EQ failed: cell == 0u \\(4096 vs\\. 0\\)\n$");
  EXPECT_DEATH(DCHECK_NE(cell, cells),
               at() + "DCHECK_NE failed: cell != cells \\(4096 vs\\. 4096\\)\n$");
  EXPECT_DEATH(DCHECK_LE(cell, 1u), at() + "DCHECK_LE failed: cell <= 1u \\(4096 vs\\. 1\\)\n$");
  EXPECT_DEATH(DCHECK_GT(cell, cells),
               at() + "DCHECK_GT failed: cell > cells \\(4096 vs\\. 4096\\)\n$");
  EXPECT_DEATH(DCHECK_GE(-1, cells), at() + "DCHECK_GE failed: -1 >= cells \\(-1 vs\\. 4096\\)\n$");
}

}  // namespace
