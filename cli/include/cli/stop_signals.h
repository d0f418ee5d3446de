#pragma once
// SIGINT and SIGTERM for a run that must stop cleanly (tempus render and reproduce, gmr27
// replay): the handler only records the signal, and the run looks at it between boxes and while
// it waits, then removes what it had not finished and exits 130 or 143 (exit_codes.h).
namespace cli {

// Installs the handlers (once; later calls do nothing).
void catchStopSignals();
// The first signal caught since catchStopSignals: SIGINT, SIGTERM, or 0.
int stopSignal();
// The exit code of a run stopped by `signal` (0: Escape or the window, as SIGINT).
int stopExitCode(int signal);

}  // namespace cli
