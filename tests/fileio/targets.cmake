# Targets that are not plain new files: devices and FIFOs of the test's own (never the system's
# /dev), symlinks planted at the temporary names the programs used to write through, outputs
# that name one of the run's inputs, hard links, symlinks and a file of another user.

# A character device (null, c 1 3) as the trace: written through, still a device afterwards.
fileio_test(trace_to_a_device
  STEP1 "${F}|device|null|1|3"
  STEP2 "${R}|-o|a.png|--trace|null"
  STEP3 "${F}|kind|null|char"
  STEP4 "${C}|size|a.png|128|96")
# A full device (c 1 7): exit 1 naming it, and it stays a device.
fileio_test(words_to_a_full_device
  STEP1 "${F}|device|full|1|7"
  STEP2 "${G}|asm|${_scripts}/boxes.gws|-o|full" EXIT2 1 STDERR2 "gmr27: cannot write 'full': No space left on device"
  STEP3 "${F}|kind|full|char"
  STEP4 "${R}|-o|a.png|--trace|full" EXIT4 1 STDERR4 "cannot write 'full': No space left on device"
  ABSENT4 "${_work}/words_to_a_full_device/a.png")
# FIFOs as the trace and as the image: the bytes that come out are the trace and the picture.
fileio_test(trace_and_image_to_fifos
  STEP1 "${F}|fifo|t.fifo|t.gmr|${R}|-o|a.png|--trace|t.fifo"
  STEP2 "${F}|kind|t.fifo|fifo"
  STEP3 "${G}|replay|t.gmr|-o|b.png"
  STEP4 "${C}|same|a.png|b.png"
  STEP5 "${F}|fifo|p.png|copy.png|${R}|-o|p.png"
  STEP6 "${C}|same|a.png|copy.png")

# Symlinks planted at the names the old writers used, pointing at a file that must survive:
# gmr27 asm's "out.bin.partial" and imageio's ".pic.tmp<PID>.png" (fileio_check plant puts the
# program's own process id in). The names fileio may use are planted in the unit tests
# (OutputFileTest.PlantedSymlinksAtEveryTemporaryNameAreNeverFollowed).
fileio_test(planted_symlinks
  STEP1 "${E}|-E|copy|${_scene}|victim.txt"
  STEP2 "${E}|-E|create_symlink|victim.txt|out.bin.partial"
  STEP3 "${G}|asm|${_scripts}/boxes.gws|-o|out.bin"
  STEP4 "${E}|-E|compare_files|victim.txt|${_scene}"
  STEP5 "${F}|plant|.pic.tmp{pid}.png|victim.txt|${R}|-o|pic.png"
  STEP6 "${E}|-E|compare_files|victim.txt|${_scene}")

# An output that is an input of the same run, by any name: refused before anything is written.
fileio_test(output_is_the_scene
  STEP1 "${E}|-E|copy|${_scene}|s.surf"
  STEP2 "${T}|render|s.surf|--quiet|-o|o.png|--trace|s.surf" EXIT2 2
  STDERR2 "tempus: error: --trace 's.surf' is the scene 's.surf' \\(the same file\\). nothing was written"
  ABSENT2 "${_work}/output_is_the_scene/o.png"
  STEP3 "${E}|-E|create_hardlink|s.surf|alias.exr"
  STEP4 "${T}|render|s.surf|--quiet|-o|o.png|--records|alias.exr" EXIT4 2 STDERR4 "--records 'alias.exr' is the scene"
  STEP5 "${E}|-E|compare_files|s.surf|${_scene}"
  STEP6 "${T}|render|s.surf|--quiet|-o|o.png|--gif|./o.png" EXIT6 2 STDERR6 "--gif './o.png' is -o 'o.png'")
fileio_test(output_is_a_file_the_scene_reads
  STEP1 "${E}|-E|copy_directory|${CMAKE_CURRENT_SOURCE_DIR}/scenes|scene"
  STEP2 "${E}|-E|copy|${_surf}/cube.obj|scene/cube.obj"
  STEP3 "${T}|render|scene/with_parts.surf|--quiet|-o|scene/parts.surf" EXIT3 2
  STDERR3 "-o 'scene/parts.surf' is a file the scene reads 'scene/parts.surf'"
  STEP4 "${T}|render|scene/with_parts.surf|--quiet|-o|a.png|--trace|scene/cube.obj" EXIT4 2
  STDERR4 "--trace 'scene/cube.obj' is a file the scene reads" ABSENT4 "${_work}/output_is_a_file_the_scene_reads/a.png"
  STEP5 "${E}|-E|compare_files|scene/parts.surf|${CMAKE_CURRENT_SOURCE_DIR}/scenes/parts.surf"
  STEP6 "${E}|-E|compare_files|scene/cube.obj|${_surf}/cube.obj")
# A frame of --frames is a file of the run too (here, absurdly, the scene itself).
fileio_test(frame_is_the_scene
  STEP1 "${E}|-E|make_directory|f"
  STEP2 "${E}|-E|copy|${_scene}|f/frame-0003.png"
  STEP3 "${T}|render|f/frame-0003.png|--quiet|-o|a.png|--frames|f" EXIT3 2
  STDERR3 "--frames 'f/frame-0003.png' is the scene 'f/frame-0003.png'" ABSENT3 "${_work}/frame_is_the_scene/a.png"
  STEP4 "${E}|-E|compare_files|f/frame-0003.png|${_scene}"
  STEP5 "${F}|kind|f/frame-0000.png|absent")
fileio_test(gmr27_output_is_its_input
  STEP1 "${E}|-E|copy|${_scripts}/boxes.gws|s.gws"
  STEP2 "${G}|asm|s.gws|--trace|-o|s.gws" EXIT2 2 STDERR2 "gmr27: -o 's.gws' is the script 's.gws' \\(the same file\\). nothing was written"
  STEP3 "${G}|run|s.gws|-o|./s.gws" EXIT3 2 STDERR3 "is the input"
  STEP4 "${E}|-E|compare_files|s.gws|${_scripts}/boxes.gws"
  STEP5 "${G}|asm|s.gws|--trace|--size|128x64|-o|t.gmr"
  STEP6 "${G}|replay|t.gmr|-o|t.gmr" EXIT6 2 STDERR6 "-o 't.gmr' is the trace")
fileio_test(perfplot_output_is_its_input
  STEP1 "${E}|-E|copy|${PROJECT_SOURCE_DIR}/tests/perfplot/data/scaling.json|r.json"
  STEP2 "$<TARGET_FILE:perfplot>|r.json|--series|one=^pointSources/[0-9]+/1/|-o|r.json" EXIT2 2
  STDERR2 "perfplot: error: -o 'r.json' is the results 'r.json'"
  STEP3 "${E}|-E|compare_files|r.json|${PROJECT_SOURCE_DIR}/tests/perfplot/data/scaling.json")

# Hard links and symlinks keep naming the new content: surfsup format and tempus render.
fileio_test(hard_links_kept
  STEP1 "${E}|-E|copy|${_surf}/unformatted.surf|u.surf"
  STEP2 "${E}|-E|create_hardlink|u.surf|v.surf"
  STEP3 "${S}|format|-i|u.surf" STDOUT3 "u.surf: reformatted"
  STEP4 "${E}|-E|compare_files|v.surf|${_surf}/formatted.surf"
  STEP5 "${F}|links|u.surf|2")
fileio_test(hard_linked_image
  STEP1 "${R}|-o|outlined.png|--outlines"
  STEP2 "${R}|-o|b.png"
  STEP3 "${E}|-E|create_hardlink|b.png|c.png"
  STEP4 "${R}|-o|b.png|--outlines"
  STEP5 "${F}|links|b.png|2"
  STEP6 "${C}|same|outlined.png|c.png")
fileio_test(symlink_kept
  STEP1 "${E}|-E|copy|${_surf}/unformatted.surf|u.surf"
  STEP2 "${E}|-E|create_symlink|u.surf|link.surf"
  STEP3 "${S}|format|-i|link.surf" STDOUT3 "link.surf: reformatted"
  STEP4 "${F}|kind|link.surf|symlink"
  STEP5 "${E}|-E|compare_files|u.surf|${_surf}/formatted.surf")

# A file of another user (given to nobody, as root) is refused: exit 1, left as it was, still
# theirs. Before, surfsup format replaced it with a file of root's.
fileio_test(file_of_another_user
  STEP1 "${E}|-E|copy|${_surf}/unformatted.surf|u.surf"
  STEP2 "${F}|give-away|u.surf"
  STEP3 "${S}|format|-i|u.surf" EXIT3 1 STDERR3 "u.surf: error: cannot write 'u.surf': the file belongs to another user \\(uid 65534"
  STEP4 "${F}|owner|u.surf|65534"
  STEP5 "${E}|-E|compare_files|u.surf|${_surf}/unformatted.surf"
  STEP6 "${R}|-o|a.png|--trace|u.surf" EXIT6 1 STDERR6 "tempus: error: cannot write 'u.surf': the file belongs"
  ABSENT6 "${_work}/file_of_another_user/a.png")
fileio_test(image_of_another_user
  STEP1 "${R}|-o|a.png"
  STEP2 "${F}|give-away|a.png"
  STEP3 "${R}|-o|a.png|--outlines" EXIT3 1 STDERR3 "cannot write 'a.png': the file belongs to another user"
  STEP4 "${F}|owner|a.png|65534")
