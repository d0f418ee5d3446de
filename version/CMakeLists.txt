# tempus_version: the project's version and the commit of the source tree (TEMPUS_COMMIT, from
# cmake/TempusCommit.cmake), for every program's --version, the man pages and any file that
# records what made it. Standard library only.
configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
tempus_library(tempus_version tempus::version ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
