# The browser page's dependencies under emscripten (TEMPUS_WEB). The toolchain looks for packages
# in its own sysroot only, and the one library the page's sources need is GLM, which is headers:
# Debian's /usr/include/glm is exposed through a folder that holds nothing else, because adding
# /usr/include itself would put the host's C library headers before emscripten's.
find_path(TEMPUS_GLM_INCLUDE glm/glm.hpp PATHS /usr/include NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)
if(NOT TEMPUS_GLM_INCLUDE)
  message(FATAL_ERROR "GLM not found: apt-get install libglm-dev")
endif()
set(_glm_only ${CMAKE_BINARY_DIR}/glm-include)
file(MAKE_DIRECTORY ${_glm_only})
file(CREATE_LINK ${TEMPUS_GLM_INCLUDE}/glm ${_glm_only}/glm SYMBOLIC)
add_library(glm::glm INTERFACE IMPORTED)
set_target_properties(glm::glm PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${_glm_only})

# The page renders on one thread (RenderOptions::threads = 1 starts no helper), and a module
# built with threads would need a cross-origin-isolated server; so Threads::Threads is empty.
add_library(Threads::Threads INTERFACE IMPORTED)
