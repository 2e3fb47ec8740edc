# Suites over worker processes: jobs, children, shards, provenance, resume, stop signals, and the
# one run a child makes (run_one).
invd_library(invd_suite
  SOURCES provenance.cpp suite_runner.cpp shards.cpp suite_jobs.cpp run_one.cpp stop_signals.cpp
  DEPS invd_loop invd_report nlohmann_json::nlohmann_json spdlog::spdlog)

# The version results record (provenance.cpp), refreshed on every build.
set(INVD_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/invd_version.h)
add_custom_target(invd_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${INVD_VERSION_HEADER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/version.cmake
  BYPRODUCTS ${INVD_VERSION_HEADER})
add_dependencies(invd_suite invd_version)
target_include_directories(invd_suite PRIVATE ${CMAKE_BINARY_DIR}/generated)
