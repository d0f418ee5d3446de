# TEMPUS: the renderer. Depends on SurfsUp and on the device's protocol only (for the box writer);
# never on the device itself, a presenter or image I/O.
file(GLOB TEMPUS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
tempus_library(tempus_core tempus::tempus ${TEMPUS_SOURCES})
target_link_libraries(tempus_core PUBLIC surfsup::surfsup check::check Threads::Threads PRIVATE fpmath::fpmath)
# The shadow pass's loops over a row of cells (a face's levels, the union's bit counts) are work
# that GCC vectorizes at -O2 only with its dynamic cost model; the values are the same either way,
# and no floating-point reduction is reordered without -fassociative-math.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(src/shadows.cpp PROPERTIES COMPILE_OPTIONS -fvect-cost-model=dynamic)
endif()
target_link_libraries(tempus_core PUBLIC grinnell::protocol)

# The teaching code over the renderer, which the programs and the browser page link.
add_subdirectory(teaching)

if(NOT TEMPUS_WEB)
  file(GLOB TEMPUS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
  add_executable(tempus ${TEMPUS_APP_SOURCES})
  target_link_libraries(tempus PRIVATE tempus::version tempus::tempus tempus::teaching fileio::fileio cli::cli cmdline::cmdline CLI11::CLI11 tempus::cli_numbers)
  tempus_link_imageio(tempus)
  # The installed data (scenes, docs) relative to the installed program (installed_data.h).
  include(GNUInstallDirs)
  file(RELATIVE_PATH _data_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/tempus)
  target_compile_definitions(tempus PRIVATE TEMPUS_DATA_FROM_BIN="${_data_from_bin}")
  target_compile_definitions(tempus PRIVATE TEMPUS_VERSION="${PROJECT_VERSION}")
  target_link_libraries(tempus PRIVATE grinnell::device grinnell::trace grinnell::link)
  if(TEMPUS_WINDOW)
    target_link_libraries(tempus PRIVATE grinnell::window)
  endif()
endif()
