# tools/suite: provenance, shards, one run's files, and suites over child processes.
invd_test(test_provenance provenance_test.cpp invd_suite)
invd_test(test_shards shards_test.cpp invd_suite)
invd_test(test_run_one run_one_test.cpp invd_suite)
if(TARGET invdrive)  # these run the invdrive binary
  invd_test(test_suite_runner suite_runner_test.cpp invd_suite)
  add_dependencies(test_suite_runner invdrive)
  add_executable(throwing_planner_child throwing_planner_child.cpp)
  target_link_libraries(throwing_planner_child PRIVATE invd_suite)
  add_dependencies(test_suite_runner throwing_planner_child)
  # SIGTERM / SIGINT to a suite of two workers.
  invd_test(test_stop_signals stop_signals_test.cpp invd_suite)
  add_dependencies(test_stop_signals invdrive)
endif()
