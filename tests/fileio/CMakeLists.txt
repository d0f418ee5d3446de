# The one writer (fileio): its methods, names, groups and checks in unit tests (fileio_tests);
# fileio_check, the tool the program tests use to set limits and targets up as a careless or
# hostile user would and to check what the programs left; and the programs run against them, one
# CTest entry each (tests/programs/run_steps.cmake). docs/testing.md lists the classes of failure.
tempus_gtest(fileio_tests
  SOURCES output_file_test.cpp commit_group_test.cpp same_file_test.cpp standard_output_test.cpp
          input_file_test.cpp
  LIBS Tempus::fileio LABELS fileio)
add_executable(fileio_check fileio_check.cpp)
target_link_libraries(fileio_check PRIVATE Tempus::fileio)


set(T $<TARGET_FILE:tempus>)
set(G $<TARGET_FILE:gmr27>)
set(S $<TARGET_FILE:surfsup>)
set(F $<TARGET_FILE:fileio_check>)
set(C $<TARGET_FILE:check_tool>)  # tests/programs: decoded pixels compared
set(E ${CMAKE_COMMAND})
set(_work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(_scene ${PROJECT_SOURCE_DIR}/tests/teaching/scenes/fig00.surf)  # 128 x 96 in 12 boxes
set(_scripts ${PROJECT_SOURCE_DIR}/tests/grinnell/programs)
set(_surf ${PROJECT_SOURCE_DIR}/tests/surfsup/data)
set(R "${T}|render|${_scene}|--quiet")

# fileio_test(NAME STEP1 "prog|args" [EXIT1 n] [STDERR1 re] [ABSENT1 file] ...): a run_steps.cmake
# entry fileio.NAME; a set-up this machine cannot make (no root, mknod or mount) is a skip.
function(fileio_test name)
  steps_test(fileio "fileio" ${name} ${ARGN})
  set_tests_properties(fileio.${name} PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
endfunction()

include(${CMAKE_CURRENT_SOURCE_DIR}/write_failures.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/targets.cmake)
