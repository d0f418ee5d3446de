# Frames larger than the device: they bypass it and stream to their files box by box. Each test
# is one CTest entry driven by tests/programs/run_steps.cmake; images compare by decoded pixels.
add_executable(records_check records_check.cpp)
tempus_link_imageio(records_check)

set(T $<TARGET_FILE:tempus>)
set(C $<TARGET_FILE:check_tool>)
set(S ${CMAKE_CURRENT_SOURCE_DIR}/scene.surf)
set(RUN ${PROJECT_SOURCE_DIR}/tests/programs/run_steps.cmake)
# Bands of rows (PNG), tiles (TIFF, box 64) and bands again (TIFF, box 8: not a tile size TIFF
# takes) give the same pixels, with any thread count.
add_test(NAME scale.streamed_formats_agree
  COMMAND ${CMAKE_COMMAND} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/formats
    "-DSTEP1=${T}|render|${S}|-o|a.png|--quiet|--threads|1" "-DSTDERR1=bypasses the device"
    "-DSTEP2=${T}|render|${S}|-o|b.tif|--quiet|--threads|2"
    "-DSTEP3=${T}|render|${S}|-o|c.tif|--box|8|--quiet"
    "-DSTEP4=${C}|same|a.png|b.tif" "-DSTEP5=${C}|same|a.png|c.tif"
    -P ${RUN})
add_test(NAME scale.streamed_records
  COMMAND ${CMAKE_COMMAND} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/records
    "-DSTEP1=${T}|render|${S}|-o|a.png|--records|r.exr|--quiet"
    "-DSTEP2=$<TARGET_FILE:records_check>|r.exr|640|520|1"
    -P ${RUN})
# An unwritable output fails at once and leaves nothing.
add_test(NAME scale.unwritable_output
  COMMAND ${CMAKE_COMMAND} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/unwritable
    "-DSTEP1=${T}|render|${S}|-o|no/such/dir/a.png|--quiet" -DEXIT1=1 "-DSTDERR1=cannot write"
    -P ${RUN})
