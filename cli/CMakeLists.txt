# cli: what the four programs share at their edge: the one table of exit codes (each --help footer
# and the README's table are made from it), the run's stop signals and the progress line. The
# standard library and POSIX only, so every program may use it.
tempus_library(cli_common cli::cli
  src/exit_codes.cpp
  src/progress.cpp
  src/run_gate.cpp
  src/stop_signals.cpp)
