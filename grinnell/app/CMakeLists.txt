# The gmr27 program: run word scripts, assemble and disassemble words, replay traces, serve the
# device on a socket and send to it, show it in a window (with TEMPUS_WINDOW).
add_executable(gmr27
  main.cpp
  command_asm.cpp
  command_disasm.cpp
  command_replay.cpp
  command_run.cpp
  command_send.cpp
  command_serve.cpp
  event_report.cpp
  host_io.cpp
  live_window.cpp
  program_input.cpp
  unpacker_data.cpp)
target_link_libraries(gmr27 PRIVATE tempus::version grinnell::device grinnell::trace grinnell::link fileio::fileio cli::cli cmdline::cmdline CLI11::CLI11 tempus::cli_numbers)
tempus_link_imageio(gmr27)
target_compile_definitions(gmr27 PRIVATE TEMPUS_VERSION="${PROJECT_VERSION}")
if(TEMPUS_WINDOW)
  target_link_libraries(gmr27 PRIVATE grinnell::window)
endif()
