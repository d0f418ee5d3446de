# cmake -DPREFIX=moved-prefix -DCONSUMER=tests/package/consumer -DTEMPUS=build's tempus
#       -DSCENE=scene.surf -DCXX=compiler -DWORK=dir -P consumer_same_bytes.cmake
# Builds the consumer project against the moved prefix with find_package(Tempus 0.2 REQUIRED),
# runs it on SCENE (raw RGB bytes from the device), and compares its bytes with the pixels of
# `tempus render SCENE -o x.ppm` from the build.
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
run("render_raw" "${WORK}/build/render_raw" "${SCENE}" raw.rgb)
run("tempus render" "${TEMPUS}" render "${SCENE}" -o x.ppm --quiet)

file(READ "${WORK}/x.ppm" head LIMIT 64)
if(NOT head MATCHES "^P6[ \t\r\n]+([0-9]+)[ \t\r\n]+([0-9]+)[ \t\r\n]+255[ \t\r\n]")
  message(FATAL_ERROR "x.ppm is not a binary PPM with 8-bit samples")
endif()
string(LENGTH "${CMAKE_MATCH_0}" header)
math(EXPR bytes "${CMAKE_MATCH_1} * ${CMAKE_MATCH_2} * 3")
file(SIZE "${WORK}/raw.rgb" raw_size)
if(NOT raw_size EQUAL bytes)
  message(FATAL_ERROR "raw.rgb has ${raw_size} bytes; the ${CMAKE_MATCH_1}x${CMAKE_MATCH_2} PPM has ${bytes}")
endif()
file(READ "${WORK}/x.ppm" ppm OFFSET ${header} HEX)
file(READ "${WORK}/raw.rgb" raw HEX)
if(NOT ppm STREQUAL raw)
  message(FATAL_ERROR "the consumer's bytes differ from tempus render's pixels")
endif()
message("${bytes} bytes the same")
