# The package: every program's --version and the commit it names (docs/testing.md, "The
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

