# check: the invariant checks every module may use (CHECK, DCHECK; check/include/check/check.h).
# One header, the standard library only, so it sits under every module with fpmath and fileio.
add_library(tempus_check INTERFACE)
add_library(check::check ALIAS tempus_check)
target_include_directories(tempus_check INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:include>)
# A failed check names its file from the top of the source tree (tempus/src/box_writer.cpp),
# wherever the tree was checked out.
target_compile_options(tempus_check INTERFACE
  $<BUILD_INTERFACE:-fmacro-prefix-map=${PROJECT_SOURCE_DIR}/=>)
# DCHECK is on without NDEBUG; the option turns it on in every build type (the asan preset).
if(TEMPUS_DCHECK)
  target_compile_definitions(tempus_check INTERFACE $<BUILD_INTERFACE:TEMPUS_DCHECK>)
endif()
set_property(GLOBAL APPEND PROPERTY TEMPUS_LIBRARY_TARGETS tempus_check)
set_property(GLOBAL APPEND PROPERTY TEMPUS_LIBRARY_ALIASES "check::check>tempus_check")
