# What `cmake --install` puts under its prefix (README, "Install"):
#   bin/                 tempus, gmr27, surfsup, perfplot
#   share/man/man1/      a page for each program and each subcommand (man/, from help2man)
#   share/tempus/        scenes/, docs/, README.md, LICENSE (the programs find them from bin/)
#   include/, lib/       the static libraries the package exports, with their public headers
#   lib/cmake/Tempus/    TempusConfig.cmake, TempusConfigVersion.cmake, TempusTargets.cmake
# Nothing of the build tree is written into what is installed: the exported targets name their
# files relative to the prefix, and the programs find share/tempus/ relative to themselves, so
# the prefix may be moved.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The exported libraries, each as Tempus::<name> both here and in the package, so that the tests
# and a project using the package spell them the same way.
set(_package_libraries
  grinnell_protocol grinnell_device grinnell_trace surfsup_core tempus_core tempus_teaching
  fpmath fileio tempus_version tempus_check)
set_target_properties(surfsup_core PROPERTIES EXPORT_NAME surfsup)
set_target_properties(tempus_check PROPERTIES EXPORT_NAME check)
set_target_properties(tempus_version PROPERTIES EXPORT_NAME version)
foreach(_lib IN LISTS _package_libraries)
  get_target_property(_name ${_lib} EXPORT_NAME)
  if(NOT _name)
    set(_name ${_lib})
  endif()
  add_library(Tempus::${_name} ALIAS ${_lib})
  get_target_property(_dir ${_lib} SOURCE_DIR)
  install(DIRECTORY ${_dir}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
# A library built with the sanitizers needs their runtime wherever it is linked: say so to users.
if(TEMPUS_SANITIZE)
  set_property(TARGET ${_package_libraries} APPEND PROPERTY INTERFACE_LINK_OPTIONS
               $<INSTALL_INTERFACE:-fsanitize=address,undefined>)
endif()
install(TARGETS ${_package_libraries} EXPORT TempusTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
set(_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/Tempus)
install(EXPORT TempusTargets NAMESPACE Tempus:: DESTINATION ${_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/TempusConfig.cmake.in
  ${PROJECT_BINARY_DIR}/TempusConfig.cmake INSTALL_DESTINATION ${_cmake_dir})
# 0.x: a 0.2 request takes any 0.2.z, and no other minor version.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/TempusConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/TempusConfig.cmake ${PROJECT_BINARY_DIR}/TempusConfigVersion.cmake
        DESTINATION ${_cmake_dir})

# The programs, and what they read when installed.
set(TEMPUS_PROGRAMS tempus gmr27 surfsup perfplot)
install(TARGETS ${TEMPUS_PROGRAMS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes ${PROJECT_SOURCE_DIR}/docs
        DESTINATION ${CMAKE_INSTALL_DATADIR}/tempus)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/LICENSE
        DESTINATION ${CMAKE_INSTALL_DATADIR}/tempus)
