# The browser page (docs/teaching.md, "The page"): the five libraries and page_module.cpp as one
# WebAssembly module run in a Web Worker, scenes/ in its virtual file system, the figures' text
# from docs/figures.md, and the static files, all in build/web/page/, a folder any static server
# can host.
set(TEMPUS_PAGE_DIR ${CMAKE_BINARY_DIR}/page)
# The module's memory grows as needed up to this fixed maximum (docs/teaching.md states it).
set(TEMPUS_PAGE_MAXIMUM_MEMORY 268435456)  # 256 MiB

add_executable(tempus_page page_module.cpp)
target_link_libraries(tempus_page PRIVATE tempus::tempus tempus::teaching grinnell::device)
target_compile_definitions(tempus_page PRIVATE TEMPUS_PAGE_MAXIMUM_MEMORY=${TEMPUS_PAGE_MAXIMUM_MEMORY})
file(GLOB_RECURSE _scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*)
target_link_options(tempus_page PRIVATE
  --bind -sMODULARIZE=1 -sEXPORT_NAME=createTempusPage -sENVIRONMENT=worker -sEXPORTED_RUNTIME_METHODS=FS
  -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=32MB -sMAXIMUM_MEMORY=${TEMPUS_PAGE_MAXIMUM_MEMORY}
  --preload-file ${PROJECT_SOURCE_DIR}/scenes@/scenes)
set_target_properties(tempus_page PROPERTIES SUFFIX .js RUNTIME_OUTPUT_DIRECTORY ${TEMPUS_PAGE_DIR}
                                             LINK_DEPENDS "${_scenes}")

# The static files, copied when they change.
set(_static index.html page.css main.js worker.js player.js)
set(_copied "")
foreach(_f IN LISTS _static)
  add_custom_command(OUTPUT ${TEMPUS_PAGE_DIR}/${_f}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${_f} ${TEMPUS_PAGE_DIR}/${_f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${_f})
  list(APPEND _copied ${TEMPUS_PAGE_DIR}/${_f})
endforeach()
# The presets' captions and explanations, read from docs/figures.md at build time.
add_custom_command(OUTPUT ${TEMPUS_PAGE_DIR}/figures.json
                   COMMAND ${NODE_JS_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/figure-notes.mjs
                           ${PROJECT_SOURCE_DIR}/docs/figures.md ${TEMPUS_PAGE_DIR}/figures.json
                   DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/figure-notes.mjs ${PROJECT_SOURCE_DIR}/docs/figures.md)
add_custom_target(tempus_page_files ALL DEPENDS ${_copied} ${TEMPUS_PAGE_DIR}/figures.json)
add_dependencies(tempus_page tempus_page_files)
