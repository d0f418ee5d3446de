# A project of its own that uses the installed Tempus package: tests/package/CMakeLists.txt
# builds it against a moved install prefix (CMAKE_PREFIX_PATH) and compares its bytes with
# `tempus render`'s.
cmake_minimum_required(VERSION 3.25)
project(tempus_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(Tempus 0.2 REQUIRED)
add_executable(render_raw render_raw.cpp)
target_link_libraries(render_raw PRIVATE Tempus::tempus_core Tempus::tempus_teaching Tempus::surfsup
                      Tempus::grinnell_device Tempus::fileio)
