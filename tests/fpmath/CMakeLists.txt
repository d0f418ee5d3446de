# fpmath against an independent answer: GCC's binary128 functions (libquadmath), rounded to double
# (the arguments from tempus's SplitMix64).
tempus_gtest(fpmath_test SOURCES elementary_test.cpp LIBS Tempus::fpmath Tempus::tempus_core quadmath)
