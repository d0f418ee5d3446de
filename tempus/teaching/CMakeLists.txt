# tempus_teaching: what the programs and the browser page add to the renderer for teaching
# (docs/teaching.md): the paper's operations counted per box and the VAX-11/780 model over them,
# the boxes' pace, drawings on the overlay plane as words, the false-colour views and the shadow
# volumes' wireframe. It sits on the renderer (tempus_core) and the device's protocol, never on
# the device, a presenter or image I/O, so the page runs it too; tempus_core never uses it.
file(GLOB TEMPUS_TEACHING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
tempus_library(tempus_teaching tempus::teaching ${TEMPUS_TEACHING_SOURCES})
target_link_libraries(tempus_teaching PUBLIC tempus::tempus surfsup::surfsup grinnell::protocol)
