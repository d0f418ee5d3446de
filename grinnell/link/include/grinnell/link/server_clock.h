#pragma once
// The device server's clock: the seconds its deadlines are measured in (docs/live.md, "The
// server"). It can be paused, for a window that holds the picture still: time spent paused
// counts toward no deadline, so a paused server drops nobody for being slow or idle.
//
// Thread-safe: a window on another thread may pause and resume it while the server reads it.
#include <functional>
#include <mutex>

namespace grinnell::link {

class ServerClock {
 public:
  using Source = std::function<double()>;  // monotonic seconds

  ServerClock();                        // std::chrono::steady_clock
  explicit ServerClock(Source source);  // another source, for a test that drives time itself

  // Seconds of running time since the clock was made: paused spans left out. Never goes back.
  double now() const;
  void pause();   // a second pause() while paused changes nothing
  void resume();  // a resume() while running changes nothing
  bool paused() const;

 private:
  mutable std::mutex m_mutex;
  Source m_source;
  double m_origin = 0.0;
  double m_pausedTotal = 0.0;  // seconds spent paused before the current span
  double m_pausedAt = 0.0;     // the source's time when the current pause began
  bool m_paused = false;
};

}  // namespace grinnell::link
