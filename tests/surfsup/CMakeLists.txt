# SurfsUp tests: one executable per concept, every case its own CTest entry.
set(SURFSUP_TEST_LIBS Tempus::surfsup)
tempus_gtest(surfsup_validation_test SOURCES validation_test.cpp LIBS ${SURFSUP_TEST_LIBS})
tempus_gtest(surfsup_primitives_test SOURCES primitives_test.cpp LIBS ${SURFSUP_TEST_LIBS})
tempus_gtest(surfsup_transform_test SOURCES transform_test.cpp LIBS ${SURFSUP_TEST_LIBS})
tempus_gtest(surfsup_options_colour_test SOURCES options_colour_test.cpp LIBS ${SURFSUP_TEST_LIBS})
tempus_gtest(surfsup_reader_test SOURCES reader_test.cpp LIBS ${SURFSUP_TEST_LIBS})
tempus_gtest(surfsup_diagnostics_test SOURCES diagnostics_test.cpp LIBS ${SURFSUP_TEST_LIBS})
tempus_gtest(surfsup_obj_include_test SOURCES obj_include_test.cpp LIBS ${SURFSUP_TEST_LIBS})
tempus_gtest(surfsup_formatter_test SOURCES formatter_test.cpp LIBS ${SURFSUP_TEST_LIBS})

# The program, run as a subprocess: exit codes and output.
set(_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(_work ${CMAKE_CURRENT_BINARY_DIR}/cli)
function(surfsup_cli name)
  add_test(NAME surfsup.cli.${name}
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:surfsup> ${ARGN}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_surfsup.cmake)
endfunction()
surfsup_cli(help -DARGS=--help -DEXPECT_EXIT=0 "-DSTDOUT_REGEX=Each subcommand's --help lists its exit codes")
surfsup_cli(no_command -DARGS= -DEXPECT_EXIT=2
            "-DSTDERR_REGEX=^surfsup: error: a subcommand is required: one of check or format\nRun 'surfsup --help'")
surfsup_cli(unknown_flag "-DARGS=check|--frobnicate" -DEXPECT_EXIT=2
            "-DSTDERR_REGEX=^surfsup: error: unknown option '--frobnicate' for 'surfsup check'\n")
# An unknown option is named even when it made CLI11 miss the positional after it.
surfsup_cli(unknown_option_first "-DARGS=check|--bogus" -DEXPECT_EXIT=2
            "-DSTDERR_REGEX=^surfsup: error: unknown option '--bogus' for 'surfsup check'\n")
surfsup_cli(unknown_subcommand "-DARGS=chekc|x.surf" -DEXPECT_EXIT=2
            "-DSTDERR_REGEX=^surfsup: error: unknown subcommand 'chekc' \\(did you mean 'check'\\?\\); expected check or format\n")
surfsup_cli(missing_positional "-DARGS=format|--check" -DEXPECT_EXIT=2
            "-DSTDERR_REGEX=^surfsup: error: missing FILE for 'surfsup format'\nRun 'surfsup format --help' for usage")
surfsup_cli(bad_value "-DARGS=format|--check=maybe|x.surf" -DEXPECT_EXIT=2
            "-DSTDERR_REGEX=^surfsup: error: .*--check")
surfsup_cli(exclusive_modes "-DARGS=format|-i|--diff|x.surf" -DEXPECT_EXIT=2
            "-DSTDERR_REGEX=^surfsup: error: .*excludes")
surfsup_cli(check_good "-DARGS=check|${PROJECT_SOURCE_DIR}/scenes/primitives.surf" -DEXPECT_EXIT=0
            "-DSTDOUT_REGEX=object 'ball': sphere 12 24 0.6.*closed pass; outward pass; convex pass")
# The sample's open floor, plate and disc are what they are meant to be, not failures.
surfsup_cli(check_open_surfaces "-DARGS=check|${PROJECT_SOURCE_DIR}/scenes/primitives.surf" -DEXPECT_EXIT=0
            "-DSTDOUT_REGEX=object 'floor': rectangle 12 8[^\n]*\n[^\n]*\n[^\n]*\n[^\n]*\n    checks: finite pass; non-degenerate pass; planar pass; open surface: receives shadows; casts none unless 'casts on'; convex pass; paper caster no\n"
            "-DSTDOUT_NOT_REGEX=FAIL|is not closed")
surfsup_cli(check_bad "-DARGS=check|${_data}/bad.surf" -DEXPECT_EXIT=2
            "-DSTDERR_REGEX=bad.surf:2:14: error: malformed number '1.2.3' for the x size of 'box'.*bad.surf:3:12: error: undefined object 'crate'.*bad.surf: 2 errors")
# A file that cannot be read gives its error and nothing else: no empty symbol table.
surfsup_cli(check_missing "-DARGS=check|${_work}/no-such-file.surf" -DEXPECT_EXIT=2
            "-DSTDERR_REGEX=^[^\n]*no-such-file.surf: error: cannot read file[^\n]*\n$" -DSTDOUT_EMPTY=ON)
surfsup_cli(format_check_clean "-DARGS=format|--check|${PROJECT_SOURCE_DIR}/scenes/lights.surf"
            -DEXPECT_EXIT=0)
surfsup_cli(format_check_messy "-DARGS=format|--check|${_work}/check/u.surf" -DEXPECT_EXIT=2
            -DCOPY_FROM=${_data}/unformatted.surf -DCOPY_TO=${_work}/check/u.surf -DUNCHANGED=ON
            "-DSTDOUT_REGEX=u.surf: would be reformatted")
# By default the formatted text goes to standard output and the file stays as it was.
surfsup_cli(format_prints "-DARGS=format|${_work}/print/u.surf" -DEXPECT_EXIT=0
            -DCOPY_FROM=${_data}/unformatted.surf -DCOPY_TO=${_work}/print/u.surf -DUNCHANGED=ON
            -DSTDOUT_FILE=${_data}/formatted.surf)
surfsup_cli(format_rewrites "-DARGS=format|-i|${_work}/rewrite/u.surf" -DEXPECT_EXIT=0
            -DCOPY_FROM=${_data}/unformatted.surf -DCOPY_TO=${_work}/rewrite/u.surf
            -DEXPECT_FILE=${_data}/formatted.surf "-DSTDOUT_REGEX=u.surf: reformatted")
# --diff: diff -u of the file against its formatted text; the file stays as it was.
surfsup_cli(format_diff "-DARGS=format|--diff|${_work}/diff/u.surf" -DEXPECT_EXIT=0
            -DCOPY_FROM=${_data}/unformatted.surf -DCOPY_TO=${_work}/diff/u.surf -DUNCHANGED=ON
            "-DSTDOUT_REGEX=^--- [^\n]*/u.surf\n\\+\\+\\+ [^\n]*/u.surf \\(formatted\\)\n@@ -1")
surfsup_cli(format_diff_clean "-DARGS=format|--diff|${PROJECT_SOURCE_DIR}/scenes/lights.surf" -DEXPECT_EXIT=0
            -DSTDOUT_EMPTY=ON)
surfsup_cli(format_refuses_errors "-DARGS=format|-i|${_work}/bad/bad.surf" -DEXPECT_EXIT=2
            -DCOPY_FROM=${_data}/bad.surf -DCOPY_TO=${_work}/bad/bad.surf -DUNCHANGED=ON
            "-DSTDERR_REGEX=bad.surf: not formatted: the file has errors" -DSTDOUT_EMPTY=ON)
surfsup_cli(format_unwritable "-DARGS=format|-i|${_work}/readonly/u.surf" -DEXPECT_EXIT=1
            -DCOPY_FROM=${_data}/unformatted.surf -DCOPY_TO=${_work}/readonly/u.surf
            -DREADONLY_DIR=ON -DUNCHANGED=ON "-DSTDERR_REGEX=cannot write")
set_tests_properties(surfsup.cli.format_unwritable PROPERTIES
                    SKIP_REGULAR_EXPRESSION "skipped: running as root")
