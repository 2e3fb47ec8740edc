# Writes OUT (invd_version.h) with `git describe --always --dirty` of SRC, touching it only when
# the version changed, so a new commit recompiles one file.
execute_process(COMMAND git -C "${SRC}" describe --always --dirty
                OUTPUT_VARIABLE version OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE rc ERROR_QUIET)
if(NOT rc EQUAL 0 OR version STREQUAL "")
  set(version "unknown")
endif()
file(WRITE "${OUT}.tmp" "#define INVD_VERSION \"${version}\"\n")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${OUT}.tmp" "${OUT}")
