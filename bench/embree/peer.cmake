# The ray-tracing peer of the benchmark (bench/embree/peer.h), an optional dependency of `bench`
# and of its test (tests/embree): built when Debian's libembree-dev (Embree 3) is found, left out
# with a note when it is not. Included by bench/ and tests/embree; the first defines the target.
# Sets TEMPUS_EMBREE_PEER to whether the target exists.
get_property(_tempus_embree_looked GLOBAL PROPERTY TEMPUS_EMBREE_LOOKED)
if(_tempus_embree_looked)
  if(TARGET tempus_embree_peer)
    set(TEMPUS_EMBREE_PEER ON)
  else()
    set(TEMPUS_EMBREE_PEER OFF)
  endif()
  return()
endif()
set_property(GLOBAL PROPERTY TEMPUS_EMBREE_LOOKED ON)
set(TEMPUS_EMBREE_PEER OFF)
find_package(embree 3 CONFIG QUIET GLOBAL)
if(NOT embree_FOUND)
  message(STATUS "Embree 3 not found (Debian's libembree-dev): the benchmark's ray-tracing peer "
                 "and its test are left out")
  return()
endif()
message(STATUS "Embree ${embree_VERSION}: the benchmark's ray-tracing peer is built")
# The cells the peer sets aside are those tests/support's shadow planes put on a shadow face;
# without the test suite the bench builds that library itself.
if(NOT TARGET tests::support)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_BINARY_DIR}/bench/support)
endif()
add_library(tempus_embree_peer STATIC ${CMAKE_CURRENT_LIST_DIR}/peer.cpp)
# bench/ for the scenes the benchmarks and the peer's test share (bench_scenes.h).
target_include_directories(tempus_embree_peer PUBLIC ${CMAKE_CURRENT_LIST_DIR} ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(tempus_embree_peer PUBLIC embree Tempus::tempus_core tests::support)
set(TEMPUS_EMBREE_PEER ON)
