#include <cli/run_gate.h>

#include <chrono>
#include <cstdio>
#include <utility>

#include <cli/stop_signals.h>

namespace cli {

namespace {

using Clock = std::chrono::steady_clock;
// The longest single wait: a stop by a signal (which wakes no window wait) is seen within it.
constexpr double SLICE = 0.05;

}  // namespace

RunGate::RunGate(std::string program, std::function<void(double)> serve,
                 std::function<bool()> windowQuit, Progress* progress)
    : m_program(std::move(program)),
      m_serve(std::move(serve)),
      m_windowQuit(std::move(windowQuit)),
      m_progress(progress) {}

void RunGate::begin(const std::string& name, int total) {
  m_name = name;
  m_total = total;
  m_delivered = 0;
  m_inPicture = true;
  m_stepping = false;
  m_steps = 0;
  if (m_paused) status("paused at box 0 of " + std::to_string(total) + " of " + name);
}

void RunGate::status(const std::string& line) {
  if (m_progress) m_progress->clear();
  std::fprintf(stderr, "%s: %s\n", m_program.c_str(), line.c_str());
  std::fflush(stderr);
}

bool RunGate::stopRequested() const {
  return stopSignal() != 0 || (m_windowQuit && m_windowQuit());
}

int RunGate::stopExitCode() const { return cli::stopExitCode(stopSignal()); }

std::string RunGate::stopLine() const {
  return "stopped at box " + std::to_string(m_delivered) + " of " + std::to_string(m_total) +
         " of " + m_name;
}

void RunGate::setPaused(bool paused) {
  const bool changed = paused != m_paused;
  m_paused = paused;
  if (changed && m_onPause) m_onPause(m_paused);
}

void RunGate::waitPaused() {
  const Clock::time_point start = Clock::now();
  m_serve(SLICE);
  if (m_progress) m_progress->exclude(std::chrono::duration<double>(Clock::now() - start).count());
}

bool RunGate::beforeBox(int delivered) {
  m_delivered = delivered;
  m_stepping = false;
  for (;;) {
    if (stopRequested()) return false;
    if (!m_paused) return true;
    if (m_steps > 0) {
      --m_steps;
      m_stepping = true;
      return true;
    }
    waitPaused();
  }
}

bool RunGate::pace(double seconds) {
  double left = seconds;
  while (left > 0.0 && !m_stepping && !stopRequested()) {
    if (m_paused) {
      if (m_steps > 0) {
        --m_steps;
        m_stepping = true;
        return true;
      }
      waitPaused();
      continue;
    }
    const Clock::time_point start = Clock::now();
    m_serve(left < SLICE ? left : SLICE);
    if (!m_paused) left -= std::chrono::duration<double>(Clock::now() - start).count();
  }
  return !stopRequested();
}

void RunGate::afterBox(int delivered) {
  m_delivered = delivered;
  if (m_stepping) {
    status("step: box " + std::to_string(delivered) + " of " + std::to_string(m_total));
    m_stepping = false;
  }
}

void RunGate::complete(bool windowOpen) {
  m_inPicture = false;
  setPaused(false);
  if (windowOpen) status(m_name + " complete: Escape or close the window to quit");
}

void RunGate::pauseKey() {
  if (!m_inPicture) return;
  setPaused(!m_paused);
  status(std::string(m_paused ? "paused" : "resumed") + " at box " + std::to_string(m_delivered) +
         " of " + std::to_string(m_total));
}

bool RunGate::stepKey() {
  if (!m_inPicture || !m_paused) return false;
  ++m_steps;
  return true;
}

}  // namespace cli
