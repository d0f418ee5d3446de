tempus_gtest(tempus_unit_tests
  SOURCES raster_test.cpp point_set_test.cpp shadow_volume_test.cpp tile_shortcuts_test.cpp
  LIBS Tempus::tempus_core)
set(_paper_tests paper_shadows_test.cpp shading_test.cpp invariance_test.cpp scene_errors_test.cpp)
if(TARGET test_support AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/oracle_test.cpp)
  list(APPEND _paper_tests oracle_test.cpp beyond_test.cpp open_surfaces_test.cpp)
endif()
tempus_gtest(tempus_paper_tests SOURCES ${_paper_tests} LIBS Tempus::tempus_core $<TARGET_NAME_IF_EXISTS:test_support>)
