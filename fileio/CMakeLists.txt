# fileio: the one way the project writes a file (docs/architecture.md, "Writing files"). It depends
# on the standard library and POSIX only, so every other module, and every program, may use it.
tempus_library(fileio fileio::fileio
  src/commit_group.cpp
  src/input_file.cpp
  src/output_file.cpp
  src/posix_io.cpp
  src/same_file.cpp
  src/standard_output.cpp
  src/target.cpp
  src/temporary_name.cpp)
