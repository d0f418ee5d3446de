# The man pages: one for each program and each of its subcommands, made at build time by
# help2man from the programs just built (cmake/make_man_page.cmake), into man/man1/ of the build
# folder, and installed to share/man/man1/. A subcommand missing here is caught by the test
# package.man_pages, which reads each program's list from its --help.
find_program(HELP2MAN_EXECUTABLE help2man)
if(NOT HELP2MAN_EXECUTABLE)
  message(FATAL_ERROR "help2man not found: apt-get install help2man (scripts/deps.sh installs it)")
endif()
set(TEMPUS_MAN_DIR ${PROJECT_BINARY_DIR}/man/man1)
set(_man_tempus render reproduce points inspect)
set(_man_gmr27 run asm disasm replay serve send)
set(_man_surfsup check format)
set(_man_perfplot "")
set(_pages "")
foreach(_prog IN LISTS TEMPUS_PROGRAMS)
  foreach(_sub "" ${_man_${_prog}})
    if(_sub)
      set(_page ${_prog}-${_sub})
    else()
      set(_page ${_prog})
    endif()
    add_custom_command(OUTPUT ${TEMPUS_MAN_DIR}/${_page}.1
      COMMAND ${CMAKE_COMMAND} -DHELP2MAN=${HELP2MAN_EXECUTABLE} -DPROGRAM=$<TARGET_FILE:${_prog}>
              -DNAME=${_prog} -DSUB=${_sub} -DOUT=${TEMPUS_MAN_DIR}/${_page}.1
              -DWORK=${PROJECT_BINARY_DIR}/man/wrappers
              -P ${PROJECT_SOURCE_DIR}/cmake/make_man_page.cmake
      DEPENDS ${_prog} ${PROJECT_SOURCE_DIR}/cmake/make_man_page.cmake
              ${PROJECT_SOURCE_DIR}/cmake/man-see-also.h2m
      COMMENT "Man page ${_page}.1" VERBATIM)
    list(APPEND _pages ${TEMPUS_MAN_DIR}/${_page}.1)
  endforeach()
endforeach()
add_custom_target(man_pages ALL DEPENDS ${_pages})
install(FILES ${_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
