# The Grinnell GMR-27: the wire format (protocol), the emulated device, trace files, the link to a
# device server, the window presenter and the gmr27 program. The protocol depends on the standard
# library only; the device on the protocol only; traces on the protocol; the link on the device
# and POSIX sockets; the window on the device, GLFW and OpenGL (only with TEMPUS_WINDOW); the
# program wires them to image files. The browser page (TEMPUS_WEB) takes the protocol and the
# device only.
set(_subs protocol device)
if(NOT TEMPUS_WEB)
  list(APPEND _subs trace link)
endif()
foreach(_sub IN LISTS _subs)
  add_subdirectory(${_sub})
endforeach()
if(TEMPUS_WINDOW)
  add_subdirectory(window)
endif()
if(NOT TEMPUS_WEB)
  add_subdirectory(app)
endif()
