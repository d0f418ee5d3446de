# The pictures of docs/gmr27.md that show it1's subchannel row under each overlay-bit value: gmr27
# runs it1.c's words (scripts/umd/it1_screen.gws) with --set overlay-bit=VALUE, writes the bottom
# 512 x 30 (the subchannel row and its dots), and each picture must have exactly the decoded
# pixels of docs/images/gmr27-it1-subchannels-VALUE.png.
#   -DGMR27= -DTOOL=gmr27_test_tool -DSCRIPT= -DIMAGES=docs/images -DWORK=
# Update mode: with TEMPUS_UPDATE_GOLDEN=1 the pictures are written into docs/images instead
# (TEMPUS_UPDATE_GOLDEN=1 ctest --test-dir build/ci -R grinnell.docs); scripts/make-doc-images
# makes the same files. A missing picture is a failure.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(failed "")
foreach(value any bit0)
  set(golden "${IMAGES}/gmr27-it1-subchannels-${value}.png")
  set(made "${WORK}/${value}.png")
  if("$ENV{TEMPUS_UPDATE_GOLDEN}" STREQUAL "1")
    set(made "${golden}")
  endif()
  execute_process(COMMAND "${GMR27}" run "${SCRIPT}" --set overlay-bit=${value} --size 512x30 -o "${made}"
                  RESULT_VARIABLE code ERROR_VARIABLE err)
  if(NOT code STREQUAL "0")
    message(FATAL_ERROR "gmr27 run ${SCRIPT} --set overlay-bit=${value}: exit code ${code}\n${err}")
  endif()
  if("$ENV{TEMPUS_UPDATE_GOLDEN}" STREQUAL "1")
    message(STATUS "updated ${golden}")
    continue()
  endif()
  if(NOT EXISTS "${golden}")
    string(APPEND failed "${golden} is missing; make it with TEMPUS_UPDATE_GOLDEN=1\n")
    continue()
  endif()
  execute_process(COMMAND "${TOOL}" inset "${made}" "${golden}" 1 RESULT_VARIABLE same ERROR_VARIABLE why)
  if(NOT same EQUAL 0)
    string(APPEND failed "overlay-bit=${value}: the program's picture differs from ${golden}: ${why}\n")
  endif()
endforeach()
if(failed)
  message(FATAL_ERROR "${failed}(after a deliberate change, TEMPUS_UPDATE_GOLDEN=1 ctest -R grinnell.docs, then review)")
endif()
