# cmake -DHELP2MAN=... -DPROGRAM=path -DNAME=tempus [-DSUB=render] -DOUT=dir/tempus-render.1
#       -DWORK=dir -P make_man_page.cmake
# One man page from the program's own --help and --version (help2man), so that the pages say
# what the programs do. A subcommand's page (tempus-render.1) is made through a small wrapper
# named for it: its --help is `tempus render --help`, its --version the program's, and its
# one-line description the subcommand's line in `tempus --help`.
cmake_minimum_required(VERSION 3.25)
file(MAKE_DIRECTORY "${WORK}")
get_filename_component(out_dir "${OUT}" DIRECTORY)
file(MAKE_DIRECTORY "${out_dir}")
execute_process(COMMAND "${PROGRAM}" --help OUTPUT_VARIABLE help RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} --help exited ${code}")
endif()
string(REPLACE "\n" ";" lines "${help}")
if(SUB)
  set(page "${NAME}-${SUB}")
  set(description "")
  set(in_list FALSE)
  foreach(line IN LISTS lines)
    if(line MATCHES "^Subcommands:")
      set(in_list TRUE)
    elseif(in_list AND line MATCHES "^  ${SUB}  +(.+)$")
      set(description "${CMAKE_MATCH_1}")
    endif()
  endforeach()
  if(description STREQUAL "")
    message(FATAL_ERROR "'${NAME} --help' lists no subcommand '${SUB}'")
  endif()
  set(wrapper "${WORK}/${page}")
  file(WRITE "${wrapper}"
    "#!/bin/sh\n"
    "if [ \"$1\" = --version ]; then \"${PROGRAM}\" --version | sed '1s/^${NAME} /${page} /'; exit; fi\n"
    "exec \"${PROGRAM}\" ${SUB} \"$@\"\n")
  file(CHMOD "${wrapper}" PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
       WORLD_READ WORLD_EXECUTE)
  set(run "${wrapper}")
else()
  set(page "${NAME}")
  # The first sentence of the program's description, after "NAME: ".
  list(GET lines 0 description)
  string(REGEX REPLACE "^${NAME}: " "" description "${description}")
  string(REGEX REPLACE "\\. .*$" "" description "${description}")
  string(REGEX REPLACE "\\.$" "" description "${description}")
  set(run "${PROGRAM}")
endif()
# help2man's NAME line is "page - description"; its lower-case start reads as man pages do.
string(SUBSTRING "${description}" 0 1 first)
string(TOLOWER "${first}" first)
string(SUBSTRING "${description}" 1 -1 rest)
execute_process(COMMAND "${HELP2MAN}" --no-info --section=1 "--name=${first}${rest}"
                        "--include=${CMAKE_CURRENT_LIST_DIR}/man-see-also.h2m"
                        "--output=${OUT}.tmp" "${run}"
                RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  file(REMOVE "${OUT}.tmp")
  message(FATAL_ERROR "help2man failed for ${page}: ${err}")
endif()
file(RENAME "${OUT}.tmp" "${OUT}")
