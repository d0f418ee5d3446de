# The test suite. Every GoogleTest case is its own CTest entry; tests that read or write image
# files run the programs as subprocesses, one CTest entry each, and compare decoded pixels.

# tempus_gtest(NAME SOURCES ... LIBS ...): a GoogleTest executable whose cases CTest discovers.
function(tempus_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    TEMPUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TEMPUS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120
    PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "TEMPUS_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

# steps_test(PREFIX LABEL NAME STEP1 "prog|args" [EXIT1 n] [STDERR1 re] [NOSTDERR1 re] ...): up to
# six program runs in order as one CTest entry PREFIX.NAME, each checked
# (tests/programs/run_steps.cmake), in its own folder work/NAME of the calling directory's build
# folder. An ABSENT check also looks for the writer's temporaries with fileio_check (tests/fileio/).
function(steps_test prefix label name)
  set(defs "-DLEFTOVERS_TOOL=$<TARGET_FILE:fileio_check>")
  set(key "")
  foreach(a IN LISTS ARGN)
    if(key STREQUAL "")
      set(key "${a}")
    else()
      list(APPEND defs "-D${key}=${a}")
      set(key "")
    endif()
  endforeach()
  add_test(NAME ${prefix}.${name}
           COMMAND ${CMAKE_COMMAND} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/${name} ${defs}
                   -P ${PROJECT_SOURCE_DIR}/tests/programs/run_steps.cmake)
  if(label)
    set_tests_properties(${prefix}.${name} PROPERTIES LABELS "${label}")
  endif()
endfunction()

add_subdirectory(layering)
foreach(sub check fpmath fileio cli support surfsup grinnell tempus programs imageio live figures scale teaching perfplot web docs package embree)
  add_subdirectory(${sub})
endforeach()
