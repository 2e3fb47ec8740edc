# InVDriver: the model core (LibTorch). The public inference header is torch-free (pimpl).
find_package(Torch REQUIRED GLOBAL)  # GLOBAL: tests link the imported targets too
invd_library(invd_invdriver
  SOURCES config.cpp intra_attention.cpp fast_kernels.cpp per_isa.cpp fast_norm.cpp fast_sampling.cpp fast_linear.cpp kernel_switch.cpp layers.cpp backbone.cpp bev_encoder.cpp map_decoder.cpp
    agent_decoder.cpp motion_decoder.cpp planning_head.cpp model.cpp
    hungarian.cpp losses.cpp inference.cpp learned_planners.cpp bench.cpp profile.cpp runtime.cpp
    batch.cpp dataset_index.cpp oversampling.cpp ego_mlp.cpp ego_mlp_planner.cpp train.cpp trainee.cpp
    train_state.cpp loss_log.cpp open_loop.cpp
    open_loop_geometry.cpp open_loop_ap.cpp open_loop_eval.cpp open_loop_report.cpp
    open_loop_draw.cpp image_swap_probe.cpp decode.cpp perception_noise.cpp gt_perception.cpp
    gt_planner.cpp agent_removal_probe.cpp distributed.cpp
  DEPS invd_planner invd_world nlohmann_json::nlohmann_json Boost::headers Eigen3::Eigen
    ${TORCH_LIBRARIES} ${CMAKE_DL_LIBS})
# at::parallel_for is a header template that uses OpenMP only where the including file is
# compiled with it: without the flag, fast_kernels.cpp ran every loop on the calling thread. It
# runs on LibTorch's own OpenMP threads (the same libgomp). Only the files of the planner's own
# kernels take the flag, and so they skip the precompiled header, which is built without it.
find_package(OpenMP REQUIRED COMPONENTS CXX)
set_source_files_properties(fast_kernels.cpp fast_norm.cpp fast_sampling.cpp fast_linear.cpp
                            TARGET_DIRECTORY invd_invdriver
                            PROPERTIES COMPILE_OPTIONS "${OpenMP_CXX_FLAGS}")
target_link_libraries(invd_invdriver PUBLIC ${OpenMP_CXX_LIBRARIES})
invd_torch_pch(invd_invdriver kernel_switch.cpp intra_attention.cpp layers.cpp backbone.cpp
  bev_encoder.cpp map_decoder.cpp agent_decoder.cpp motion_decoder.cpp planning_head.cpp model.cpp
  losses.cpp inference.cpp bench.cpp profile.cpp batch.cpp ego_mlp.cpp ego_mlp_planner.cpp train.cpp
  trainee.cpp train_state.cpp open_loop.cpp image_swap_probe.cpp decode.cpp gt_perception.cpp)
# distributed.cpp uses c10d's Gloo process group, whose header is empty without the define.
set_source_files_properties(distributed.cpp TARGET_DIRECTORY invd_invdriver
                            PROPERTIES COMPILE_DEFINITIONS "USE_C10D_GLOO;USE_DISTRIBUTED")
