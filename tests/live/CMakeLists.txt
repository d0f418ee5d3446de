# Pause, step and stop in the window, progress and output defaults (docs/live.md, "Pause, step
# and stop"): the programs as a user runs them, under Xvfb with real key events (xdotool) and a
# real close request (x_close), synchronised on the programs' status lines.
find_package(X11)
if(NOT X11_FOUND)
  return()
endif()
add_executable(x_close x_close.cpp)
target_link_libraries(x_close PRIVATE X11::X11)
set(_env "TEMPUS=$<TARGET_FILE:tempus>" "GMR27=$<TARGET_FILE:gmr27>" "TOOL=$<TARGET_FILE:check_tool>"
         "XCLOSE=$<TARGET_FILE:x_close>" "SOURCE=${PROJECT_SOURCE_DIR}" "ASAN_OPTIONS=detect_leaks=0")
foreach(_case pause_step stop_escape stop_close stop_sigint stop_sigterm reproduce_stop replay_step replay_signals
              title gif_stop progress replay_progress reproduce_progress output_defaults)
  add_test(NAME live.run_control.${_case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_control_test.sh ${_case})
  set_tests_properties(live.run_control.${_case} PROPERTIES LABELS live SKIP_RETURN_CODE 77
                       ENVIRONMENT "${_env};WORK=${CMAKE_CURRENT_BINARY_DIR}/work/${_case}")
endforeach()
