# Flags every target of the project shares.
#
# -ffp-contract=off: no fused multiply-add contraction, so a floating-point expression gives the
# same bits at every optimisation level and on every -march. -ffast-math is never used.
add_compile_options(-ffp-contract=off -fno-fast-math)
if(TEMPUS_MARCH)
  add_compile_options(-march=${TEMPUS_MARCH})
endif()
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(TEMPUS_WERROR)
  add_compile_options(-Werror)
endif()
if(TEMPUS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# tempus_library(NAME ALIAS SOURCES...): a static library with public headers in include/.
function(tempus_library name alias)
  add_library(${name} STATIC ${ARGN})
  add_library(${alias} ALIAS ${name})
  # The headers from include/ here, or from the installed package's include/ (cmake/TempusPackage.cmake).
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:include>
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  set_property(GLOBAL APPEND PROPERTY TEMPUS_LIBRARY_TARGETS ${name})
  set_property(GLOBAL APPEND PROPERTY TEMPUS_LIBRARY_ALIASES "${alias}>${name}")
endfunction()
