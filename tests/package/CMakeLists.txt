# The package: every program's --version, the commit it names, and (below) the install, the
# man pages and a project built against the installed CMake package (docs/testing.md, "The
# package").

# --version: the version and the commit the build was configured from, exit 0, on standard output.
set(_version_line "${PROJECT_VERSION}")
if(TEMPUS_COMMIT)
  string(APPEND _version_line " (${TEMPUS_COMMIT})")
endif()
string(REPLACE "." "\\." _version_re "${_version_line}")
string(REPLACE "(" "\\(" _version_re "${_version_re}")
string(REPLACE ")" "\\)" _version_re "${_version_re}")
foreach(_prog tempus gmr27 surfsup perfplot)
  steps_test(package "" version_${_prog}
    STEP1 "$<TARGET_FILE:${_prog}>|--version" STDOUT1 "^${_prog} ${_version_re}\n$")
endforeach()

add_test(NAME package.commit_named_or_none
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/commit_named_or_none
          -P ${CMAKE_CURRENT_SOURCE_DIR}/commit_without_git.cmake)
set_tests_properties(package.commit_named_or_none PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")

# The install, moved: a temporary prefix, then renamed (install_prefix.cmake), for the tests below.
set(_prefix ${CMAKE_CURRENT_BINARY_DIR}/work/install/moved)
add_test(NAME package.install_moved
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/install
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_prefix.cmake)
set_tests_properties(package.install_moved PROPERTIES FIXTURES_SETUP package_prefix)

# The installed tempus finds its scenes from where it is: run from a folder with no scenes/.
steps_test(package "" installed_reproduce
  STEP1 "${_prefix}/bin/tempus|reproduce|--no-window|--threads|2|--out|figures"
  STDOUT1 "wrote figures/contact-sheet.png")
set_tests_properties(package.installed_reproduce PROPERTIES FIXTURES_REQUIRED package_prefix)

# A project of its own against the moved prefix: the same bytes as tempus render.
add_test(NAME package.consumer_same_bytes
  COMMAND ${CMAKE_COMMAND} -DPREFIX=${_prefix} -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DTEMPUS=$<TARGET_FILE:tempus> -DCXX=${CMAKE_CXX_COMPILER}
          -DSCENE=${PROJECT_SOURCE_DIR}/tests/programs/scenes/colour_room.surf
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/consumer
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_same_bytes.cmake)
set_tests_properties(package.consumer_same_bytes PROPERTIES FIXTURES_REQUIRED package_prefix)

# The man pages, read with man-db's man (installed here where it is missing).
add_test(NAME package.man_db
  COMMAND bash -c "source scripts/deps.sh && tempus_install_deps man-db groff-base"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(package.man_db PROPERTIES FIXTURES_SETUP package_man)
add_test(NAME package.man_pages
  COMMAND ${CMAKE_COMMAND} -DPREFIX=${_prefix} -DVERSION=${PROJECT_VERSION}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/man_pages.cmake)
set_tests_properties(package.man_pages PROPERTIES FIXTURES_REQUIRED "package_prefix;package_man")
