invd_library(invd_loop
  SOURCES vehicle_model.cpp plan_check.cpp yaml_reader.cpp scenario_config.cpp suite_config.cpp
          loop_config.cpp dagger_config.cpp yaml_json.cpp scenario_runner.cpp run_result.cpp
          dataset_recorder.cpp video_observer.cpp loop_stepper.cpp
  DEPS invd_traffic invd_collision invd_metrics invd_planner invd_render yaml-cpp nlohmann_json::nlohmann_json
       spdlog::spdlog)
