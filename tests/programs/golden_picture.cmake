# A picture in docs/ is what the program makes: renders SCENE with the extra ARGS ("a|b|c") and
# compares the decoded pixels with GOLDEN (check_tool same).
#   -DTEMPUS= -DCHECK= (programs)  -DSCENE= -DARGS= -DGOLDEN= -DWORK=
# Update mode: with the environment variable TEMPUS_UPDATE_GOLDEN=1 the picture is written to
# GOLDEN in the source tree instead (then look at it and commit it):
#   TEMPUS_UPDATE_GOLDEN=1 ctest --test-dir build/<dir> -R docs.picture
# A missing golden file is a failure.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
string(REPLACE "|" ";" args "${ARGS}")
execute_process(COMMAND "${TEMPUS}" render "${SCENE}" ${args} -o picture.png --quiet
                WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code STREQUAL "0")
  message(FATAL_ERROR "tempus render ${SCENE} ${ARGS}: exit code ${code}\n${out}${err}")
endif()
if("$ENV{TEMPUS_UPDATE_GOLDEN}" STREQUAL "1")
  configure_file("${WORK}/picture.png" "${GOLDEN}" COPYONLY)
  message(STATUS "updated ${GOLDEN}")
  return()
endif()
if(NOT EXISTS "${GOLDEN}")
  message(FATAL_ERROR "the golden picture ${GOLDEN} is missing; make it with TEMPUS_UPDATE_GOLDEN=1")
endif()
execute_process(COMMAND "${CHECK}" same "${WORK}/picture.png" "${GOLDEN}" RESULT_VARIABLE same
                ERROR_VARIABLE why)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "the program's picture differs from ${GOLDEN}: ${why}"
                      "(after a deliberate change, update it with TEMPUS_UPDATE_GOLDEN=1 and look at it)")
endif()
