# tempus_commit(OUT DIR): the commit `git describe` names for the source tree DIR, as "g1a2b3c4"
# ("g1a2b3c4-dirty" with uncommitted changes), or "" when DIR is not in a git work tree or git
# is missing (a release archive). Used when the build is configured (version/) and by its test,
# which runs it with cmake -P.
function(tempus_commit out dir)
  set(${out} "" PARENT_SCOPE)
  find_package(Git QUIET)
  if(NOT GIT_FOUND)
    return()
  endif()
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --long --abbrev=7 --dirty=-dirty
                  WORKING_DIRECTORY ${dir}
                  OUTPUT_VARIABLE describe OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE result ERROR_QUIET)
  # Without a tag: the bare hash; after a tag v0.2.0: v0.2.0-N-g<hash>.
  if(result EQUAL 0 AND describe MATCHES "(^|-g)([0-9a-f]+)(-dirty)?$")
    set(${out} "g${CMAKE_MATCH_2}${CMAKE_MATCH_3}" PARENT_SCOPE)
  endif()
endfunction()

# tempus_commit_configure_depends(DIR): configure again when the tree's HEAD moves (git's HEAD
# file and the branch file it names), so that --version follows a new commit.
function(tempus_commit_configure_depends dir)
  find_package(Git QUIET)
  if(NOT GIT_FOUND)
    return()
  endif()
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --git-path HEAD WORKING_DIRECTORY ${dir}
                  OUTPUT_VARIABLE head OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE result
                  ERROR_QUIET)
  if(NOT result EQUAL 0)
    return()
  endif()
  cmake_path(ABSOLUTE_PATH head BASE_DIRECTORY ${dir} NORMALIZE)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${head})
  file(READ ${head} head_text)
  if(head_text MATCHES "^ref: ([^\n]+)")
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --git-path ${CMAKE_MATCH_1}
                    WORKING_DIRECTORY ${dir} OUTPUT_VARIABLE branch OUTPUT_STRIP_TRAILING_WHITESPACE
                    ERROR_QUIET)
    cmake_path(ABSOLUTE_PATH branch BASE_DIRECTORY ${dir} NORMALIZE)
    # A branch kept only in packed-refs has no file of its own; HEAD still names it.
    if(EXISTS ${branch})
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${branch})
    endif()
  endif()
endfunction()
