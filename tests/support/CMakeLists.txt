# Independent answers for the renderer's tests: a ray caster, shadow-face planes, and the exactly
# visible fraction of a polygonal light. They share no code with tempus: the library links only
# SurfsUp and GLM, and a test fails if any of its files includes a tempus header.
add_library(test_support STATIC
  caster_set.cpp
  convex2d.cpp
  polygon.cpp
  raycast.cpp
  shadow_planes.cpp
  solid_interior.cpp
  visible_fraction.cpp)
add_library(tests::support ALIAS test_support)
target_include_directories(test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_support PUBLIC Tempus::surfsup glm::glm)

# The library alone when only the benchmark's peer needs it (bench/embree/peer.cmake).
if(NOT TEMPUS_TESTS)
  return()
endif()
tempus_gtest(support_tests
  SOURCES convex2d_test.cpp raycast_test.cpp shadow_planes_test.cpp visible_fraction_test.cpp
  LIBS tests::support
  LABELS support)

add_test(NAME support.independent_of_tempus
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_independent.cmake)
set_tests_properties(support.independent_of_tempus PROPERTIES LABELS support)
