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
if(TARGET surfsup)
  set(_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
  set(_work ${CMAKE_CURRENT_BINARY_DIR}/cli)
  function(surfsup_cli name)
    add_test(NAME surfsup.cli.${name}
             COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:surfsup> ${ARGN}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/run_surfsup.cmake)
  endfunction()
  surfsup_cli(help -DARGS=--help -DEXPECT_EXIT=0 "-DSTDOUT_REGEX=Each subcommand's --help lists its exit codes")
  surfsup_cli(no_command -DARGS= -DEXPECT_EXIT=2)
  surfsup_cli(unknown_flag "-DARGS=check|--frobnicate" -DEXPECT_EXIT=2)
  surfsup_cli(check_good "-DARGS=check|${PROJECT_SOURCE_DIR}/scenes/primitives.surf" -DEXPECT_EXIT=0
              "-DSTDOUT_REGEX=object 'ball': sphere 12 24 0.6.*closed pass; outward pass; convex pass")
  surfsup_cli(check_bad "-DARGS=check|${_data}/bad.surf" -DEXPECT_EXIT=2
              "-DSTDERR_REGEX=bad.surf:2:14: error: malformed number '1.2.3' for the x size of 'box'.*bad.surf:3:12: error: undefined object 'crate'.*bad.surf: 2 errors")
  surfsup_cli(check_missing "-DARGS=check|${_work}/no-such-file.surf" -DEXPECT_EXIT=2
              "-DSTDERR_REGEX=no-such-file.surf: error: cannot read file")
  surfsup_cli(format_check_clean "-DARGS=format|--check|${PROJECT_SOURCE_DIR}/scenes/lights.surf"
              -DEXPECT_EXIT=0)
  surfsup_cli(format_check_messy "-DARGS=format|--check|${_work}/check/u.surf" -DEXPECT_EXIT=2
              -DCOPY_FROM=${_data}/unformatted.surf -DCOPY_TO=${_work}/check/u.surf -DUNCHANGED=ON
              "-DSTDOUT_REGEX=u.surf: would be reformatted")
  surfsup_cli(format_rewrites "-DARGS=format|${_work}/rewrite/u.surf" -DEXPECT_EXIT=0
              -DCOPY_FROM=${_data}/unformatted.surf -DCOPY_TO=${_work}/rewrite/u.surf
              -DEXPECT_FILE=${_data}/formatted.surf "-DSTDOUT_REGEX=u.surf: reformatted")
  surfsup_cli(format_refuses_errors "-DARGS=format|${_work}/bad/bad.surf" -DEXPECT_EXIT=2
              -DCOPY_FROM=${_data}/bad.surf -DCOPY_TO=${_work}/bad/bad.surf -DUNCHANGED=ON
              "-DSTDERR_REGEX=bad.surf: not formatted: the file has errors")
  surfsup_cli(format_unwritable "-DARGS=format|${_work}/readonly/u.surf" -DEXPECT_EXIT=1
              -DCOPY_FROM=${_data}/unformatted.surf -DCOPY_TO=${_work}/readonly/u.surf
              -DREADONLY_DIR=ON -DUNCHANGED=ON "-DSTDERR_REGEX=cannot write")
  set_tests_properties(surfsup.cli.format_unwritable PROPERTIES
                      SKIP_REGULAR_EXPRESSION "skipped: running as root")
endif()
