# Tests of grinnell: the protocol, the device, traces (unit tests, no image files), and the gmr27
# program on the word scripts in scripts/ (CTest entries that run the program).
tempus_gtest(grinnell_protocol_tests SOURCES protocol_test.cpp LIBS Tempus::grinnell_protocol LABELS grinnell)
tempus_gtest(grinnell_device_tests
  SOURCES device_registers_test.cpp device_wid_test.cpp device_graphics_test.cpp
          device_peripherals_test.cpp device_video_test.cpp device_config_test.cpp
          device_events_test.cpp device_sequences_test.cpp
  LIBS Tempus::grinnell_device LABELS grinnell)
tempus_gtest(grinnell_trace_tests SOURCES trace_test.cpp LIBS Tempus::grinnell_trace LABELS grinnell)
# The link and the device server over real UNIX sockets (docs/live.md).
tempus_gtest(grinnell_link_tests SOURCES link_test.cpp LIBS grinnell::link LABELS live)
# The window: the operator's keys as words (no display needed), and the window itself under the
# tests' own Xvfb (window_test.cpp starts it).
if(TEMPUS_WINDOW)
  tempus_gtest(grinnell_operator_keys_tests SOURCES operator_keys_test.cpp LIBS grinnell::window
               LABELS live)
  # As tempus_gtest, with LeakSanitizer's leak check off for Mesa's own leak.
  add_executable(grinnell_window_tests window_test.cpp)
  target_link_libraries(grinnell_window_tests PRIVATE grinnell::window Tempus::grinnell_trace GTest::gtest_main GTest::gmock)
  target_include_directories(grinnell_window_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(grinnell_window_tests PRIVATE
    TEMPUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TEMPUS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(grinnell_window_tests DISCOVERY_TIMEOUT 120
    PROPERTIES LABELS live ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)
endif()

# --- The gmr27 program ---------------------------------------------------------------------------
# Every word script in scripts/ runs with its .expect checks, one CTest entry each.
file(GLOB GRINNELL_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/*.gws)
foreach(_script IN LISTS GRINNELL_SCRIPTS)
  get_filename_component(_name ${_script} NAME_WE)
  add_test(NAME grinnell.script.${_name} COMMAND gmr27 run --check ${_script})
  set_tests_properties(grinnell.script.${_name} PROPERTIES LABELS grinnell)
endforeach()

# The situations of the Maryland programs that drove a real GMR-27 (scripts/umd/): each under
# --strict with its checks; a script with .config on that configuration, one without on both.
# A sequence (scripts/umd/sequences/*.seq: scripts, and lines of gmr27 options starting with
# --) runs its scripts in turn on one device, which keeps its state between them.
set(_umd ${CMAKE_CURRENT_SOURCE_DIR}/scripts/umd)
function(grinnell_umd_test name configured)
  if(configured)
    add_test(NAME grinnell.umd.${name} COMMAND gmr27 run --strict --check ${ARGN})
    set_tests_properties(grinnell.umd.${name} PROPERTIES LABELS grinnell)
  else()
    foreach(_config default maryland)
      add_test(NAME grinnell.umd.${name}.${_config} COMMAND gmr27 run --strict --check --config ${_config} ${ARGN})
      set_tests_properties(grinnell.umd.${name}.${_config} PROPERTIES LABELS grinnell)
    endforeach()
  endif()
endfunction()
file(GLOB _umd_scripts CONFIGURE_DEPENDS ${_umd}/*.gws)
foreach(_script IN LISTS _umd_scripts)
  get_filename_component(_name ${_script} NAME_WE)
  file(STRINGS ${_script} _configured REGEX "^\\.config")
  grinnell_umd_test(${_name} "${_configured}" ${_script})
endforeach()
file(GLOB _umd_sequences CONFIGURE_DEPENDS ${_umd}/sequences/*.seq)
foreach(_sequence IN LISTS _umd_sequences)
  get_filename_component(_name ${_sequence} NAME_WE)
  file(STRINGS ${_sequence} _lines REGEX "^[^;]")
  set(_args "")
  set(_configured "")
  foreach(_line IN LISTS _lines)
    if(_line MATCHES "^--")
      separate_arguments(_options UNIX_COMMAND "${_line}")
      list(APPEND _args ${_options})
    else()
      list(APPEND _args ${_umd}/${_line})
      file(STRINGS ${_umd}/${_line} _asks REGEX "^\\.config")
      if(_asks)
        set(_configured TRUE)
      endif()
    endif()
  endforeach()
  grinnell_umd_test(sequence.${_name} "${_configured}" ${_args})
endforeach()

# A helper that compares decoded pixels with hand-written descriptions (never file bytes).
add_executable(gmr27_test_tool gmr27_test_tool.cpp)
target_link_libraries(gmr27_test_tool PRIVATE grinnell::device grinnell::trace)
tempus_link_imageio(gmr27_test_tool)

set(_p ${CMAKE_CURRENT_SOURCE_DIR}/programs)
set(_s ${CMAKE_CURRENT_SOURCE_DIR}/scripts)
set(_o ${CMAKE_CURRENT_BINARY_DIR}/programs)
file(MAKE_DIRECTORY ${_o})

set(_gmr27 $<TARGET_FILE:gmr27>)

# The docs' pictures of it1's subchannel row under overlay-bit any and bit0 (an update mode).
add_test(NAME grinnell.docs.overlay_bit_pictures
         COMMAND ${CMAKE_COMMAND} -DGMR27=$<TARGET_FILE:gmr27> -DTOOL=$<TARGET_FILE:gmr27_test_tool>
                 -DSCRIPT=${_umd}/it1_screen.gws -DIMAGES=${PROJECT_SOURCE_DIR}/docs/images
                 -DWORK=${_o}/doc_pictures -P ${CMAKE_CURRENT_SOURCE_DIR}/doc_pictures.cmake)
set_tests_properties(grinnell.docs.overlay_bit_pictures PROPERTIES LABELS grinnell)

# Images: PPM and PNG from the extension, compared with the hand-written picture.expected.
foreach(_ext ppm png)
  add_test(NAME grinnell.program.run_${_ext}
           COMMAND ${CMAKE_COMMAND} -DCOMMAND=${_gmr27}$<SEMICOLON>run$<SEMICOLON>${_p}/picture.gws$<SEMICOLON>-o$<SEMICOLON>${_o}/picture.${_ext}
                   -DEXIT=0 -DPRESENT=${_o}/picture.${_ext} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
  set_tests_properties(grinnell.program.run_${_ext} PROPERTIES FIXTURES_SETUP picture_${_ext} LABELS grinnell)
  add_test(NAME grinnell.program.run_${_ext}_pixels COMMAND gmr27_test_tool check ${_o}/picture.${_ext} ${_p}/picture.expected)
  set_tests_properties(grinnell.program.run_${_ext}_pixels PROPERTIES FIXTURES_REQUIRED picture_${_ext} LABELS grinnell)
endforeach()

# The Maryland unit's 480 lines and a --size window.
add_test(NAME grinnell.program.run_maryland_window
         COMMAND gmr27 run ${_p}/picture_maryland.gws --size 100x50 -o ${_o}/maryland.png)
set_tests_properties(grinnell.program.run_maryland_window PROPERTIES FIXTURES_SETUP maryland_png LABELS grinnell)
add_test(NAME grinnell.program.run_maryland_window_pixels
         COMMAND gmr27_test_tool check ${_o}/maryland.png ${_p}/picture_maryland.expected)
set_tests_properties(grinnell.program.run_maryland_window_pixels PROPERTIES FIXTURES_REQUIRED maryland_png LABELS grinnell)

# Traces: assemble boxes.gws into a trace, list it, replay it (paced), compare the pixels.
add_test(NAME grinnell.program.asm_trace COMMAND gmr27 asm ${_p}/boxes.gws --trace --size 128x64 -o ${_o}/boxes.gmr)
set_tests_properties(grinnell.program.asm_trace PROPERTIES FIXTURES_SETUP boxes_trace LABELS grinnell)
add_test(NAME grinnell.program.replay COMMAND gmr27 replay ${_o}/boxes.gmr --pace 0.01 -o ${_o}/boxes.png)
set_tests_properties(grinnell.program.replay PROPERTIES FIXTURES_REQUIRED boxes_trace FIXTURES_SETUP boxes_png LABELS grinnell)
add_test(NAME grinnell.program.replay_pixels COMMAND gmr27_test_tool check ${_o}/boxes.png ${_p}/boxes.expected)
set_tests_properties(grinnell.program.replay_pixels PROPERTIES FIXTURES_REQUIRED boxes_png LABELS grinnell)
add_test(NAME grinnell.program.disasm_trace
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_gmr27};disasm;${_o}/boxes.gmr" -DEXIT=0
                 "-DSTDOUT=^; GMR-27 trace, format version 1, image 128x64\n.config default\n; box 0: x 0 y 0 w 64 h 64\nLDC 01\n.*; box 1: x 64 y 0 w 64 h 64\nLDC 02\n.*RPD\n.read 2\n$"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
set_tests_properties(grinnell.program.disasm_trace PROPERTIES FIXTURES_REQUIRED boxes_trace LABELS grinnell)

# A truncated trace: the error names the word offset, exit 2, and the picture of the words
# before the damage is still written. 2 boxes = 8332 words: cut inside the second box's block.
add_test(NAME grinnell.program.truncate_trace COMMAND gmr27_test_tool truncate ${_o}/boxes.gmr ${_o}/cut.gmr 9000)
set_tests_properties(grinnell.program.truncate_trace PROPERTIES FIXTURES_REQUIRED boxes_trace FIXTURES_SETUP cut_trace LABELS grinnell)
add_test(NAME grinnell.program.replay_truncated
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_gmr27};replay;${_o}/cut.gmr;-o;${_o}/cut.png" -DEXIT=2
                 "-DSTDERR=cut.gmr: truncated trace: the file ends inside a word block \\(byte [0-9]+, word offset 4169\\)"
                 -DPRESENT=${_o}/cut.png -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
set_tests_properties(grinnell.program.replay_truncated PROPERTIES FIXTURES_REQUIRED cut_trace LABELS grinnell)
add_test(NAME grinnell.program.disasm_truncated
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_gmr27};disasm;${_o}/cut.gmr" -DEXIT=2
                 "-DSTDERR=truncated trace.*word offset 4169" "-DSTDOUT=; box 1: x 64 y 0 w 64 h 64\n$"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
set_tests_properties(grinnell.program.disasm_truncated PROPERTIES FIXTURES_REQUIRED cut_trace LABELS grinnell)
# A corrupt header (byte 12, the height): exit 2 and no file.
add_test(NAME grinnell.program.corrupt_header COMMAND gmr27_test_tool flip ${_o}/boxes.gmr ${_o}/bad_header.gmr 12)
set_tests_properties(grinnell.program.corrupt_header PROPERTIES FIXTURES_REQUIRED boxes_trace FIXTURES_SETUP bad_header LABELS grinnell)
add_test(NAME grinnell.program.replay_corrupt_header
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_gmr27};replay;${_o}/bad_header.gmr;-o;${_o}/bad_header.png" -DEXIT=2
                 "-DSTDERR=bad_header.gmr: corrupt trace: the header's checksum does not match"
                 -DABSENT=${_o}/bad_header.png -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
set_tests_properties(grinnell.program.replay_corrupt_header PROPERTIES FIXTURES_REQUIRED bad_header LABELS grinnell)

# Raw words: asm, disasm, asm again give the same words.
add_test(NAME grinnell.program.asm_raw COMMAND gmr27 asm ${_p}/boxes.gws -o ${_o}/boxes.words)
set_tests_properties(grinnell.program.asm_raw PROPERTIES FIXTURES_SETUP raw_words LABELS grinnell)
add_test(NAME grinnell.program.disasm_raw
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_gmr27};disasm;${_o}/boxes.words" -DEXIT=0
                 -DSTDOUT_FILE=${_o}/boxes_listing.gws -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
set_tests_properties(grinnell.program.disasm_raw PROPERTIES FIXTURES_REQUIRED raw_words FIXTURES_SETUP listing LABELS grinnell)
add_test(NAME grinnell.program.asm_listing COMMAND gmr27 asm ${_o}/boxes_listing.gws -o ${_o}/boxes_again.words)
set_tests_properties(grinnell.program.asm_listing PROPERTIES FIXTURES_REQUIRED listing FIXTURES_SETUP raw_again LABELS grinnell)
add_test(NAME grinnell.program.words_round_trip
         COMMAND ${CMAKE_COMMAND} -E compare_files ${_o}/boxes.words ${_o}/boxes_again.words)
set_tests_properties(grinnell.program.words_round_trip PROPERTIES FIXTURES_REQUIRED raw_again LABELS grinnell)
add_test(NAME grinnell.program.disasm_odd_bytes
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_gmr27};disasm;${_p}/odd_length.words" -DEXIT=2
                 "-DSTDOUT=^LEA 01\n$"
                 "-DSTDERR=odd_length.words: the last byte \\(byte 2, word offset 1\\) is half a word"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
set_tests_properties(grinnell.program.disasm_odd_bytes PROPERTIES LABELS grinnell)

# grinnell_expect(NAME EXIT code [STDERR re] [STDOUT re] [ABSENT file] [STDOUT_FILE file]
#                 [FIXTURES fixture] ARGS gmr27 arguments...): one gmr27 run, its exit code,
#                 output and files checked by expect_run.cmake.
function(grinnell_expect name)
  cmake_parse_arguments(E "" "EXIT;STDERR;STDOUT;ABSENT;STDOUT_FILE;FIXTURES" "ARGS" ${ARGN})
  string(JOIN "$<SEMICOLON>" _command $<TARGET_FILE:gmr27> ${E_ARGS})
  set(_defs "-DCOMMAND=${_command}" -DEXIT=${E_EXIT})
  foreach(_key STDERR STDOUT ABSENT STDOUT_FILE)
    if(DEFINED E_${_key})
      list(APPEND _defs "-D${_key}=${E_${_key}}")
    endif()
  endforeach()
  add_test(NAME grinnell.program.${name}
           COMMAND ${CMAKE_COMMAND} ${_defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
  set_tests_properties(grinnell.program.${name} PROPERTIES LABELS grinnell)
  if(E_FIXTURES)
    set_tests_properties(grinnell.program.${name} PROPERTIES FIXTURES_REQUIRED ${E_FIXTURES})
  endif()
endfunction()

# Raw words everywhere: run executes what asm writes by default (the picture equals the trace's
# replay); an odd length is an error at the last byte; replay and run each say what to use for
# the other's input; text is a script unless --raw says it is words.
add_test(NAME grinnell.program.run_raw COMMAND gmr27 run ${_o}/boxes.words --size 128x64 -o ${_o}/boxes_raw.png)
set_tests_properties(grinnell.program.run_raw PROPERTIES FIXTURES_REQUIRED raw_words FIXTURES_SETUP raw_png LABELS grinnell)
add_test(NAME grinnell.program.run_raw_pixels COMMAND gmr27_test_tool check ${_o}/boxes_raw.png ${_p}/boxes.expected)
set_tests_properties(grinnell.program.run_raw_pixels PROPERTIES FIXTURES_REQUIRED raw_png LABELS grinnell)
grinnell_expect(run_odd_bytes EXIT 2 ABSENT ${_o}/odd.png ARGS run ${_p}/odd_length.words -o ${_o}/odd.png
  STDERR "odd_length.words: the last byte \\(byte 2, word offset 1\\) is half a word: raw words take an even number of bytes, not 3")
grinnell_expect(replay_raw EXIT 2 ABSENT ${_o}/replay_raw.png FIXTURES raw_words
  ARGS replay ${_o}/boxes.words -o ${_o}/replay_raw.png
  STDERR "boxes.words holds raw words, not a trace: run them with gmr27 run .*boxes.words")
grinnell_expect(replay_script EXIT 2 ARGS replay ${_p}/picture.gws
  STDERR "picture.gws holds a word script, not a trace: run it with gmr27 run")
grinnell_expect(run_trace EXIT 2 FIXTURES boxes_trace ARGS run ${_o}/boxes.gmr
  STDERR "boxes.gmr is a trace: replay it with gmr27 replay")
grinnell_expect(text_is_a_script EXIT 2 ARGS run ${_p}/text_words.bin
  STDERR "text_words.bin:1:1: error: unknown mnemonic 'AB'\n.*text_words.bin: note: read as a word script because it is text; --raw reads it as raw words")
# "AB" as a word: 0x4241 = LER 0101 with bit 9 (01000) set.
grinnell_expect(raw_forced EXIT 2 ARGS run --raw --strict ${_p}/text_words.bin
  STDERR "text_words.bin: strict mode: word 0 \\(041101 LER 0101 \\+01000\\): bits 01000 of LER are unused \\[reserved-bits\\]")
# Byte-unpacker data listed as data: it1.c's character words in both byte orders.
add_test(NAME grinnell.program.asm_unpacker COMMAND gmr27 asm ${_p}/unpacker_text.gws -o ${_o}/unpacker_text.words)
set_tests_properties(grinnell.program.asm_unpacker PROPERTIES FIXTURES_SETUP unpacker_words LABELS grinnell)
grinnell_expect(disasm_unpacker_data EXIT 0 FIXTURES unpacker_words STDOUT_FILE ${_o}/unpacker_listing.gws
  ARGS disasm ${_o}/unpacker_text.words
  STDOUT "^LDC 01\nSPD 05000\nLPR 6 01\n.word 043522 +; characters 'G' 'R' \\(0107 0122\\)\nLPR 7 0401\n.word 046507 +; characters 'G' \\(0107, 0115 dropped by ODDBYT\\)\nNOP\n$")
set_tests_properties(grinnell.program.disasm_unpacker_data PROPERTIES FIXTURES_SETUP unpacker_listing)
add_test(NAME grinnell.program.asm_unpacker_listing COMMAND gmr27 asm ${_o}/unpacker_listing.gws -o ${_o}/unpacker_again.words)
set_tests_properties(grinnell.program.asm_unpacker_listing PROPERTIES FIXTURES_REQUIRED unpacker_listing
                     FIXTURES_SETUP unpacker_again LABELS grinnell)
add_test(NAME grinnell.program.unpacker_round_trip
         COMMAND ${CMAKE_COMMAND} -E compare_files ${_o}/unpacker_text.words ${_o}/unpacker_again.words)
set_tests_properties(grinnell.program.unpacker_round_trip PROPERTIES FIXTURES_REQUIRED unpacker_again LABELS grinnell)

# Events: --events summarises (each kind, its count, its first word), --events=all lists each;
# strict mode fails on errors but reports notes.
grinnell_expect(events_summary EXIT 0 ARGS run ${_s}/events.gws --events
  STDERR "^[^\n]*events.gws:3:1: events: reserved-bits \\(error\\): 1, the first at word 1\n.*events.gws:29:1: events: readback-unavailable \\(error\\): 2, the first at word 15\n.*events.gws:38:1: events: self-test \\(note\\): 1, the first at word 19\n$")
grinnell_expect(events_all EXIT 0 ARGS run ${_s}/events.gws --events=all
  STDERR "events.gws:8:1: warning: word 3 \\(022161 WAC 0161\\): character code 0161 is outside the 64-character set 040-0137 \\[character-outside-set\\]\n.*events.gws:38:1: note: word 19 \\(0130002 LPA 02\\): internal test 3 is shown as its initial screen only \\[self-test\\]")
grinnell_expect(events_none EXIT 0 FIXTURES boxes_trace ARGS replay ${_o}/boxes.gmr --events
  STDERR "^[^\n]*boxes.gmr: events: none\ngmr27: replayed boxes.gmr \\(2 boxes\\); nothing written \\(no -o\\) in [0-9.]+ s\n$")
grinnell_expect(strict_note EXIT 0 ARGS run --strict ${_p}/self_test_note.gws
  STDERR "self_test_note.gws:5:1: note: word 1 \\(0130001 LPA 01\\): internal test 2 is shown as its initial screen only \\[self-test\\]")
grinnell_expect(events_bad_value EXIT 2 ARGS run ${_p}/picture.gws --events=some
  STDERR "--events: expected summary or all, not 'some'")
# One device for a run's programs: scripts that ask for different configurations are refused.
grinnell_expect(sequence_config EXIT 2 ABSENT ${_o}/seq.png
  ARGS run ${_p}/default_only.gws ${_p}/maryland_only.gws -o ${_o}/seq.png
  STDERR "maryland_only.gws: written for the maryland configuration, but the device of this run is default")

# Bad input: messages with file:line:col, exit codes, no output file.
add_test(NAME grinnell.program.bad_script
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_gmr27};run;${_p}/bad_script.gws;-o;${_o}/bad.png" -DEXIT=2
                 "-DSTDERR=bad_script.gws:3:5: error: LEA operand 01000 does not fit in 9 bits.*/bad_script.gws:4:1: error: unknown mnemonic 'FOO'\n.*/bad_script.gws:5:7: error: unknown name 'Q'"
                 -DABSENT=${_o}/bad.png -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
add_test(NAME grinnell.program.failing_check
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_gmr27};run;--check;${_p}/failing_check.gws;-o;${_o}/fail.png" -DEXIT=2
                 "-DSTDERR=failing_check.gws:3:1: error: expected channel 0 pixel \\(0, 0\\) = 06, found 05"
                 -DABSENT=${_o}/fail.png -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
add_test(NAME grinnell.program.strict_event
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_gmr27};run;${_p}/strict_event.gws" -DEXIT=2
                 "-DSTDERR=strict_event.gws:4:1: error: strict mode: bits 01400 of WGD are unused \\[reserved-bits\\]"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
add_test(NAME grinnell.program.missing_file
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_gmr27};run;${_o}/no_such.gws" -DEXIT=1
                 "-DSTDERR=gmr27: cannot read '.*no_such.gws'" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
add_test(NAME grinnell.program.usage
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_gmr27};run;--bogus" -DEXIT=2 "-DSTDERR=gmr27: .*bogus"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
add_test(NAME grinnell.program.unknown_config
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_gmr27};run;${_p}/picture.gws;--config;utah" -DEXIT=2
                 "-DSTDERR=gmr27: unknown configuration 'utah' \\(expected default or maryland\\)"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
add_test(NAME grinnell.program.help
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_gmr27};--help" -DEXIT=0 "-DSTDOUT=Each subcommand's --help lists its exit codes"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
# The live programs (docs/live.md): the server with its clients, and the window under xvfb-run
# (skipped, exit 77, only when xvfb-run is not installed). Mesa leaks a little inside the
# driver, so the window cases run without LeakSanitizer's leak check in an ASan build.
set(_live_env "GMR27=$<TARGET_FILE:gmr27>" "TOOL=$<TARGET_FILE:gmr27_test_tool>" "SOURCE=${PROJECT_SOURCE_DIR}"
              "ASAN_OPTIONS=detect_leaks=0")
list(APPEND _live_env "TEMPUS=$<TARGET_FILE:tempus>")
foreach(_case serve_clients serve_busy serve_events serve_guards window_replay window_serve window_render
              window_pick window_snapshot window_snapshot_paused window_golden)
  add_test(NAME grinnell.live.${_case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/live_program_test.sh ${_case})
  set_tests_properties(grinnell.live.${_case} PROPERTIES LABELS live SKIP_RETURN_CODE 77
                       ENVIRONMENT "${_live_env};WORK=${_o}/live_${_case}")
endforeach()

set_tests_properties(grinnell.program.bad_script grinnell.program.failing_check grinnell.program.strict_event
                     grinnell.program.missing_file grinnell.program.usage grinnell.program.unknown_config
                     grinnell.program.help PROPERTIES LABELS grinnell)
