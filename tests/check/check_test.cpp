// CHECK and its comparing forms: what a failure prints (the file from the top of the source tree,
// the line, the check, its expression and both values) and that it aborts; that each side is
// evaluated once; and that integers of either signedness compare by their values.
#include <check/check.h>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

// The start of a failure's line for a check on source line `line` of this file, or on any line.
std::string at() { return "^tests/check/check_test\\.cpp:[0-9]+: "; }
std::string at(int line) { return "^tests/check/check_test\\.cpp:" + std::to_string(line) + ": "; }

enum class Colour { Red = 2, Green = 7 };

TEST(Check, PassingChecksDoNothing) {
  const std::vector<int> v(3);
  CHECK(!v.empty());
  CHECK_EQ(v.size(), 3u);
  CHECK_NE(v.size(), 0u);
  CHECK_LT(2, v.size());
  CHECK_LE(3, v.size());
  CHECK_GT(v.size(), 2);
  CHECK_GE(v.size(), 3);
}

TEST(Check, EachSideIsEvaluatedOnce) {
  int left = 0, right = 0;
  CHECK_LT(++left, ++right + 1);
  EXPECT_EQ(left, 1);
  EXPECT_EQ(right, 1);
}

TEST(CheckDeathTest, IntegersCompareByValueWhateverTheirSignedness) {
  // -1 < 3 although -1 as a std::size_t is 2^64 - 1.
  CHECK_LT(-1, std::size_t(3));
  CHECK_NE(-1, std::numeric_limits<std::size_t>::max());
  EXPECT_DEATH(CHECK_GE(-1, std::size_t(0)),
               at() + "CHECK_GE failed: -1 >= std::size_t\\(0\\) \\(-1 vs\\. 0\\)\n$");
}

TEST(CheckDeathTest, NamesTheFileAndLine) {
  const int line = __LINE__ + 1;
  const auto fail = [] { CHECK(false); };
  EXPECT_DEATH(fail(), at(line) + "CHECK failed: false\n$");
}

TEST(CheckDeathTest, ConditionPrintsTheExpression) {
  const int words = 5;
  EXPECT_DEATH(CHECK(words % 2 == 0), at() + "CHECK failed: words % 2 == 0\n$");
}

TEST(CheckDeathTest, ComparisonsPrintBothValues) {
  const std::size_t written = 5, counted = 7;
  EXPECT_DEATH(CHECK_EQ(written, counted),
               at() + "CHECK_EQ failed: written == counted \\(5 vs\\. 7\\)\n$");
  EXPECT_DEATH(CHECK_NE(written, 5u), at() + "CHECK_NE failed: written != 5u \\(5 vs\\. 5\\)\n$");
  EXPECT_DEATH(CHECK_LT(counted, written),
               at() + "CHECK_LT failed: counted < written \\(7 vs\\. 5\\)\n$");
  EXPECT_DEATH(CHECK_LE(counted, written),
               at() + "CHECK_LE failed: counted <= written \\(7 vs\\. 5\\)\n$");
  EXPECT_DEATH(CHECK_GT(written, counted),
               at() + "CHECK_GT failed: written > counted \\(5 vs\\. 7\\)\n$");
  EXPECT_DEATH(CHECK_GE(written, counted),
               at() + "CHECK_GE failed: written >= counted \\(5 vs\\. 7\\)\n$");
}

TEST(CheckDeathTest, ValuesOfEveryKind) {
  const double half = 0.5;
  const std::int8_t small = -3;
  const std::uint8_t byte = 200;
  EXPECT_DEATH(CHECK_LT(half, 0.25), at() + "CHECK_LT failed: half < 0.25 \\(0.5 vs\\. 0.25\\)\n$");
  EXPECT_DEATH(CHECK_EQ(small, byte),
               at() + "CHECK_EQ failed: small == byte \\(-3 vs\\. 200\\)\n$");
  EXPECT_DEATH(CHECK_EQ(Colour::Red, Colour::Green),
               at() + "CHECK_EQ failed: Colour::Red == Colour::Green \\(2 vs\\. 7\\)\n$");
  EXPECT_DEATH(CHECK_EQ(half > 0.0, false),
               at() + "CHECK_EQ failed: half > 0.0 == false \\(true vs\\. false\\)\n$");
  const int cells[2] = {0, 0};
  EXPECT_DEATH(
      CHECK_EQ(&cells[0], &cells[1]),
      at() +
          "CHECK_EQ failed: &cells\\[0\\] == &cells\\[1\\] \\(0x[0-9a-f]+ vs\\. 0x[0-9a-f]+\\)\n$");
}

TEST(Check, DcheckFollowsTheBuild) {
  // Release builds (NDEBUG) leave DCHECK out; the Debug build type and the asan preset check it.
  EXPECT_EQ(TEMPUS_DCHECK_IS_ON, TEMPUS_TEST_DCHECK_EXPECTED);
}

}  // namespace
