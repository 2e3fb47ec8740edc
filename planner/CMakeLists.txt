invd_library(invd_planner SOURCES baselines.cpp DEPS invd_world)
add_subdirectory(invdriver)
