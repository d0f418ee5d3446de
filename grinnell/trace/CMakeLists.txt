# grinnell::trace: trace files of word streams with box marks (docs/gmr27.md, "Trace files").
tempus_library(grinnell_trace grinnell::trace
  src/crc32.cpp
  src/trace_reader.cpp
  src/trace_writer.cpp)
target_link_libraries(grinnell_trace PUBLIC grinnell::protocol fileio::fileio PRIVATE ZLIB::ZLIB)
