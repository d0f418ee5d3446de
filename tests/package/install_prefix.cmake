# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK=dir -P install_prefix.cmake
# Installs the build into WORK/staged, then moves the prefix to WORK/moved, where the other
# package tests use it: nothing may depend on where it was installed. Checks that the installed
# CMake files name no folder of the build or the source tree.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK}/staged"
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "cmake --install exited ${code}:\n${out}${err}")
endif()
file(RENAME "${WORK}/staged" "${WORK}/moved")
set(prefix "${WORK}/moved")
foreach(f bin/tempus bin/gmr27 bin/surfsup bin/perfplot lib/tempus/libtempus-imageio.so
          lib/cmake/Tempus/TempusConfig.cmake
          lib/cmake/Tempus/TempusConfigVersion.cmake lib/cmake/Tempus/TempusTargets.cmake
          share/tempus/scenes/fig03.surf share/tempus/docs/architecture.md share/tempus/LICENSE
          share/tempus/README.md include/tempus/renderer.h include/grinnell/device/device.h
          include/tempus/teaching/pace.h)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "the install has no ${f}")
  endif()
endforeach()
file(GLOB cmake_files "${prefix}/lib/cmake/Tempus/*.cmake")
foreach(f IN LISTS cmake_files)
  file(READ "${f}" text)
  foreach(dir "${BUILD_DIR}" "${SOURCE_DIR}" "${WORK}/staged")
    string(FIND "${text}" "${dir}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${f} names '${dir}'")
    endif()
  endforeach()
endforeach()
