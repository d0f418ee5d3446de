# SurfsUp: polyhedra, the symbol table, data files, validation. Depends on GLM and fpmath only (and
# tinyobjloader for OBJ import, in its double-precision build so coordinates keep every digit).
file(GLOB SURFSUP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
tempus_library(surfsup_core surfsup::surfsup ${SURFSUP_SOURCES})
target_link_libraries(surfsup_core PUBLIC glm::glm PRIVATE fpmath::fpmath)
if(TEMPUS_OBJ_IMPORT)
  target_link_libraries(surfsup_core PRIVATE tinyobjloader::tinyobjloader_double)
  target_compile_definitions(surfsup_core PRIVATE SURFSUP_OBJ_IMPORT=1)
endif()

if(NOT TEMPUS_WEB)
  add_executable(surfsup app/main.cpp)
  target_link_libraries(surfsup PRIVATE tempus::version surfsup::surfsup fileio::fileio cli::cli cmdline::cmdline CLI11::CLI11)
endif()
