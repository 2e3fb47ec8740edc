invd_library(invd_loop
  SOURCES vehicle_model.cpp plan_check.cpp provenance.cpp yaml_reader.cpp scenario_config.cpp
          suite_config.cpp loop_config.cpp dagger_config.cpp yaml_json.cpp scenario_runner.cpp
          results.cpp suite_runner.cpp shards.cpp dataset_recorder.cpp video_observer.cpp
          run_trace.cpp svg_plot.cpp html_common.cpp run_page.cpp compare_page.cpp
          ablate_page.cpp
          loop_stepper.cpp run_one.cpp suite_jobs.cpp simulator.cpp stop_signals.cpp
  DEPS invd_traffic invd_collision invd_metrics invd_planner invd_render yaml-cpp nlohmann_json::nlohmann_json
       spdlog::spdlog)

# The version results record (provenance.cpp), refreshed on every build.
set(INVD_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/invd_version.h)
add_custom_target(invd_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${INVD_VERSION_HEADER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/version.cmake
  BYPRODUCTS ${INVD_VERSION_HEADER})
add_dependencies(invd_loop invd_version)
target_include_directories(invd_loop PRIVATE ${CMAKE_BINARY_DIR}/generated)
