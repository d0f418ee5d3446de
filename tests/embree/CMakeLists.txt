# The benchmark's ray-tracing peer against TEMPUS (bench/embree/peer.h): only when Debian's
# libembree-dev is found, as for the benchmark itself.
include(${PROJECT_SOURCE_DIR}/bench/embree/peer.cmake)
if(TEMPUS_EMBREE_PEER)
  tempus_gtest(embree_peer_tests SOURCES peer_test.cpp LIBS tempus_embree_peer LABELS embree)
endif()
