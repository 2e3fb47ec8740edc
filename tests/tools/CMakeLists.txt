# The layer table (README.md "Layers"): every #include in sim/ render/ planner/ tools/ and the
# libraries' CMake dependencies.
invd_test(test_layers layers_test.cpp)
# tools/slurm against a real single-node Slurm (Debian's slurm-wlm, installed by the test when
# missing and run as root); exit 77 (no packages, no root, daemons that cannot start) is a skip
# with its reason in the test's output.
add_test(NAME SlurmIntegration
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_integration_test.sh $<TARGET_FILE:invdrive>)
set_tests_properties(SlurmIntegration PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 RUN_SERIAL TRUE)
# tools/train-shipped --dry-run: the from-scratch recipe lists its stages and reads files that exist.
add_test(NAME TrainShippedRecipe COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/train_shipped_test.sh)
# tools/table2-camera: its stages, keeping finished rows for a commit and restoring them.
add_test(NAME Table2CameraKeepAndRestore
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/table2_camera_test.sh)
# Scenarios on generated networks (netgenerate) and the disjoint generator seeds.
invd_test(test_network_generator network_generator_test.cpp invd_loop)
target_sources(test_network_generator PRIVATE ${PROJECT_SOURCE_DIR}/tools/network_generator.cpp)
target_include_directories(test_network_generator PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_network_generator PRIVATE spdlog::spdlog)
# invdrive ablate end to end on a tiny recipe (runs the invdrive binary).
if(TARGET invd_invdriver)
  invd_test(test_ablate ablate_test.cpp invd_loop invd_invdriver)
  target_sources(test_ablate PRIVATE ${PROJECT_SOURCE_DIR}/tools/ablate_config.cpp)
  target_include_directories(test_ablate PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(test_ablate invdrive)
  invd_test(test_compare_command compare_command_test.cpp invd_render)
  add_dependencies(test_compare_command invdrive)
endif()
# invdrive dagger --dist with two ranks on this machine (runs the invdrive binary).
if(TARGET invd_invdriver)
  invd_test(test_dagger_command dagger_command_test.cpp nlohmann_json::nlohmann_json)
  add_dependencies(test_dagger_command invdrive)
endif()
