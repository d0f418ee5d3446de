# Google Benchmark, target 'bench': core libraries only (no OpenImageIO). Run by hand:
#   cmake --preset bench && cmake --build --preset bench && build/bench/bench/bench
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(bench ${BENCH_SOURCES})
target_link_libraries(bench PRIVATE benchmark::benchmark_main)
target_compile_definitions(bench PRIVATE TEMPUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench PRIVATE Tempus::tempus_core Tempus::grinnell_device Tempus::grinnell_protocol
                      Tempus::grinnell_trace Tempus::surfsup)
# TEMPUS beside Embree, a ray tracer (docs/performance.md, "Beside a ray tracer"): only when
# Debian's libembree-dev is installed; without it `bench` builds and runs the rest.
include(${CMAKE_CURRENT_SOURCE_DIR}/embree/peer.cmake)
if(TEMPUS_EMBREE_PEER)
  target_sources(bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/embree/embree_bench.cpp)
  target_link_libraries(bench PRIVATE tempus_embree_peer)
endif()
