invd_test(test_frames frames_test.cpp invd_world)
invd_test(test_polyline polyline_test.cpp invd_world)
invd_test(test_atomic_file atomic_file_test.cpp invd_world)
invd_test(test_route_ahead route_ahead_test.cpp invd_world)
