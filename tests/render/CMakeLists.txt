invd_test(test_camera_rig camera_rig_test.cpp invd_world)
invd_test(test_scene_renderer scene_renderer_test.cpp invd_render)
invd_test(test_rollout_video video_writer_test.cpp invd_render)
invd_test(test_bev_canvas bev_canvas_test.cpp invd_render)
invd_test(test_render_mesh mesh_test.cpp invd_render)
# Not a test: a speed and memory check on a real map (needs the traffic layer for the map).
add_executable(render_speed_check EXCLUDE_FROM_ALL render_speed_check.cpp)
target_link_libraries(render_speed_check PRIVATE invd_render invd_traffic)
target_compile_definitions(render_speed_check PRIVATE INVD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
