invd_library(invd_loop
  SOURCES vehicle_model.cpp config.cpp scenario_runner.cpp results.cpp suite_runner.cpp
          dataset_recorder.cpp video_observer.cpp
  DEPS invd_traffic invd_collision invd_metrics invd_planner invd_render yaml-cpp nlohmann_json::nlohmann_json)
