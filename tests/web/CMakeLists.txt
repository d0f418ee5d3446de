# The browser page in headless Chromium (web/test/cases.mjs): the page built by the 'web' preset
# into build/web/page, the native programs for the reference pictures and traces. scripts/test
# builds the page before CTest runs; web.build only checks it is up to date (and builds it when
# these tests are run alone).
if(NOT TEMPUS_WEB_TESTS)
  return()
endif()
find_program(TEMPUS_NODE node REQUIRED)
set(_page ${PROJECT_SOURCE_DIR}/build/web/page)
add_test(NAME web.build COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=/usr/share/nodejs
         sh -c "${CMAKE_COMMAND} --preset web >/dev/null && ${CMAKE_COMMAND} --build --preset web"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(web.build PROPERTIES FIXTURES_SETUP web_page TIMEOUT 1800 LABELS web)

function(web_test name)
  add_test(NAME web.${name} COMMAND ${TEMPUS_NODE} ${PROJECT_SOURCE_DIR}/web/test/cases.mjs ${ARGN})
  set_tests_properties(web.${name} PROPERTIES FIXTURES_REQUIRED web_page LABELS web ENVIRONMENT
    "TEMPUS_PAGE_DIR=${_page};TEMPUS_PROGRAM=$<TARGET_FILE:tempus>;GMR27_PROGRAM=$<TARGET_FILE:gmr27>;SURFSUP_PROGRAM=$<TARGET_FILE:surfsup>;TEMPUS_SOURCE_DIR=${PROJECT_SOURCE_DIR};TEMPUS_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work/${name}")
endfunction()
web_test(pixels.fig07 pixels fig07)
web_test(pixels.fig15 pixels fig15)
web_test(pixels.fig15_stratified_64_box32 pixels fig15 points=64,sampling=stratified,box=32)
# Figure 9: the zoom/pan card's words after the last box; the workstation: rotations, primitives
# and the specular term's powers, every one through fpmath.
web_test(pixels.fig09 pixels fig09)
web_test(pixels.workstation pixels workstation)
foreach(_order rows bottom-up serpentine columns centre-out)
  web_test(order.${_order} order ${_order})
endforeach()
web_test(pause_step_restart pause)
web_test(fig15_union_1024_memory union1024)
web_test(obj_import_error obj)
web_test(screenshot_golden screenshot)
# One page load: the knobs (n, sampling, fusion), the records of lit, penumbra and umbra cells of
# Figures 7 and 15, the words panel, the VAX model, the page's own scene with an error, a view and
# one point source's shadow volumes.
web_test(knobs_records_words_own_scene knobs)
