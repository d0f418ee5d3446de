# The one table of exit codes (cli/exit_codes.h): the README's copy is the table's Markdown
# (TEMPUS_UPDATE_GOLDEN=1 rewrites it), every subcommand's --help ends with its rows, and the
# progress line and stop signals behave as cli/ says; an enumerated option takes the words of its
# table and no other (cli/choices.h).
tempus_gtest(cli_tests SOURCES exit_codes_test.cpp progress_test.cpp run_gate_test.cpp choices_test.cpp
             LIBS cli::cli tempus::cli_numbers tempus::tempus LABELS docs)
target_compile_definitions(cli_tests PRIVATE
  TEMPUS_PROGRAM="$<TARGET_FILE:tempus>" GMR27_PROGRAM="$<TARGET_FILE:gmr27>"
  SURFSUP_PROGRAM="$<TARGET_FILE:surfsup>" PERFPLOT_PROGRAM="$<TARGET_FILE:perfplot>")
