// The progress line (cli/progress.h): what each mode prints, into a file standing for stderr.
#include <cli/progress.h>

#include <cstdio>
#include <string>

#include <gtest/gtest.h>

namespace {

std::string printed(cli::Progress::Mode mode) {
  std::FILE* f = std::tmpfile();
  {
    cli::Progress progress("tempus", mode, f);
    progress.begin("fig07", 4, "box");
    for (int k = 1; k <= 4; ++k) progress.update(k);
    progress.finish("wrote fig07.png");
  }
  std::string out;
  std::rewind(f);
  for (int c; (c = std::fgetc(f)) != EOF;) out += char(c);
  std::fclose(f);
  return out;
}

TEST(Progress, LiveShowsElapsedAndRemainingThenTheFinalLine) {
  const std::string out = printed(cli::Progress::Mode::Live);
  EXPECT_NE(out.find("tempus: fig07: box 4/4, 0:00 elapsed, about 0:00 left"), std::string::npos)
      << out;
  EXPECT_NE(out.find("tempus: wrote fig07.png in "), std::string::npos) << out;
  EXPECT_EQ(out.back(), '\n');
}

TEST(Progress, OffATerminalOnlyTheFinalLine) {
  const std::string out = printed(cli::Progress::Mode::FinalOnly);
  EXPECT_EQ(out.rfind("tempus: wrote fig07.png in ", 0), 0u) << out;
  EXPECT_EQ(out.find('\r'), std::string::npos) << out;
  EXPECT_EQ(out.find('\n'), out.size() - 1) << out;
}

TEST(Progress, QuietPrintsNothing) { EXPECT_EQ(printed(cli::Progress::Mode::Quiet), ""); }

TEST(Progress, ClockTime) {
  EXPECT_EQ(cli::clockTime(0.4), "0:00");
  EXPECT_EQ(cli::clockTime(62), "1:02");
  EXPECT_EQ(cli::clockTime(3723), "1:02:03");
}

}  // namespace
