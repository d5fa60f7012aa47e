# Run at every build (cmake -P, from the polymtsp_build_commit target): writes OUT, a header
# defining POLYMTSP_VERSION = "<project version>+<git commit>[-dirty]" for the bench run records,
# and rewrites it only when the text changes, so an unchanged tree recompiles nothing. Taken at
# build time, not at configure time: a build directory configured at an older commit still
# records the commit its binary was built from. Without git (a source tarball): "+unknown".
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY "${SRC}"
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
# Only polymtsp's own checkout counts: vendored inside another repository, git would name the
# parent's commit.
execute_process(COMMAND git rev-parse --show-toplevel WORKING_DIRECTORY "${SRC}"
                OUTPUT_VARIABLE top OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
file(REAL_PATH "${SRC}" src_real)
if(top)
  file(REAL_PATH "${top}" top)
endif()
if(NOT rc EQUAL 0 OR commit STREQUAL "" OR NOT top STREQUAL src_real)
  set(commit "unknown")
else()
  # Uncommitted changes to tracked files: the binary is not exactly that commit.
  execute_process(COMMAND git diff --quiet HEAD -- WORKING_DIRECTORY "${SRC}" RESULT_VARIABLE dirty ERROR_QUIET)
  if(NOT dirty EQUAL 0)
    string(APPEND commit "-dirty")
  endif()
endif()
set(text "#pragma once\n// Generated at build time by cmake/polymtspBuildCommit.cmake.\n#define POLYMTSP_VERSION \"${VERSION}+${commit}\"\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
