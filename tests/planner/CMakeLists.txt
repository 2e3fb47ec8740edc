invd_test(test_baselines baselines_test.cpp invd_planner)
