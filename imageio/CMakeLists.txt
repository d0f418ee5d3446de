# imageio: every image file the project reads or writes, in two parts (docs/architecture.md, "The
# image module"):
# - the front, the static library `imageio` the programs link: the interface of include/imageio/,
#   with no OpenImageIO in it;
# - the image module, libtempus-imageio.so: OpenImageIO behind the seam of src/codec.h, the only
#   target that links it. The front loads it with dlopen the first time an image is read or
#   written, so a program that reads and writes no image never maps OpenImageIO's 260 libraries.
# A program finds the module from its own place, through a run path relative to $ORIGIN: lib/tempus/
# of the build tree, or lib/tempus/ (under the library folder) of the prefix it is installed in.
include(GNUInstallDirs)
set(_module_file libtempus-imageio.so)
set(_module_install_dir ${CMAKE_INSTALL_LIBDIR}/tempus)
set(TEMPUS_IMAGEIO_MODULE_BUILD_DIR ${PROJECT_BINARY_DIR}/lib/tempus CACHE INTERNAL "")
# The module's folder as the installed programs see it from bin/ (e.g. ../lib/tempus).
file(RELATIVE_PATH _from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_PREFIX}/${_module_install_dir})
set(TEMPUS_IMAGEIO_MODULE_FROM_BIN ${_from_bin} CACHE INTERNAL "")

tempus_library(imageio imageio::imageio src/codec_loader.cpp src/image_io.cpp src/image_stream.cpp
  src/snapshot.cpp)
target_link_libraries(imageio PUBLIC fileio::fileio PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(imageio PRIVATE TEMPUS_IMAGEIO_MODULE="${_module_file}"
                                           TEMPUS_IMAGEIO_MODULE_DIR="${_module_install_dir}")

add_library(imageio_oiio MODULE oiio/oiio_codec.cpp oiio/oiio_stream.cpp oiio/output_proxy.cpp)
set_target_properties(imageio_oiio PROPERTIES
  PREFIX "" OUTPUT_NAME libtempus-imageio SUFFIX .so
  LIBRARY_OUTPUT_DIRECTORY ${TEMPUS_IMAGEIO_MODULE_BUILD_DIR}
  # One symbol leaves the module (codec.h); nothing of it can interpose on a program's own code.
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# The public headers for the types that cross the seam (image_io.h names fileio's OutputFile, but
# the module calls nothing of fileio: -z defs makes any such call a link error).
target_include_directories(imageio_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src
                                                $<TARGET_PROPERTY:fileio,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(imageio_oiio PRIVATE OpenImageIO::OpenImageIO)
# (clang links no sanitizer runtime into a shared object, so there its symbols would count as
# undefined: the check is left to the other builds.)
if(NOT (TEMPUS_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "Clang"))
  target_link_options(imageio_oiio PRIVATE -Wl,-z,defs)
endif()
install(TARGETS imageio_oiio LIBRARY DESTINATION ${_module_install_dir})

# tempus_link_imageio(TARGET): an executable that reads or writes images links the front, is built
# after the module, and gets the run paths that find the module from where it is.
function(tempus_link_imageio target)
  target_link_libraries(${target} PRIVATE imageio::imageio)
  add_dependencies(${target} imageio_oiio)
  get_target_property(_dir ${target} BINARY_DIR)
  file(RELATIVE_PATH _in_build ${_dir} ${TEMPUS_IMAGEIO_MODULE_BUILD_DIR})
  set_property(TARGET ${target} APPEND PROPERTY BUILD_RPATH "$ORIGIN/${_in_build}")
  set_property(TARGET ${target} APPEND PROPERTY INSTALL_RPATH "$ORIGIN/${TEMPUS_IMAGEIO_MODULE_FROM_BIN}")
endfunction()
