# grinnell::link: the framed link to a device server over a UNIX stream socket (POSIX sockets
# only): the message format, the host's LinkSink and the server loop (docs/live.md).
tempus_library(grinnell_link grinnell::link
  src/device_server.cpp
  src/link_format.cpp
  src/link_sink.cpp
  src/server_clock.cpp
  src/socket_io.cpp)
target_link_libraries(grinnell_link PUBLIC grinnell::device)
