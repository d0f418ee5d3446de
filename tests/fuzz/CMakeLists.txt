# libFuzzer targets (preset 'fuzz', clang): one executable per fuzz_*.cpp. Run with scripts/fuzz.
file(GLOB FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(_src IN LISTS FUZZ_SOURCES)
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_compile_options(${_name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${_name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${_name} PRIVATE Tempus::tempus_core Tempus::grinnell_device Tempus::grinnell_protocol
                        Tempus::grinnell_trace Tempus::surfsup perfplot::core)
endforeach()
# The project's libraries need libFuzzer's coverage instrumentation (and the same sanitizers)
# too, or the fuzzers are blind inside the code they are meant to explore.
get_property(_fuzz_libs GLOBAL PROPERTY TEMPUS_LIBRARY_TARGETS)
foreach(_lib IN LISTS _fuzz_libs)
  # A header-only library (check) has no code of its own to instrument.
  get_target_property(_type ${_lib} TYPE)
  if(NOT _type STREQUAL "INTERFACE_LIBRARY")
    target_compile_options(${_lib} PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  endif()
endforeach()
