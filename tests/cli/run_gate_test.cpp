// The run gate (cli/run_gate.h) with a stand-in window: its event wait is where the keys are
// pressed, as a window's would be, so nothing here depends on how long anything takes.
#include <cli/run_gate.h>

#include <chrono>
#include <functional>
#include <string>
#include <thread>

#include <gtest/gtest.h>

namespace {

struct FakeWindow {
  std::function<void()> onWait;  // a key pressed during the next wait
  int waits = 0;
  bool quit = false;
};

TEST(RunGate, PausedTheGateHoldsUntilAStepThenLetsExactlyOneBoxThrough) {
  FakeWindow w;
  cli::RunGate gate(
      "tempus",
      [&](double) {
        ++w.waits;
        if (w.onWait) {
          auto f = w.onWait;
          w.onWait = nullptr;
          f();
        }
      },
      [&] { return w.quit; });
  gate.startPaused();
  testing::internal::CaptureStderr();
  gate.begin("fig07", 5);
  int waitsBefore = 0;
  w.onWait = [&] { EXPECT_TRUE(gate.stepKey()); };
  ASSERT_TRUE(gate.beforeBox(0));
  EXPECT_GE(w.waits, 1) << "the gate let a box through before the key";
  waitsBefore = w.waits;
  EXPECT_TRUE(gate.pace(1000.0));  // a stepped box goes at once: no wait
  EXPECT_EQ(w.waits, waitsBefore);
  gate.afterBox(1);
  // Two steps asked for at once: two boxes, then the gate holds again.
  w.onWait = [&] {
    EXPECT_TRUE(gate.stepKey());
    EXPECT_TRUE(gate.stepKey());
  };
  ASSERT_TRUE(gate.beforeBox(1));
  gate.afterBox(2);
  ASSERT_TRUE(gate.beforeBox(2));
  gate.afterBox(3);
  w.onWait = [&] { gate.pauseKey(); };  // Space: resumed
  ASSERT_TRUE(gate.beforeBox(3));
  EXPECT_FALSE(gate.paused());
  EXPECT_FALSE(gate.stepKey()) << "N does nothing when not paused";
  gate.afterBox(4);
  const std::string lines = testing::internal::GetCapturedStderr();
  EXPECT_EQ(lines,
            "tempus: paused at box 0 of 5 of fig07\n"
            "tempus: step: box 1 of 5\n"
            "tempus: step: box 2 of 5\n"
            "tempus: step: box 3 of 5\n"
            "tempus: resumed at box 3 of 5\n");
}

TEST(RunGate, TheWindowClosedStopsThePausedGateAndThePace) {
  FakeWindow w;
  cli::RunGate gate(
      "gmr27",
      [&](double) {
        ++w.waits;
        if (w.waits == 3) w.quit = true;
      },
      [&] { return w.quit; });
  gate.begin("room.gmr", 6);
  ASSERT_TRUE(gate.beforeBox(0));
  gate.afterBox(1);
  EXPECT_FALSE(gate.pace(1.0e9));  // ends when the window closes, not after its time
  EXPECT_TRUE(gate.stopRequested());
  EXPECT_FALSE(gate.beforeBox(1));
  EXPECT_EQ(gate.stopExitCode(), 130);
  EXPECT_EQ(gate.stopLine(), "stopped at box 1 of 6 of room.gmr");
}

}  // namespace

TEST(RunGate, TellsEachPauseAndResumeOnceAndTheEndOfAPausedPicture) {
  cli::RunGate gate(
      "tempus", [](double) {}, [] { return false; });
  std::string told;
  gate.onPauseChange([&](bool paused) { told += paused ? "P" : "R"; });
  testing::internal::CaptureStderr();
  gate.startPaused();
  gate.startPaused();  // already paused: nothing to tell
  gate.begin("fig07", 3);
  gate.pauseKey();       // resumed
  gate.pauseKey();       // paused again
  gate.complete(false);  // the picture is complete: no longer paused
  gate.complete(false);
  static_cast<void>(testing::internal::GetCapturedStderr());
  EXPECT_EQ(told, "PRPR");
  EXPECT_FALSE(gate.paused());
}

// A pace of 0.2 s paused for longer than that (the wait while paused sleeps 0.3 s): once resumed,
// the gate still waits out the pace, so the paused time counted for nothing. Were it counted,
// the pace would be over at the resume and no unpaused wait would follow.
TEST(RunGate, PausedTimeCountsTowardNoPace) {
  cli::RunGate* g = nullptr;
  int calls = 0;
  double waitedAfterResume = 0.0;
  bool resumed = false;
  cli::RunGate gate(
      "tempus",
      [&](double s) {
        ++calls;
        if (calls == 1) {
          g->pauseKey();  // Space during the first wait of the pace
          return;
        }
        if (g->paused()) {
          std::this_thread::sleep_for(std::chrono::milliseconds(300));
          g->pauseKey();  // Space again: resumed
          resumed = true;
          return;
        }
        if (resumed) waitedAfterResume += s;
        std::this_thread::sleep_for(std::chrono::duration<double>(s));
      },
      [] { return false; });
  g = &gate;
  testing::internal::CaptureStderr();
  gate.begin("fig07", 2);
  ASSERT_TRUE(gate.beforeBox(0));
  gate.afterBox(1);
  EXPECT_TRUE(gate.pace(0.2));
  static_cast<void>(testing::internal::GetCapturedStderr());
  EXPECT_TRUE(resumed);
  EXPECT_GT(waitedAfterResume, 0.0) << "the paused 0.3 s were counted toward the 0.2 s pace";
}
