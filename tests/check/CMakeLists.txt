# The invariant checks: the message of each form, in death tests. check_test.cpp uses the build's
# own setting, dcheck_on_test.cpp and dcheck_off_test.cpp force DCHECK on and off, so every build
# shows both forms.
tempus_gtest(check_test SOURCES check_test.cpp dcheck_on_test.cpp dcheck_off_test.cpp
             LIBS Tempus::check)
# Whether this build checks DCHECK: without NDEBUG (the build types other than the release ones),
# or with TEMPUS_DCHECK (the asan preset).
if(TEMPUS_DCHECK OR NOT CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo|MinSizeRel)$")
  target_compile_definitions(check_test PRIVATE TEMPUS_TEST_DCHECK_EXPECTED=1)
else()
  target_compile_definitions(check_test PRIVATE TEMPUS_TEST_DCHECK_EXPECTED=0)
endif()
