#pragma once
// The progress of long work on stderr (boxes, the figures of tempus reproduce, the frames of a GIF
// being encoded). On a terminal, one line rewritten in place with the elapsed time and an
// estimate of what remains; off a terminal only the final line, naming what was written and how
// long it took; with --quiet nothing.
#include <chrono>
#include <cstdio>
#include <string>

namespace cli {

class Progress {
 public:
  enum class Mode { Quiet, FinalOnly, Live };
  // Live when stderr is a terminal, FinalOnly otherwise, Quiet with `quiet`.
  static Mode modeFor(bool quiet);

  // `program` starts each line ("tempus").
  Progress(std::string program, Mode mode, std::FILE* out = stderr);
  ~Progress();

  // Starts timing the whole run (the final line's time) if not started, and a step named `what`
  // of `total` `unit`s ("fig07", 64, "box").
  void begin(const std::string& what, int total, const std::string& unit);
  // `done` of the step's total are done: the live line, at most every tenth of a second and at
  // the last one.
  void update(int done);
  // Clears the live line so another line can be printed.
  void clear();
  // Seconds not to count (a pause): the estimate and the final time leave them out.
  void exclude(double seconds);
  // The final line: "<program>: <what> in 3.2 s" (nothing when Quiet).
  void finish(const std::string& what);
  // The seconds counted since the run began, pauses excluded.
  double elapsed() const;

  Mode mode() const { return m_mode; }

 private:
  std::string m_program;
  Mode m_mode;
  std::FILE* m_out;
  bool m_started = false;
  std::chrono::steady_clock::time_point m_runStart{}, m_stepStart{}, m_lastDraw{};
  double m_excludedRun = 0.0, m_excludedStep = 0.0;
  std::string m_what, m_unit;
  int m_total = 0;
  bool m_drawn = false;
};

// "0:07", "1:02:03": a duration for people.
std::string clockTime(double seconds);

}  // namespace cli
