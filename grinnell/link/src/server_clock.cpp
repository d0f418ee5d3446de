// The device server's pausable clock (see server_clock.h).
#include <grinnell/link/server_clock.h>

#include <utility>

namespace grinnell::link {

namespace {

double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

ServerClock::ServerClock() : ServerClock(steadySeconds) {}

ServerClock::ServerClock(Source source) : m_source(std::move(source)), m_origin(m_source()) {}

double ServerClock::now() const {
  std::lock_guard lock(m_mutex);
  const double at = m_paused ? m_pausedAt : m_source();
  return at - m_origin - m_pausedTotal;
}

void ServerClock::pause() {
  std::lock_guard lock(m_mutex);
  if (m_paused) return;
  m_pausedAt = m_source();
  m_paused = true;
}

void ServerClock::resume() {
  std::lock_guard lock(m_mutex);
  if (!m_paused) return;
  const double t = m_source();
  if (t > m_pausedAt) m_pausedTotal += t - m_pausedAt;
  m_paused = false;
}

bool ServerClock::paused() const {
  std::lock_guard lock(m_mutex);
  return m_paused;
}

}  // namespace grinnell::link
