# The teaching features (docs/teaching.md): operation counts and the VAX-11/780 model, the pace,
# overlay words, wireframes, false-colour views and the cursor pick, in memory (teaching_tests);
# and the programs as subprocesses, one CTest entry each: the arrival frames, the GIF, outlines,
# views and volumes through the device, pacing, errors, tempus reproduce and the gallery's images,
# and the window under the tests' own Xvfb when there is one.
tempus_gtest(teaching_tests
  SOURCES stats_model_test.cpp pace_test.cpp overlay_test.cpp views_test.cpp cursor_pick_test.cpp
          ${PROJECT_SOURCE_DIR}/tempus/app/cursor_inspect.cpp
  LIBS Tempus::tempus_teaching Tempus::tempus_core Tempus::grinnell_device LABELS teaching)
target_include_directories(teaching_tests PRIVATE ${PROJECT_SOURCE_DIR}/tempus/app)

add_executable(teaching_check teaching_check.cpp)
tempus_link_imageio(teaching_check)

set(_scene ${CMAKE_CURRENT_SOURCE_DIR}/scenes/fig00.surf)
set(_work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(T $<TARGET_FILE:tempus>)
set(G $<TARGET_FILE:gmr27>)
set(C $<TARGET_FILE:check_tool>)
set(K $<TARGET_FILE:teaching_check>)
set(_r "${T}|render|${_scene}|--quiet")

# teaching_test(NAME STEP1 "prog|args" [EXIT1 n] [STDERR1 re] ...): the box writer's run_steps.cmake.
function(teaching_test name)
  steps_test(teaching "teaching" ${name} ${ARGN})
endfunction()

# The arrival: frame k differs from frame k - 1 only inside box k of the order.
teaching_test(frames_rows_outlines
  STEP1 "${_r}|-o|a.png|--outlines|--frames|f"
  STEP2 "${K}|arrival|f|128|96|32|rows" STDOUT2 "12 frames"
  STEP3 "${C}|same|a.png|f/frame-0011.png")
teaching_test(frames_serpentine
  STEP1 "${_r}|-o|a.png|--order|serpentine|--frames|f"
  STEP2 "${K}|arrival|f|128|96|32|serpentine")
teaching_test(frames_centre_out_two_threads
  STEP1 "${_r}|-o|a.png|--order|centre-out|--threads|2|--frames|f|--box|16|--outlines"
  STEP2 "${K}|arrival|f|128|96|16|centre-out" STDOUT2 "48 frames")
teaching_test(gif
  STEP1 "${_r}|-o|a.png|--gif|a.gif|--outlines"
  STEP2 "${K}|gif|a.gif|128|96|13" STDOUT2 "looping")

# Outlines and numbers, and the wireframes: white on the overlay, in the trace too.
teaching_test(outlines_are_overlay_white
  STEP1 "${_r}|-o|a.png|--outlines"
  STEP2 "${_r}|-o|b.png"
  STEP3 "${K}|overlay|a.png|b.png|32")
teaching_test(outlines_replay_from_the_trace
  STEP1 "${_r}|-o|a.png|--outlines|--trace|t.gmr|--order|bottom-up"
  STEP2 "${G}|replay|t.gmr|-o|b.png"
  STEP3 "${C}|same|a.png|b.png"
  STEP4 "${G}|disasm|t.gmr" STDOUT4 "WAC")
teaching_test(volumes_wireframe
  STEP1 "${_r}|-o|a.png|--volumes|block:lamp:0"
  STEP2 "${_r}|-o|b.png"
  STEP3 "${K}|whiteonly|a.png|b.png")

# The false-colour views against the records, through the device in both configurations.
teaching_test(view_regions
  STEP1 "${_r}|-o|v.png|--view|regions|--records|r.exr"
  STEP2 "${K}|regions|v.png|r.exr|8" STDOUT2 "4 regions")
# The legend: listed on stdout always, drawn into the file only with --legend (and then only
# inside its rectangle at the top-left: 2..128 x 2..49 for the four lines of regions).
teaching_test(view_legend
  STEP1 "${_r}|-o|v.png|--view|regions"
  STDOUT1 "legend of --view regions:.*index +0 +colour 240 230 190 +LIT .DL 0..*index +2 +colour +40 +50 140 +UMBRA .DL 8..*index +255 +colour +0 +0 +0 +NOTHING"
  STEP2 "${_r}|-o|l.png|--view|regions|--legend"
  STEP3 "${K}|within|v.png|l.png|2|2|128|49"
  STEP4 "${_r}|-o|m.png|--view|regions:lamp|--legend|--config|maryland"
  STEP5 "${_r}|-o|n.png|--view|regions:lamp|--config|maryland"
  STEP6 "${K}|within|n.png|m.png|2|2|128|49"
  STEP7 "${_r}|-o|x.png|--legend" EXIT7 2 STDERR7 "--legend needs --view")
# The legend over the box outlines: inside its rectangle (2..105 x 2..49, for labels of at most 12
# characters) a file with --outlines is the same as one without (the outlines and numbers are
# cleared under the legend); outside it they differ (the outlines), and the legend changed nothing
# outside its rectangle.
teaching_test(view_legend_outlines
  STEP1 "${_r}|-o|l.png|--view|regions|--legend"
  STEP2 "${_r}|-o|ol.png|--view|regions|--legend|--outlines"
  STEP3 "${K}|outside|ol.png|l.png|2|2|105|49"
  STEP4 "${_r}|-o|o.png|--view|regions|--outlines"
  STEP5 "${K}|within|o.png|ol.png|2|2|128|49")
teaching_test(view_regions_maryland
  STEP1 "${_r}|-o|v.png|--view|regions:lamp|--records|r.exr|--config|maryland"
  STEP2 "${K}|regions|v.png|r.exr|8")
teaching_test(view_darkness
  STEP1 "${_r}|-o|v.png|--view|darkness:lamp|--records|r.exr"
  STEP2 "${K}|levels|v.png|r.exr|light0.dl" STDOUT2 "9 levels")
teaching_test(view_objects
  STEP1 "${_r}|-o|v.png|--view|objects|--records|r.exr"
  STEP2 "${K}|levels|v.png|r.exr|object" STDOUT2 "2 levels")
teaching_test(view_flags_replay
  STEP1 "${_r}|-o|v.png|--view|flags:block:lamp:3|--trace|t.gmr"
  STEP2 "${G}|replay|t.gmr|-o|w.png"
  STEP3 "${C}|same|v.png|w.png")

# Pacing.
teaching_test(pace_vax
  STEP1 "${_r}|-o|a.png|--pace|vax:0.00001"
  STDERR1 "VAX-11/780 model: .* for 12 boxes \\(set-up .*, tiling .*, shadows .*, shading .*, display .*\\)"
  STEP2 "${_r}|-o|b.png|--pace|0.001"
  STEP3 "${C}|same|a.png|b.png")

# Bad input (exit 2) and the environment (exit 1), no file left.
teaching_test(errors
  STEP1 "${_r}|-o|a.png|--pace|fast" EXIT1 2 STDERR1 "--pace 'fast': expected seconds per box"
  ABSENT1 "${_work}/errors/a.png"
  STEP2 "${_r}|-o|a.png|--view|shade" EXIT2 2 STDERR2 "--view 'shade': expected objects, darkness"
  STEP3 "${_r}|-o|a.png|--volumes|wall" EXIT3 2 STDERR3 "no object 'wall': the scene's objects are 'floor', 'block'"
  STEP4 "${_r}|-o|a.png|--view|flags:floor" EXIT4 2 STDERR4 "object 'floor' casts no shadow"
  STEP5 "${_r}|-o|a.png|--inspect" EXIT5 2 STDERR5 "--inspect needs --window"
  STEP6 "${_r}|-o|a.png|--gif|a.gif|--box|4" EXIT6 2 STDERR6 "--gif keeps at most 256 boxes and this frame has 768"
  ABSENT6 "${_work}/errors/a.gif")
teaching_test(errors_device
  STEP1 "${_r}|-o|a.png|--size|600x40|--outlines" EXIT1 2 STDERR1 "need the device"
  ABSENT1 "${_work}/errors_device/a.png"
  STEP2 "${_r}|-o|a.png|--frames|/proc/no-such-dir/f" EXIT2 1 STDERR2 "cannot make the frames directory"
  STEP3 "${_r}|-o|a.png|--view|darkness|--unpacker" EXIT3 2 STDERR3 "no --unpacker"
  STEP4 "${T}|reproduce|--scenes|${_work}|--no-window|--out|o" EXIT4 2 STDERR4 "no figure scenes"
  STEP5 "${T}|render|--help" STDOUT5 "--pace.*--outlines.*--frames.*--gif.*--view.*--volumes.*--inspect"
  STEP6 "${T}|reproduce|--help" STDOUT6 "--out.*--no-window.*--pace")

# tempus reproduce on the test scene; and the gallery: every figure equals docs/figures.
teaching_test(reproduce
  STEP1 "${T}|reproduce|--no-window|--scenes|${CMAKE_CURRENT_SOURCE_DIR}/scenes|--out|o"
  STDOUT1 "wrote o/fig00.png  128x96, 12 boxes; VAX-11/780 model: .*wrote o/contact-sheet.png  512x512, 1 figures"
  STEP2 "${_r}|-o|a.png"
  STEP3 "${C}|same|a.png|o/fig00.png"
  STEP4 "${C}|size|o/contact-sheet.png|512|512")
add_test(NAME teaching.gallery_matches_the_program
         COMMAND ${CMAKE_COMMAND} -DTEMPUS=${T} -DCHECK=${C} -DSCENES=${PROJECT_SOURCE_DIR}/scenes
                 -DGALLERY=${PROJECT_SOURCE_DIR}/docs/figures -DWORK=${_work}/gallery
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/gallery.cmake)
set_tests_properties(teaching.gallery_matches_the_program PROPERTIES LABELS "teaching;figures")

# The window, under the tests' own X server.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN AND TEMPUS_WINDOW)
  set(X "${XVFB_RUN}|-a")
  teaching_test(window_reproduce
    STEP1 "${X}|${T}|reproduce|--scenes|${CMAKE_CURRENT_SOURCE_DIR}/scenes|--out|o|--outlines|--hold|0|--pace|0.001"
    STDOUT1 "showing each figure in the window.*wrote o/fig00.png"
    STEP2 "${_r}|-o|a.png|--outlines"
    STEP3 "${C}|same|a.png|o/fig00.png")
  teaching_test(window_render_paced_outlines
    STEP1 "${X}|${T}|render|${_scene}|--quiet|-o|a.png|--window|--hold|0|--outlines|--pace|0.001|--trace|t.gmr"
    STEP2 "${X}|${G}|replay|t.gmr|--window|--hold|0|--screenshot|s.png"
    STEP3 "${K}|corner|s.png|a.png"
    STEP4 "${G}|replay|t.gmr|-o|b.png"
    STEP5 "${C}|same|a.png|b.png")
  # Mesa leaks a little inside the driver: no LeakSanitizer leak check for the window cases.
  set_tests_properties(teaching.window_reproduce teaching.window_render_paced_outlines
                       PROPERTIES ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)
endif()
