#pragma once
// Run control for a program that shows boxes arriving in a window (tempus render --window,
// tempus reproduce, gmr27 replay --window): Space pauses and resumes, N (and Shift+Right while
// paused) lets exactly one more box through, and Escape, closing the window, SIGINT or SIGTERM
// stop the run (docs/live.md, "Pause, step and stop").
//
// The gate sits before each box: while paused, the program's own thread waits there, serving the
// window's events (no busy loop: each wait is the window's event wait, or a sleep without one),
// so no box goes to the device and no further box is started. Paused time counts toward no pace.
// Each key is acknowledged by one status line on stderr.
//
// FIDELITY: beyond 1984 (docs/conformance.md): the run went from the first box to the last. The
// gate sends no word, so the words, traces and pictures are the same paused or not.
#include <functional>
#include <string>

#include <cli/progress.h>

namespace cli {

class RunGate {
 public:
  // `serve(seconds)`: wait up to `seconds` handling the window's events and keys (with 0: handle
  // what is pending), or sleep when there is no window. `windowQuit()`: Escape was pressed or
  // the window was closed. `progress` (may be null) leaves paused time out of its estimates.
  RunGate(std::string program, std::function<void(double)> serve, std::function<bool()> windowQuit,
          Progress* progress = nullptr);

  // Start paused (--paused): the first box waits for Space or N.
  void startPaused() { setPaused(true); }
  // Told each time the gate pauses or resumes (the window's title says "NAME - paused").
  void onPauseChange(std::function<void(bool)> handler) { m_onPause = std::move(handler); }
  // A picture begins: `name` for the status lines, `total` boxes.
  void begin(const std::string& name, int total);
  // Before the box after `delivered` boxes: waits while paused; false when the run must stop.
  bool beforeBox(int delivered);
  // A paced wait of `seconds` of time not paused; returns early when the run must stop or the
  // box was let through by a step (a stepped box goes at once). False when the run must stop.
  bool pace(double seconds);
  // After a box: `delivered` boxes are on the device; a stepped box is acknowledged.
  void afterBox(int delivered);
  // The picture is complete: says so, with how to quit when a window is open.
  void complete(bool windowOpen);

  // The keys. Pause toggles (and is always taken); Step is taken only while paused.
  void pauseKey();
  bool stepKey();

  // Escape, the window closed, SIGINT or SIGTERM.
  bool stopRequested() const;
  // 130 for Escape, the window and SIGINT; 143 for SIGTERM.
  int stopExitCode() const;
  // "stopped at box 23 of 64 of fig07" (the caller adds what was written).
  std::string stopLine() const;

  bool paused() const { return m_paused; }
  int delivered() const { return m_delivered; }

 private:
  void status(const std::string& line);
  void waitPaused();
  void setPaused(bool paused);

  std::string m_program;
  std::function<void(double)> m_serve;
  std::function<bool()> m_windowQuit;
  Progress* m_progress;
  std::function<void(bool)> m_onPause;
  std::string m_name;
  int m_total = 0, m_delivered = 0;
  bool m_inPicture = false;
  bool m_paused = false;
  bool m_stepping = false;  // the box in hand was let through by a step
  int m_steps = 0;          // steps asked for and not yet taken
};

}  // namespace cli
