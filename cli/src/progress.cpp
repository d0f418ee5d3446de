#include <cli/progress.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include <unistd.h>

namespace cli {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace

std::string clockTime(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  }
  return text;
}

Progress::Mode Progress::modeFor(bool quiet) {
  if (quiet) return Mode::Quiet;
  return ::isatty(STDERR_FILENO) ? Mode::Live : Mode::FinalOnly;
}

Progress::Progress(std::string program, Mode mode, std::FILE* out)
    : m_program(std::move(program)), m_mode(mode), m_out(out) {}

Progress::~Progress() { clear(); }

void Progress::begin(const std::string& what, int total, const std::string& unit) {
  if (!m_started) {
    m_started = true;
    m_runStart = Clock::now();
  }
  m_stepStart = Clock::now();
  m_excludedStep = 0.0;
  m_what = what;
  m_total = total;
  m_unit = unit;
  m_lastDraw = Clock::time_point{};
}

void Progress::update(int done) {
  if (m_mode != Mode::Live || m_total <= 0) return;
  const Clock::time_point now = Clock::now();
  if (done < m_total && m_drawn && now - m_lastDraw < std::chrono::milliseconds(100)) return;
  m_lastDraw = now;
  const double spent = std::max(0.0, secondsSince(m_stepStart) - m_excludedStep);
  std::string left = "estimating";
  if (done > 0) left = "about " + clockTime(spent / done * (m_total - done)) + " left";
  std::fprintf(m_out, "\r\033[K%s: %s: %s %d/%d, %s elapsed, %s", m_program.c_str(), m_what.c_str(),
               m_unit.c_str(), done, m_total, clockTime(elapsed()).c_str(), left.c_str());
  std::fflush(m_out);
  m_drawn = true;
}

void Progress::clear() {
  if (!m_drawn) return;
  std::fprintf(m_out, "\r\033[K");
  std::fflush(m_out);
  m_drawn = false;
}

void Progress::exclude(double seconds) {
  m_excludedRun += seconds;
  m_excludedStep += seconds;
}

double Progress::elapsed() const {
  return m_started ? std::max(0.0, secondsSince(m_runStart) - m_excludedRun) : 0.0;
}

void Progress::finish(const std::string& what) {
  clear();
  if (m_mode == Mode::Quiet) return;
  std::fprintf(m_out, "%s: %s in %.1f s\n", m_program.c_str(), what.c_str(), elapsed());
  std::fflush(m_out);
}

}  // namespace cli
