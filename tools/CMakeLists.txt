add_executable(invdrive main.cpp commands.cpp dataset_commands.cpp learn_commands.cpp
  dagger_command.cpp bench.cpp bench_loop.cpp compare_command.cpp compare_video.cpp ablate_command.cpp
  ablate_config.cpp ablate_table.cpp ablate_open_loop.cpp bench_collision.cpp child_process.cpp interval_chart.cpp network_generator.cpp)
target_link_libraries(invdrive PRIVATE invd_suite invd_invdriver CLI11::CLI11 spdlog::spdlog benchmark::benchmark)
target_include_directories(invdrive PRIVATE ${PROJECT_SOURCE_DIR})
# --planner python:MODULE:CALLABLE embeds Python where pybind11 was found (tools/pybind/).
if(TARGET invd_python)
  target_sources(invdrive PRIVATE python_planner.cpp)
  target_link_libraries(invdrive PRIVATE invd_python pybind11::embed)
else()
  target_sources(invdrive PRIVATE python_planner_stub.cpp)
endif()
invd_torch_pch(invdrive learn_commands.cpp dagger_command.cpp)
