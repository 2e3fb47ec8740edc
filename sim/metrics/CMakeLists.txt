invd_library(invd_metrics
  SOURCES motion_profile.cpp scenario_metrics.cpp suite_metrics.cpp compare.cpp
          hierarchical_bootstrap.cpp
  DEPS invd_world nlohmann_json::nlohmann_json)
