#include <cli/stop_signals.h>

#include <csignal>

#include <cli/exit_codes.h>

namespace cli {

namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void recordSignal(int signal) {
  if (g_signal == 0) g_signal = signal;
}

}  // namespace

void catchStopSignals() {
  static bool installed = false;
  if (installed) return;
  installed = true;
  struct sigaction action {};
  action.sa_handler = recordSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int stopSignal() { return g_signal; }

int stopExitCode(int signal) { return signal == SIGTERM ? EXIT_TERMINATED : EXIT_INTERRUPTED; }

}  // namespace cli
