# The one image-I/O module: the only library target that links OpenImageIO.
tempus_library(imageio imageio::imageio src/image_io.cpp src/image_stream.cpp src/output_proxy.cpp
  src/snapshot.cpp)
target_link_libraries(imageio PUBLIC fileio::fileio)
target_link_libraries(imageio PRIVATE OpenImageIO::OpenImageIO)
