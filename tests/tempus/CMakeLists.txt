tempus_gtest(tempus_unit_tests
  SOURCES raster_test.cpp point_set_test.cpp shadow_volume_test.cpp tile_shortcuts_test.cpp
          shadow_face_test.cpp
  LIBS Tempus::tempus_core)
tempus_gtest(tempus_paper_tests
  SOURCES paper_shadows_test.cpp shading_test.cpp invariance_test.cpp scene_errors_test.cpp
          oracle_test.cpp beyond_test.cpp open_surfaces_test.cpp
  LIBS Tempus::tempus_core tests::support)
