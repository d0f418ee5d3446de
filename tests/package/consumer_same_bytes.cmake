# cmake -DPREFIX=moved-prefix -DCONSUMER=tests/package/consumer -DTEMPUS=build's tempus
#       -DSCENE=scene.surf -DCXX=compiler -DWORK=dir -P consumer_same_bytes.cmake
# Builds the consumer project against the moved prefix with find_package(Tempus 0.2 REQUIRED),
# runs it on SCENE (raw RGB bytes from the device), and compares its bytes with the pixels of
# `tempus render SCENE -o x.ppm` from the build, and again with --outlines for both.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
function(run what)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE code
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${what} exited ${code}:\n${out}${err}")
  endif()
endfunction()
run("configuring the consumer" ${CMAKE_COMMAND} -S "${CONSUMER}" -B "${WORK}/build" -G "Unix Makefiles"
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_COMPILER=${CXX}" "-DCMAKE_PREFIX_PATH=${PREFIX}")
run("building the consumer" ${CMAKE_COMMAND} --build "${WORK}/build" -j2)
# render_raw's bytes against the pixels of `tempus render` with the same extra arguments.
function(same_bytes name)
  run("render_raw ${ARGN}" "${WORK}/build/render_raw" "${SCENE}" ${name}.rgb ${ARGN})
  run("tempus render ${ARGN}" "${TEMPUS}" render "${SCENE}" -o ${name}.ppm --quiet ${ARGN})
  file(READ "${WORK}/${name}.ppm" head LIMIT 64)
  if(NOT head MATCHES "^P6[ \t\r\n]+([0-9]+)[ \t\r\n]+([0-9]+)[ \t\r\n]+255[ \t\r\n]")
    message(FATAL_ERROR "${name}.ppm is not a binary PPM with 8-bit samples")
  endif()
  string(LENGTH "${CMAKE_MATCH_0}" header)
  math(EXPR bytes "${CMAKE_MATCH_1} * ${CMAKE_MATCH_2} * 3")
  file(SIZE "${WORK}/${name}.rgb" raw_size)
  if(NOT raw_size EQUAL bytes)
    message(FATAL_ERROR "${name}.rgb has ${raw_size} bytes; the ${CMAKE_MATCH_1}x${CMAKE_MATCH_2} PPM has ${bytes}")
  endif()
  file(READ "${WORK}/${name}.ppm" ppm OFFSET ${header} HEX)
  file(READ "${WORK}/${name}.rgb" raw HEX)
  if(NOT ppm STREQUAL raw)
    message(FATAL_ERROR "the consumer's bytes (${name}.rgb) differ from tempus render's pixels")
  endif()
  message("${name}: ${bytes} bytes the same")
endfunction()
# The renderer and the box writer (Tempus::tempus_core); then the outlines (Tempus::tempus_teaching).
same_bytes(plain)
same_bytes(outlined --outlines)
