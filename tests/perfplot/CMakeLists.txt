# perfplot: the JSON reader, the runs and series, the axes, and the chart's words executed on the
# emulated device, in memory (perfplot_tests); and the program as a subprocess, one CTest entry
# each (tests/programs/run_steps.cmake), its images checked by decoded pixels with png_check.
tempus_gtest(perfplot_tests
  SOURCES json_test.cpp axis_test.cpp series_test.cpp chart_test.cpp
  LIBS perfplot::core Tempus::grinnell_device LABELS perfplot)

add_executable(png_check png_check.cpp)
tempus_link_imageio(png_check)

set(P $<TARGET_FILE:perfplot>)
set(K $<TARGET_FILE:png_check>)
set(_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(_scaling ${_data}/scaling.json)
set(_work ${CMAKE_CURRENT_BINARY_DIR}/work)

# perfplot_test(NAME STEP1 "prog|args" [EXIT1 n] [STDERR1 re] ...): run_steps.cmake in its own dir.
function(perfplot_test name)
  steps_test(perfplot "perfplot" ${name} ${ARGN})
endfunction()

# Two series on log axes: the PNG has the chart's size, both series' colours (red and blue), not
# the third's (green), and the white of the axes and text.
set(_points "--series|one thread=^pointSources/[0-9]+/1/|--series|two threads=^pointSources/[0-9]+/2/")
perfplot_test(point_sources
  STEP1 "${P}|${_scaling}|-o|plot.png|--title|Point sources|${_points}|--log-x|--log-y|--size|512x384"
  STEP2 "${K}|size|plot.png|512|384"
  STEP3 "${K}|colour|plot.png|255|85|85|200"
  STEP4 "${K}|colour|plot.png|85|170|255|200"
  STEP5 "${K}|colour|plot.png|85|221|85|0|0"
  STEP6 "${K}|colour|plot.png|255|255|255|1000")
# A counter over repetitions without aggregates (their median), in a small chart.
perfplot_test(counter_from_repetitions
  STEP1 "${P}|${_scaling}|-o|box.png|--y|peak_cells_mib|--series|peak=^boxSize/|--log-x|--log-y|--size|256x200"
  STEP2 "${K}|size|box.png|256|200"
  STEP3 "${K}|colour|box.png|255|85|85|40"
  STEP4 "${K}|colour|box.png|85|170|255|0|0")
# A failed run is left out with a note; the others are plotted.
perfplot_test(failed_run_left_out
  STEP1 "${P}|${_scaling}|-o|casters.png|--series|casters=^casters/|--log-x|--size|200x150"
  STDERR1 "perfplot: note: 'casters/100/real_time' failed: scene \"casters100.surf\" not found; left out"
  STEP2 "${K}|colour|casters.png|255|85|85|20")
# The words as a trace: gmr27 replays them to the same picture.
perfplot_test(trace_replays_to_the_same_picture
  STEP1 "${P}|${_scaling}|-o|a.png|${_points}|--log-x|--trace|t.gmr|--size|400x300"
  STEP2 "$<TARGET_FILE:gmr27>|replay|t.gmr|-o|b.png"
  STEP3 "${K}|same|a.png|b.png")

# Bad input: exit 2 with the place, and no file.
perfplot_test(bad_json_has_line_and_column
  STEP1 "${P}|${_data}/bad_trailing_comma.json|-o|plot.png"
  EXIT1 2
  STDERR1 "bad_trailing_comma.json:9:5: error: syntax error while parsing object key - unexpected '}'; expected string literal"
  ABSENT1 plot.png)
perfplot_test(series_matching_nothing
  STEP1 "${P}|${_scaling}|-o|plot.png|--series|none=^nothing/"
  EXIT1 2 STDERR1 "error: --series 'none=\\^nothing/' matches no benchmark run" ABSENT1 plot.png)
perfplot_test(runs_with_the_same_x
  STEP1 "${P}|${_scaling}|-o|plot.png"
  EXIT1 2
  STDERR1 "series 'pointSources': 'pointSources/1/1/real_time' and 'pointSources/1/2/real_time' have the same x"
  ABSENT1 plot.png)
perfplot_test(usage_errors
  STEP1 "${P}|${_scaling}|-o|plot.png|--size|600x400"
  EXIT1 2 STDERR1 "the chart must be 128 to 512 pixels each way" ABSENT1 plot.png
  STEP2 "${P}|${_scaling}|-o|plot.png|--size|big"
  EXIT2 2 STDERR2 "--size takes WxH, like 512x384, not 'big'"
  STEP3 "${P}|${_scaling}"
  EXIT3 2 STDERR3 "^perfplot: error: missing --output\nRun 'perfplot --help' for usage"
  STEP4 "${P}|${_scaling}|-o|plot.png|--series|nolabel"
  EXIT4 2 STDERR4 "--series takes LABEL=REGEX, not 'nolabel'")
# One voice: perfplot has no subcommands, so a stray word is an unexpected argument.
perfplot_test(cli_usage_errors
  STEP1 "${P}|${_scaling}|extra.json|-o|plot.png"
  EXIT1 2 STDERR1 "^perfplot: error: unexpected argument 'extra.json'\nRun 'perfplot --help' for usage\\.\n$" ABSENT1 plot.png
  STEP2 "${P}|${_scaling}|-o|plot.png|--log-z"
  EXIT2 2 STDERR2 "^perfplot: error: unknown option '--log-z' \\(did you mean '--log-x'\\?\\)\n" ABSENT2 plot.png
  STEP3 "${P}|-o|plot.png"
  EXIT3 2 STDERR3 "^perfplot: error: missing RESULTS\n" ABSENT3 plot.png
  STEP4 "${P}|${_scaling}|-o|plot.png|--x-arg|99"
  EXIT4 2 STDERR4 "^perfplot: error: invalid value for --x-arg: value 99 not in range 1 to 16\n" ABSENT4 plot.png)
perfplot_test(help_gives_the_exit_codes
  STEP1 "${P}|--help"
  STDOUT1 "Exit codes \\(the README's table.*2 +bad input")
# Too many series at once: refused before any is matched (--series) or at the ninth family, so a
# file of thousands of families is refused without matching them all; a folder is bad input.
set(_nine "")
foreach(_i RANGE 1 9)
  string(APPEND _nine "|--series|s${_i}=^pointSources/${_i}/")
endforeach()
perfplot_test(too_many_series
  STEP1 "${P}|${_scaling}|-o|plot.png${_nine}"
  EXIT1 2 STDERR1 "^perfplot: error: 9 --series, but at most 8 can be told apart" ABSENT1 plot.png
  STEP2 "${P}|${_data}/nine_families.json|-o|plot.png"
  EXIT2 2 STDERR2 "more than 8 series \\(one per benchmark family\\), but at most 8 can be told apart"
  ABSENT2 plot.png
  STEP3 "${P}|${_data}|-o|plot.png"
  EXIT3 2 STDERR3 "perfplot: error: cannot read '[^']*data': it is a directory, not a file" ABSENT3 plot.png)
# Files that cannot be read or written: exit 1.
perfplot_test(unreadable_and_unwritable
  STEP1 "${P}|missing.json|-o|plot.png"
  EXIT1 1 STDERR1 "perfplot: error: cannot read 'missing.json'" ABSENT1 plot.png
  STEP2 "${P}|${_scaling}|-o|no/such/dir/plot.png|${_points}"
  EXIT2 1 STDERR2 "perfplot: error: cannot write")
