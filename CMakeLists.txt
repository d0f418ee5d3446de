cmake_minimum_required(VERSION 3.25)
project(tempus_recreated VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "TEMPUS, SurfsUp and the Grinnell GMR-27, re-created from Shapiro and Badler (1984)")

# Options. The window presenter and the benchmarks can be left out; everything else is core.
option(TEMPUS_WINDOW "Build the GLFW/OpenGL window presenter" ON)
option(TEMPUS_BENCH "Build the Google Benchmark target 'bench'" ON)
option(TEMPUS_TESTS "Build the test suite" ON)
option(TEMPUS_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(TEMPUS_WERROR "Treat warnings as errors" OFF)
option(TEMPUS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The DCHECK invariants (check/include/check/check.h) are checked wherever NDEBUG is not defined;
# this turns them on in every build type (the asan preset sets it).
option(TEMPUS_DCHECK "Check the DCHECK invariants in every build type" OFF)
# The browser page (web/, docs/teaching.md): with emscripten, only the libraries it runs (surfsup,
# grinnell::protocol, grinnell::device, tempus and tempus::teaching) and the page's module are
# built; no OpenImageIO, GLFW, CLI11, traces, link, programs, tests or benchmarks.
option(TEMPUS_WEB "Build the browser page with emscripten (the 'web' preset)" OFF)
if(EMSCRIPTEN)
  set(TEMPUS_WEB ON CACHE BOOL "" FORCE)
endif()
if(TEMPUS_WEB)
  foreach(_off TEMPUS_WINDOW TEMPUS_BENCH TEMPUS_TESTS TEMPUS_FUZZ TEMPUS_OBJ_IMPORT)
    set(${_off} OFF CACHE BOOL "" FORCE)
  endforeach()
endif()
# SurfsUp's Wavefront OBJ import (tinyobjloader). Without it an 'obj' object is an error that says so.
option(TEMPUS_OBJ_IMPORT "Import Wavefront OBJ files in SurfsUp (needs tinyobjloader)" ON)
# The page's browser tests (tests/web): need Debian's chromium, node with web/'s npm packages,
# and the page built by the 'web' preset.
option(TEMPUS_WEB_TESTS "Test the browser page in headless Chromium" OFF)
# One -march for every build that makes golden files, so outputs are the same bytes everywhere.
set(TEMPUS_MARCH "x86-64-v3" CACHE STRING "Target architecture passed as -march")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Release builds use -O2: GCC 12's -O3 raises false -Wrestrict and -Wmaybe-uninitialized warnings
# inside libstdc++'s std::string (GCC bugs 105329, 105651), which -Werror would turn into errors.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(ProjectOptions)
include(Dependencies)
# The commit the build is made from, for --version (docs/testing.md, "Versions and releases").
include(TempusCommit)
tempus_commit(TEMPUS_COMMIT ${PROJECT_SOURCE_DIR})
tempus_commit_configure_depends(${PROJECT_SOURCE_DIR})

add_subdirectory(check)
add_subdirectory(fpmath)
add_subdirectory(fileio)
add_subdirectory(version)
if(NOT TEMPUS_WEB)
  add_subdirectory(cli)
  add_subdirectory(cmdline)
  # Before the programs: it defines tempus_link_imageio().
  add_subdirectory(imageio)
endif()
add_subdirectory(surfsup)
add_subdirectory(grinnell)
add_subdirectory(tempus)
if(TEMPUS_WEB)
  add_subdirectory(web)
else()
  add_subdirectory(tools)
endif()

# Install rules, the CMake package and the man pages (README, "Install").
if(NOT TEMPUS_WEB)
  include(TempusPackage)
  include(TempusManPages)
endif()

if(TEMPUS_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TEMPUS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(TEMPUS_BENCH)
  add_subdirectory(bench)
endif()
