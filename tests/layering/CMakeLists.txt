# The layering test: fails when a module includes upward, a library other than the image module
# (imageio_oiio) links OpenImageIO, or fileio (the one writer, at the bottom) or check (the
# invariant checks, under everything) includes or links anything of the project. The link graph is
# written at generate time from the targets' own properties.
get_property(_libs GLOBAL PROPERTY TEMPUS_LIBRARY_TARGETS)
get_property(_aliases GLOBAL PROPERTY TEMPUS_LIBRARY_ALIASES)
set(_graph "")
foreach(_a IN LISTS _aliases)
  string(APPEND _graph "alias ${_a}\n")
endforeach()
# The image module is no tempus_library (it is a shared object the front loads) but is checked too.
foreach(_t IN LISTS _libs imageio_oiio)
  string(APPEND _graph "${_t}=$<TARGET_PROPERTY:${_t},LINK_LIBRARIES>;$<TARGET_PROPERTY:${_t},INTERFACE_LINK_LIBRARIES>\n")
endforeach()
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/link_graph.txt CONTENT "${_graph}")
add_test(NAME layering.includes_and_links
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DLINK_GRAPH=${CMAKE_CURRENT_BINARY_DIR}/link_graph.txt
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
# The checker must itself catch a violation: run it on a planted tree.
add_test(NAME layering.detects_violations
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/planted
          -DLINK_GRAPH=${CMAKE_CURRENT_SOURCE_DIR}/planted/link_graph.txt -DEXPECT_VIOLATIONS=12
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
