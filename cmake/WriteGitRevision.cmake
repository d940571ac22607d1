# Writes OUTPUT from TEMPLATE with AERL_GIT_REVISION = `git describe --always --dirty` of
# SOURCE_DIR ("unknown" outside a git tree). Run at every build; configure_file leaves OUTPUT
# untouched when the revision is unchanged, so nothing recompiles then.
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY "${SOURCE_DIR}" OUTPUT_VARIABLE AERL_GIT_REVISION
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT AERL_GIT_REVISION)
  set(AERL_GIT_REVISION "unknown")
endif()
configure_file("${TEMPLATE}" "${OUTPUT}" @ONLY)
