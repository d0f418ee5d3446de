# The one writer (fileio): its methods, names, groups and checks in unit tests (fileio_tests).
tempus_gtest(fileio_tests
  SOURCES output_file_test.cpp commit_group_test.cpp same_file_test.cpp standard_output_test.cpp
  LIBS fileio::fileio LABELS fileio)
