# The image module (docs/architecture.md, "The image module"): a program maps OpenImageIO only
# when it reads or writes an image, finds the module from where it is, and fails cleanly (exit 1,
# the module named, no file left) when the module is not there. Each a CTest entry that runs the
# programs (run_steps.cmake); the dynamic linker's own log (LD_DEBUG=files) says which shared
# objects a process mapped.
set(T $<TARGET_FILE:tempus>)
set(G $<TARGET_FILE:gmr27>)
set(P $<TARGET_FILE:perfplot>)
set(C $<TARGET_FILE:check_tool>)
set(_room ${PROJECT_SOURCE_DIR}/tests/programs/scenes/colour_room.surf)
set(_script ${PROJECT_SOURCE_DIR}/tests/grinnell/scripts/box_7_9.gws)
set(_logged "${CMAKE_COMMAND}|-E|env|LD_DEBUG=files")
set(_oiio "libOpenImageIO")

# The commands that read and write no image never map OpenImageIO (nor the module).
function(no_image_library name)
  steps_test(imageio "" no_image_library_${name} ${ARGN})
endfunction()
no_image_library(tempus_help STEP1 "${_logged}|${T}|--help" NOSTDERR1 "${_oiio}|libtempus-imageio")
no_image_library(tempus_version STEP1 "${_logged}|${T}|--version" NOSTDERR1 "${_oiio}|libtempus-imageio")
no_image_library(tempus_points STEP1 "${_logged}|${T}|points|${_room}" STDOUT1 "^light 0 "
                 NOSTDERR1 "${_oiio}|libtempus-imageio")
no_image_library(tempus_inspect STEP1 "${_logged}|${T}|inspect|${_room}|80|60" STDOUT1 "."
                 NOSTDERR1 "${_oiio}|libtempus-imageio")
no_image_library(gmr27_disasm
  STEP1 "${G}|asm|${_script}|-o|box.words"
  STEP2 "${_logged}|${G}|disasm|--raw|box.words" STDOUT2 "^LDC 01\n"
  NOSTDERR2 "${_oiio}|libtempus-imageio")
no_image_library(gmr27_run_check STEP1 "${_logged}|${G}|run|--check|${_script}"
                 NOSTDERR1 "${_oiio}|libtempus-imageio")
no_image_library(perfplot_help STEP1 "${_logged}|${P}|--help" NOSTDERR1 "${_oiio}|libtempus-imageio")
# The check sees the library when it is mapped: the same programs writing a picture map it,
# through the module.
steps_test(imageio "" image_library_when_writing
  STEP1 "${_logged}|${T}|render|${_room}|--quiet|-o|room.png" STDERR1 "${_oiio}"
  STEP2 "${_logged}|${G}|run|${_script}|-o|box.png" STDERR2 "libtempus-imageio\\.so")

# Without the module (each program copied to a folder that has no lib/tempus/ near it): the
# programs still run everything that needs no image; an image to write is the environment's
# failure, exit 1, naming the module, leaving no file and no temporary; an image to read is the
# check tool's unreadable file (its exit 2), with the same reason.
set(_missing "the image module cannot be loaded: libtempus-imageio\\.so: cannot open shared object file")
steps_test(imageio "" module_missing
  STEP1 "${CMAKE_COMMAND}|-E|copy|${T}|${G}|${C}|."
  STEP2 "./tempus|--version" STDOUT2 "^tempus "
  STEP3 "./tempus|points|${_room}" STDOUT3 "^light 0 "
  STEP4 "./tempus|render|${_room}|--quiet|-o|room.png" EXIT4 1
  STDERR4 "cannot write 'room\\.png': ${_missing}" ABSENT4 room.png
  # The large-image path streams its boxes (image_stream.h): the same failure, before any box.
  STEP5 "./tempus|render|${_room}|--quiet|--size|1024x768|-o|big.tif" EXIT5 1
  STDERR5 "cannot write 'big\\.tif': ${_missing}" ABSENT5 big.tif
  STEP6 "./gmr27|run|--check|${_script}"
  STEP7 "./gmr27|run|${_script}|-o|box.png" EXIT7 1 STDERR7 "cannot write 'box\\.png': ${_missing}"
  ABSENT7 box.png
  STEP8 "./check_tool|size|box.png|512|512" EXIT8 2 STDERR8 "cannot read 'box\\.png': ${_missing}")
