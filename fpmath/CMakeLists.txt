# fpmath: the elementary functions the pipeline calls (sin, cos, tan, atan2, log, pow), computed
# with the same bits on every platform, so the programs (glibc) and the browser page
# (emscripten's musl) make the same pictures. Standard library only; the bottom of the modules.
tempus_library(fpmath fpmath::fpmath src/double_double.cpp src/elementary.cpp)
