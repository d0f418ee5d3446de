// DCHECK where it is left out, as in release builds: its arguments are compiled but never
// evaluated, so a failing one does nothing. This file turns it off whatever the build.
#undef TEMPUS_DCHECK
#ifndef NDEBUG
#define NDEBUG 1
#endif
#include <check/check.h>

#include <gtest/gtest.h>

static_assert(!TEMPUS_DCHECK_IS_ON, "this file checks DCHECK where it is off");

namespace {

TEST(DcheckOff, ArgumentsAreNeverEvaluated) {
  int calls = 0;
  DCHECK(++calls < 0);
  DCHECK_EQ(++calls, -1);
  DCHECK_NE(++calls, calls);
  DCHECK_LT(++calls, 0);
  DCHECK_LE(++calls, 0);
  DCHECK_GT(++calls, 1 << 20);
  DCHECK_GE(++calls, 1 << 20);
  EXPECT_EQ(calls, 0);
}

TEST(DcheckOff, CheckStaysOn) {
  EXPECT_DEATH(CHECK_EQ(1, 2), "CHECK_EQ failed: 1 == 2 \\(1 vs\\. 2\\)");
}

}  // namespace
