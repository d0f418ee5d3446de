# The paper's figures: the scenes in scenes/ checked against geometry (in memory, from their cell
# records) and the zoomed views checked through the device model and a trace (in memory, from the
# words and the video).
tempus_gtest(figure_tests SOURCES figure_geometry_test.cpp LIBS Tempus::tempus_core LABELS figures)
tempus_gtest(figure_zoom_tests SOURCES figure_zoom_test.cpp
             LIBS Tempus::tempus_core Tempus::grinnell_device Tempus::grinnell_trace LABELS figures)
