# The programs' command-line numbers (decimal, overflow-checked, finite) and enumerated options
# (one table of words each, cli/choices.h), header only: every
# program links it.
add_library(cli_numbers INTERFACE)
add_library(tempus::cli_numbers ALIAS cli_numbers)
target_include_directories(cli_numbers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/cli/include)
target_link_libraries(cli_numbers INTERFACE CLI11::CLI11)

# Programs beside the rendering pipeline: perfplot draws benchmark results on the emulated GMR-27.
add_subdirectory(perfplot)
