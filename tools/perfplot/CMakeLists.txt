# perfplot: Google Benchmark JSON results as line charts drawn with GMR-27 command words on the
# emulated device. The library (JSON reader, runs, series, axes, layout, words) depends on the
# protocol only; the program adds the device, traces, imageio and CLI11.
tempus_library(perfplot_core perfplot::core
  src/axis.cpp
  src/bench_results.cpp
  src/chart_layout.cpp
  src/chart_words.cpp
  src/json.cpp
  src/series.cpp)
target_link_libraries(perfplot_core PUBLIC grinnell::protocol PRIVATE nlohmann_json::nlohmann_json)

add_executable(perfplot main.cpp)
target_link_libraries(perfplot PRIVATE tempus::version perfplot::core grinnell::device grinnell::trace fileio::fileio cli::cli cmdline::cmdline
                      CLI11::CLI11 tempus::cli_numbers)
tempus_link_imageio(perfplot)
