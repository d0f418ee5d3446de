# cmdline: what the four programs share on the command line. Their usage errors come from CLI11
# and are rewritten here, once, in the programs' own form ("tempus: error: ...").
tempus_library(cmdline cmdline::cmdline src/usage_error.cpp)
target_link_libraries(cmdline PUBLIC CLI11::CLI11)
