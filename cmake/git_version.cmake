# Writes OUTPUT (a header defining GRAINPACK_GIT_DESCRIBE) from `git describe` of SOURCE_DIR,
# touching it only when the text changes, so that a build after a commit records the new version
# and a build without one recompiles nothing. Run at every build by the grainpack_git_version
# target.
execute_process(COMMAND git describe --always --dirty --abbrev=12 WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE describe OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT describe)
  set(describe "unknown (not a git checkout)")
endif()
set(text "/* Generated at build time by cmake/git_version.cmake; do not edit. */\n#define GRAINPACK_GIT_DESCRIBE \"${describe}\"\n")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
endif()
if(NOT "${old}" STREQUAL "${text}")
  file(WRITE ${OUTPUT} "${text}")
endif()
