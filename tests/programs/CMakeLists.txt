# TEMPUS to the device: the box writer's unit tests (in memory, no image files) and the programs
# run as subprocesses (tempus render through the device, gmr27 replay, disasm and run), each run
# its own CTest entry, images compared by decoded pixels with check_tool.
tempus_gtest(box_writer_tests
  SOURCES ${PROJECT_SOURCE_DIR}/tests/tempus/box_writer_test.cpp
          ${PROJECT_SOURCE_DIR}/tests/tempus/box_writer_device_test.cpp
  LIBS Tempus::tempus_core Tempus::grinnell_device)

add_executable(check_tool check_tool.cpp)
tempus_link_imageio(check_tool)

set(_scenes ${CMAKE_CURRENT_SOURCE_DIR}/scenes)
set(_room ${_scenes}/colour_room.surf)
set(_work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(T $<TARGET_FILE:tempus>)
set(G $<TARGET_FILE:gmr27>)
set(C $<TARGET_FILE:check_tool>)

# program_test(NAME STEP1 "prog|args" [EXIT1 n] [STDERR1 re] ... ): run_steps.cmake in its own dir.
function(program_test name)
  steps_test(box_writer "" ${name} ${ARGN})
endfunction()

set(_r "${T}|render|${_room}|--quiet")

# The file is the device's picture: render with a trace, replay the trace, same pixels.
program_test(render_replay_identical
  STEP1 "${_r}|-o|a.png|--trace|t.gmr"
  STEP2 "${G}|replay|t.gmr|-o|b.png"
  STEP3 "${C}|same|a.png|b.png"
  STEP4 "${C}|size|a.png|160|120")
program_test(render_replay_identical_maryland
  STEP1 "${_r}|--config|maryland|-o|a.png|--trace|t.gmr"
  STEP2 "${G}|replay|t.gmr|-o|b.png"
  STEP3 "${C}|same|a.png|b.png")
program_test(render_replay_identical_unpacker
  STEP1 "${_r}|--unpacker|--lut|gamma|-o|a.png|--trace|t.gmr|--threads|2"
  STEP2 "${G}|replay|t.gmr|-o|b.png"
  STEP3 "${C}|same|a.png|b.png")
program_test(maryland_sixteen_levels
  STEP1 "${_r}|--config|maryland|-o|m.png"
  STEP2 "${C}|levels|m.png|16" STDOUT2 "^(9|1[0-6]) levels")
program_test(inverted_map_is_complement
  STEP1 "${_r}|-o|a.png"
  STEP2 "${_r}|--lut|invert|-o|i.png"
  STEP3 "${C}|complement|a.png|i.png")
program_test(unpacker_same_image
  STEP1 "${_r}|-o|a.png"
  STEP2 "${_r}|--unpacker|-o|u.png|--order|centre-out"
  STEP3 "${C}|same|a.png|u.png")
program_test(records_still_written
  STEP1 "${_r}|-o|a.png|--records|r.exr|--box|32"
  STEP2 "${_r}|-o|b.png|--box|48|--threads|2"
  STEP3 "${C}|same|a.png|b.png")

# Larger than the device: the direct path, said once on standard error.
program_test(bypass_larger_than_512
  STEP1 "${T}|render|${_room}|--quiet|--size|600x40|-o|wide.png"
  STDERR1 "note: a 600x40 image is larger than the device.s 512 x 512 memory; it bypasses the device"
  STEP2 "${C}|size|wide.png|600|40")
program_test(bypass_refuses_trace
  STEP1 "${T}|render|${_room}|--quiet|--size|40x513|-o|tall.png|--trace|t.gmr"
  EXIT1 2 STDERR1 "cannot apply to it" ABSENT1 "${_work}/bypass_refuses_trace/tall.png")

# Bad input: exit 2, no file.
program_test(maryland_too_tall
  STEP1 "${T}|render|${_room}|--quiet|--size|64x481|--config|maryland|-o|m.png"
  EXIT1 2 STDERR1 "error: the Maryland configuration shows only 480 lines; a 64x481 image is 481 lines tall"
  ABSENT1 "${_work}/maryland_too_tall/m.png")
program_test(unpacker_needs_default
  STEP1 "${_r}|--config|maryland|--unpacker|-o|m.png"
  EXIT1 2 STDERR1 "byte unpacker" ABSENT1 "${_work}/unpacker_needs_default/m.png")
program_test(unknown_config
  STEP1 "${_r}|--config|utah|-o|a.png" EXIT1 2 STDERR1 "--config: expected default or maryland, not 'utah'")
program_test(unknown_lut
  STEP1 "${_r}|--lut|sepia|-o|a.png" EXIT1 2 STDERR1 "--lut: expected identity, gamma or invert, not 'sepia'")
# The enumerated options are parsed by the command line from their tables (cli/choices.h), so
# render and reproduce refuse a word the same way, naming every word allowed.
program_test(unknown_order
  STEP1 "${_r}|--order|diagonal|-o|a.png" EXIT1 2
  STDERR1 "--order: expected rows, bottom-up, serpentine, columns or centre-out, not 'diagonal'"
  ABSENT1 "${_work}/unknown_order/a.png"
  STEP2 "${T}|reproduce|--no-window|--order|diagonal|--out|figures" EXIT2 2
  STDERR2 "--order: expected rows, bottom-up, serpentine, columns or centre-out, not 'diagonal'"
  ABSENT2 "${_work}/unknown_order/figures")
program_test(device_bad_address
  STEP1 "${_r}|--device|localhost:7027|-o|a.png"
  EXIT1 2 STDERR1 "--device: 'localhost:7027' is not a device address \\(expected unix:PATH\\) or local"
  ABSENT1 "${_work}/device_bad_address/a.png")
program_test(help_names_exit_codes
  STEP1 "${T}|render|--help" STDOUT1 "--config.*--lut.*--trace.*--unpacker.*--device.*Exit codes \\(the README's table.*130 +stopped by Escape"
  STEP2 "${T}|--help" STDOUT2 "Each subcommand's --help lists its exit codes")

# The scene as read, changed on the command line: --option is the file's `option` line,
# --sampling and --points change every distributed light's set; bad edits are bad input.
set(_fig04 "${T}|render|${PROJECT_SOURCE_DIR}/scenes/fig04.surf|--quiet|--size|128x96")
program_test(option_edit_is_the_files_option
  STEP1 "${T}|render|${_scenes}/fig04_union.surf|--quiet|--size|128x96|-o|file.png"
  STEP2 "${_fig04}|--option|fusion=union|-o|edit.png"
  STEP3 "${C}|same|file.png|edit.png"
  STEP4 "${_fig04}|-o|max.png"
  STEP5 "${C}|same|max.png|edit.png" EXIT5 1 STDERR5 "differ")
program_test(sampling_and_points_edits
  STEP1 "${T}|points|${PROJECT_SOURCE_DIR}/scenes/fig07.surf|--sampling|lattice|--points|4"
  STDOUT1 "n = 4\n  0 -0.25 0.25 4\n  1 0.25 0.25 4\n  2 -0.25 -0.25 4\n  3 0.25 -0.25 4")
program_test(bad_edits
  STEP1 "${_fig04}|-o|a.png|--option|fusion=unoin" EXIT1 2 STDERR1 "--option 'fusion=unoin': expected max or union"
  STEP2 "${_fig04}|-o|a.png|--option|fuzion=union" EXIT2 2 STDERR2 "unknown option 'fuzion'. expected one of: shadows c fusion"
  STEP3 "${_fig04}|-o|a.png|--option|fusion" EXIT3 2 STDERR3 "expected NAME=VALUE"
  STEP4 "${_fig04}|-o|a.png|--sampling|grid" EXIT4 2 STDERR4 "expected random, lattice or stratified"
  STEP5 "${_fig04}|-o|a.png|--points|0" EXIT5 2 STDERR5 "--points 0: expected 1 to 65535"
  STEP6 "${_fig04}|-o|a.png|--option|light-shading=points" EXIT6 2 STDERR6 "needs the set of blocked point sources"
  ABSENT6 "${_work}/bad_edits/a.png")

# Numbers on the command line: decimal, overflow-checked, in range, each error blaming the option
# (never a line of the scene), and nothing written.
set(_fig04_plain "${T}|render|${PROJECT_SOURCE_DIR}/scenes/fig04.surf|--quiet")
program_test(command_line_numbers
  STEP1 "${_fig04_plain}|-o|a.png|--size|99999999999x1" EXIT1 2
  STDERR1 "^tempus: error: --size 99999999999x1: each side must be from 1 to 16384" NOSTDERR1 "surf:"
  STEP2 "${_fig04_plain}|-o|a.png|--size|20000x20000" EXIT2 2
  STDERR2 "^tempus: error: --size 20000x20000: each side must be from 1 to 16384"
  STEP3 "${_fig04_plain}|-o|a.png|--box|2000" EXIT3 2 STDERR3 "^tempus: error: --box 2000: expected 1 to 1024" NOSTDERR3 "surf:"
  STEP4 "${_fig04_plain}|-o|a.png|--seed|-1" EXIT4 2 STDERR4 "--seed: expected a whole number in decimal \\(0 to 18446744073709551615\\), not '-1'"
  STEP5 "${_fig04_plain}|-o|a.png|--seed|18446744073709551616" EXIT5 2
  STDERR5 "--seed: '18446744073709551616' is out of range: expected 0 to 18446744073709551615"
  STEP6 "${_fig04_plain}|-o|a.png|--points|0x10" EXIT6 2 STDERR6 "--points: expected a whole number in decimal"
  ABSENT6 "${_work}/command_line_numbers/a.png")
program_test(seed_takes_all_64_bits
  STEP1 "${T}|points|${PROJECT_SOURCE_DIR}/scenes/fig07.surf|--points|2|--seed|18446744073709551615"
  STDOUT1 "n = 2\n  0 "
  STEP2 "${T}|points|${PROJECT_SOURCE_DIR}/scenes/fig07.surf|--points|2|--seed|018446744073709551615"
  STDOUT2 "n = 2\n  0 "
  STEP3 "${T}|render|${PROJECT_SOURCE_DIR}/scenes/fig07.surf|--quiet|--pace|nan|-o|a.png" EXIT3 2
  STDERR3 "--pace 'nan': expected seconds per box" ABSENT3 "${_work}/seed_takes_all_64_bits/a.png"
  STEP4 "${G}|replay|t.gmr|--pace|nan" EXIT4 2 STDERR4 "--pace: 'nan' is out of range: expected a finite number from 0 to 3600"
  STEP5 "${G}|replay|t.gmr|--pace|inf" EXIT5 2 STDERR5 "--pace: 'inf' is out of range")

# Inputs that are not files, or too large to hold: exit 2 naming the input and why, never an
# abort; raw words are listed as they arrive, across reads, to the same half-word error.
program_test(gmr27_inputs_that_are_not_files
  STEP1 "${G}|run|${CMAKE_CURRENT_SOURCE_DIR}" EXIT1 2 STDERR1 "^gmr27: cannot read '[^']*': it is a directory, not a file"
  STEP2 "${G}|disasm|${CMAKE_CURRENT_SOURCE_DIR}" EXIT2 2 STDERR2 "it is a directory, not a file"
  STEP3 "${G}|asm|${CMAKE_CURRENT_SOURCE_DIR}|-o|w.words" EXIT3 2 STDERR3 "it is a directory, not a file"
  STEP4 "${G}|send|${CMAKE_CURRENT_SOURCE_DIR}|--device|unix:${_work}/none.sock" EXIT4 2 STDERR4 "it is a directory, not a file"
  STEP5 "${G}|replay|${CMAKE_CURRENT_SOURCE_DIR}|-o|a.png" EXIT5 2 STDERR5 "it is a directory, not a file"
  ABSENT5 "${_work}/gmr27_inputs_that_are_not_files/a.png")
program_test(gmr27_input_bounds
  STEP1 "truncate|-s|300M|big.words"
  STEP2 "${G}|run|big.words|-o|a.png" EXIT2 2
  STDERR2 "cannot read 'big.words': it is larger than 268435456 bytes \\(256 MiB\\), the most gmr27 reads of one input"
  ABSENT2 "${_work}/gmr27_input_bounds/a.png"
  STEP3 "truncate|-s|131073|odd.words"
  STEP4 "${G}|disasm|--raw|odd.words" EXIT4 2
  STDERR4 "odd.words: the last byte \\(byte 131072, word offset 65536\\) is half a word: raw words take an even number of bytes, not 131073"
  STEP5 "${G}|disasm|odd.words" EXIT5 2 STDERR5 "word offset 65536\\) is half a word")

# The environment: exit 1, no partial file.
program_test(trace_unwritable
  STEP1 "${_r}|-o|a.png|--trace|${_work}/no-such-dir/t.gmr"
  EXIT1 1 STDERR1 "error: cannot" ABSENT1 "${_work}/trace_unwritable/a.png")
program_test(output_unwritable_leaves_no_trace
  STEP1 "${_r}|-o|${_work}/no-such-dir/a.png|--trace|t.gmr"
  EXIT1 1 STDERR1 "error: cannot write" ABSENT1 "${_work}/output_unwritable_leaves_no_trace/t.gmr")

# A damaged trace: the documented error with the word offset, exit 2; replay still writes the
# picture of the words before the damage.
program_test(truncated_trace
  STEP1 "${_r}|-o|a.png|--trace|t.gmr"
  STEP2 "${C}|truncate|t.gmr|cut.gmr|1000"
  STEP3 "${G}|replay|cut.gmr|-o|b.png"
  EXIT3 2 STDERR3 "cut.gmr: truncated trace: the file ends inside a word block \\(byte [0-9]+, word offset [0-9]+\\)"
  STEP4 "${C}|size|b.png|160|120"
  STEP5 "${G}|disasm|cut.gmr" EXIT5 2 STDERR5 "truncated trace")
program_test(corrupt_trace_header
  STEP1 "${_r}|-o|a.png|--trace|t.gmr"
  STEP2 "${C}|corrupt|t.gmr|bad.gmr|10"
  STEP3 "${G}|replay|bad.gmr|-o|b.png"
  EXIT3 2 STDERR3 "bad.gmr: corrupt trace: the header's checksum does not match \\(byte [0-9]+, word offset 0\\)"
  ABSENT3 "${_work}/corrupt_trace_header/b.png"
  STEP4 "${G}|disasm|bad.gmr" EXIT4 2 STDERR4 "corrupt trace")

# The golden word trace of a small scene, and gmr27 run of it.
add_test(NAME box_writer.golden_two_boxes
         COMMAND ${CMAKE_COMMAND} -DTEMPUS=${T} -DGMR27=${G} -DCHECK=${C}
                 -DSCENE=${_scenes}/two_boxes.surf -DSIZE=64x48
                 -DGOLDEN_TEXT=${PROJECT_SOURCE_DIR}/tests/golden/box_writer_two_boxes.txt
                 -DGOLDEN_IMAGE=${PROJECT_SOURCE_DIR}/tests/golden/box_writer_two_boxes.ppm
                 -DWORK=${_work}/golden_two_boxes
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_trace.cmake)

# The pictures of docs/conformance.md's terminator, each the program's own (update mode:
# TEMPUS_UPDATE_GOLDEN=1, golden_picture.cmake).
foreach(_term faces smooth)
  add_test(NAME docs.picture_terminator_${_term}
           COMMAND ${CMAKE_COMMAND} -DTEMPUS=${T} -DCHECK=${C}
                   -DSCENE=${PROJECT_SOURCE_DIR}/scenes/beyond/terminator.surf
                   "-DARGS=--option|terminator=${_term}"
                   -DGOLDEN=${PROJECT_SOURCE_DIR}/docs/images/terminator-${_term}.png
                   -DWORK=${_work}/picture_terminator_${_term}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_picture.cmake)
endforeach()

# The smooth terminator's words are the same for any thread count.
program_test(terminator_smooth_trace_any_threads
  STEP1 "${T}|render|${PROJECT_SOURCE_DIR}/scenes/beyond/terminator.surf|--quiet|--option|terminator=smooth|--threads|1|--trace|a.gmr|-o|a.png"
  STEP2 "${T}|render|${PROJECT_SOURCE_DIR}/scenes/beyond/terminator.surf|--quiet|--option|terminator=smooth|--threads|3|--trace|b.gmr|-o|b.png"
  STEP3 "${CMAKE_COMMAND}|-E|compare_files|a.gmr|b.gmr")

# An open surface that casts no shadow and lets light through to what the camera sees: tempus
# render says so once, naming it and the two ways to make it cast. The same wall where no light
# ray crosses it, or asked to cast, brings no note (tests/tempus/open_surfaces_test.cpp checks
# both scenes' rays with the ray caster).
program_test(open_surface_note
  STEP1 "${T}|render|${_scenes}/open_wall.surf|--quiet|-o|a.png"
  STDERR1 "open_wall.surf:5:1: note: light passes through the open surface 'wall', which casts no shadow unless asked: to make it cast, give its instance 'casts on' with 'option open-casters paste', or make it a closed solid"
  NOSTDERR1 "passes through.*passes through"
  STEP2 "${T}|render|${_scenes}/open_wall_aside.surf|--quiet|-o|b.png" NOSTDERR2 "passes through"
  STEP3 "${T}|render|${_scenes}/open_wall_pasted.surf|--quiet|-o|c.png" NOSTDERR3 "passes through")

# The files say what they hold (docs/gmr27.md, "What the image files say"): the picture is display
# codes described as sRGB, with the program, scene, device and colour map; the records carry the
# camera, whose worldToNDC takes each record's world point back to its pixel's centre (an answer
# independent of how the matrix was made), the lights, and no time stamp.
program_test(files_say_what_they_hold
  STEP1 "${_r}|-o|a.png|--records|r.exr|--lut|gamma|--config|maryland"
  STEP2 "${C}|meta|a.png|colour-space|sRGB"
  STEP3 "${C}|meta|a.png|tempus:colour-map|gamma"
  STEP4 "${C}|meta|a.png|tempus:device|Grinnell GMR-27, maryland configuration"
  STEP5 "${C}|meta|a.png|Software|tempus ${PROJECT_VERSION}"
  STEP6 "${C}|meta|a.png|tempus:scene|colour_room.surf"
  STEP7 "${C}|meta|r.exr|tempus:scene|colour_room.surf"
  STEP8 "${C}|meta|r.exr|Software|tempus ${PROJECT_VERSION}"
  STEP9 "${C}|meta|r.exr|DateTime|-"
  STEP10 "${C}|meta|r.exr|tempus:light0.n|1"
  STEP11 "${C}|meta|r.exr|tempus:light0.sampling|none: one point"
  STEP12 "${C}|ndc|r.exr|80|60"
  STEP13 "${C}|ndc|r.exr|3|110"
  STEP14 "${C}|ndc|r.exr|150|100"
  STEP15 "${C}|meta|r.exr|tempus:light1.n|8"
  STEP16 "${C}|meta|r.exr|tempus:light1.sampling|random")
# -o x.exr keeps the picture's meaning whatever --lut says: display codes / 255, sRGB.
program_test(exr_picture_is_display_referred
  STEP1 "${_r}|-o|v.exr|--lut|invert"
  STEP2 "${C}|meta|v.exr|tempus:colour-space|sRGB: display codes (in OpenEXR divided by 255), not linear light"
  STEP3 "${C}|meta|v.exr|tempus:colour-map|invert"
  STEP4 "${C}|meta|v.exr|DateTime|-")
# The same scene with the same build: byte-identical records and picture, whatever the thread
# count or box size.
program_test(records_are_byte_identical
  STEP1 "${_r}|-o|a.png|--records|a.exr|--threads|1"
  STEP2 "${_r}|-o|b.png|--records|b.exr|--threads|2|--box|16"
  STEP3 "${CMAKE_COMMAND}|-E|compare_files|a.exr|b.exr"
  STEP4 "${CMAKE_COMMAND}|-E|compare_files|a.png|b.png")

# One voice on the command line: CLI11's usage errors in the programs' own form, naming the
# program, the word typed and what was probably meant (cmdline/usage_error.h). Exit 2 each.
program_test(tempus_usage_errors
  STEP1 "${T}|rendr|x.surf" EXIT1 2
  STDERR1 "^tempus: error: unknown subcommand 'rendr' \\(did you mean 'render'\\?\\). expected render, reproduce, points or inspect\nRun 'tempus --help' for usage\\.\n$"
  STEP2 "${T}|render|--bogus|x.surf" EXIT2 2
  STDERR2 "^tempus: error: unknown option '--bogus' for 'tempus render'\nRun 'tempus render --help' for usage\\.\n$"
  STEP3 "${T}|inspect|${_room}|3" EXIT3 2
  STDERR3 "^tempus: error: missing y for 'tempus inspect'\n"
  STEP4 "${T}|render|${_room}|--threads|many" EXIT4 2
  STDERR4 "^tempus: error: invalid value for --threads: .*many"
  STEP5 "${T}|render|${_room}|--thraeds|2" EXIT5 2
  STDERR5 "^tempus: error: unknown option '--thraeds' for 'tempus render' \\(did you mean '--threads'\\?\\)\n"
  STEP6 "${T}" EXIT6 2
  STDERR6 "^tempus: error: a subcommand is required: one of render, reproduce, points or inspect\n")
program_test(gmr27_usage_errors
  STEP1 "${G}|rnu" EXIT1 2
  STDERR1 "^gmr27: error: unknown subcommand 'rnu' \\(did you mean 'run'\\?\\). expected run, asm, disasm, replay, serve or send\nRun 'gmr27 --help' for usage\\.\n$"
  STEP2 "${G}|run|--bogus" EXIT2 2
  STDERR2 "^gmr27: error: unknown option '--bogus' for 'gmr27 run'\n"
  STEP3 "${G}|send|t.gmr" EXIT3 2
  STDERR3 "^gmr27: error: missing --device for 'gmr27 send'\nRun 'gmr27 send --help' for usage\\.\n$"
  STEP4 "${G}|send|t.gmr|--device|unix:x|--pace|soon" EXIT4 2
  STDERR4 "^gmr27: error: invalid value for --pace: .*soon")
# tempus points documents its output in its help.
program_test(points_help_gives_the_format
  STEP1 "${T}|points|--help"
  STDOUT1 "light L 'NAME' \\(KIND\\): n = N.*  K X Y Z")
