# Writes the version source at BUILD time (run by the trackdyn_version target on every build), so that a commit or
# an uncommitted edit after configuring still changes the version line that files and case hashes carry.
#   cmake -DSOURCE_DIR=<repo> -DIN=<version.cpp.in> -DOUT=<version.cpp> -DPROJECT_VERSION=<x.y.z> -P git_version.cmake
# TRACKDYN_GIT_HASH is `git describe --always --dirty`; on a tree with uncommitted edits of tracked files it also
# carries 8 hex digits of the SHA-1 of `git diff HEAD`, so two different edits give two versions ("-dirty" alone
# would not). configure_file rewrites OUT only when its text changes, so an unchanged tree recompiles nothing.
execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE TRACKDYN_GIT_HASH OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                RESULT_VARIABLE git_status)
if(NOT git_status EQUAL 0 OR NOT TRACKDYN_GIT_HASH)
  set(TRACKDYN_GIT_HASH "unknown")
elseif(TRACKDYN_GIT_HASH MATCHES "-dirty$")
  execute_process(COMMAND git diff HEAD --no-ext-diff --binary WORKING_DIRECTORY ${SOURCE_DIR}
                  OUTPUT_VARIABLE diff ERROR_QUIET)
  string(SHA1 diff_sha "${diff}")
  string(SUBSTRING "${diff_sha}" 0 8 diff_sha)
  string(APPEND TRACKDYN_GIT_HASH ".${diff_sha}")
endif()
configure_file(${IN} ${OUT} @ONLY)
