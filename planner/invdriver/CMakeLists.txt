# InVDriver: the model core (LibTorch). The public inference header is torch-free (pimpl).
find_package(Torch REQUIRED GLOBAL)  # GLOBAL: tests link the imported targets too
invd_library(invd_invdriver
  SOURCES model/config.cpp model/intra_attention.cpp fast/fast_kernels.cpp fast/attention_grad.cpp fast/per_isa.cpp fast/fast_norm.cpp fast/fast_sampling.cpp fast/fast_linear.cpp fast/kernel_switch.cpp model/layers.cpp model/backbone.cpp model/depth_head.cpp model/bev_encoder.cpp model/bev_heads.cpp model/temporal_fusion.cpp model/map_decoder.cpp
    model/agent_decoder.cpp model/motion_decoder.cpp model/planning_head.cpp model/route_frame.cpp model/model.cpp
    train/hungarian.cpp train/losses.cpp train/plan_constraints.cpp inference.cpp learned_planners.cpp bench.cpp profile.cpp runtime.cpp
    train/batch.cpp train/dataset_index.cpp train/oversampling.cpp ego_mlp.cpp ego_mlp_planner.cpp train/train.cpp train/trainee.cpp
    train/train_state.cpp train/loss_log.cpp eval/open_loop.cpp
    eval/open_loop_geometry.cpp eval/open_loop_ap.cpp eval/open_loop_eval.cpp eval/open_loop_report.cpp
    eval/open_loop_draw.cpp eval/image_swap_probe.cpp eval/decode.cpp model/perception_noise.cpp model/gt_perception.cpp
    gt_planner.cpp eval/agent_removal_probe.cpp eval/lead_detection.cpp train/distributed.cpp train/dense_metrics.cpp train/bev_cache.cpp train/previous_keyframe.cpp train/train_bench.cpp
  DEPS invd_planner invd_world nlohmann_json::nlohmann_json Boost::headers Eigen3::Eigen
    ${TORCH_LIBRARIES} ${CMAKE_DL_LIBS})
# at::parallel_for is a header template that uses OpenMP only where the including file is
# compiled with it: without the flag, fast/fast_kernels.cpp ran every loop on the calling thread. It
# runs on LibTorch's own OpenMP threads (the same libgomp). Only the files of the planner's own
# kernels take the flag, and so they skip the precompiled header, which is built without it.
find_package(OpenMP REQUIRED COMPONENTS CXX)
set_source_files_properties(fast/fast_kernels.cpp fast/attention_grad.cpp fast/fast_norm.cpp fast/fast_sampling.cpp fast/fast_linear.cpp
                            TARGET_DIRECTORY invd_invdriver
                            PROPERTIES COMPILE_OPTIONS "${OpenMP_CXX_FLAGS}")
target_link_libraries(invd_invdriver PUBLIC ${OpenMP_CXX_LIBRARIES})
invd_torch_pch(invd_invdriver fast/kernel_switch.cpp model/intra_attention.cpp model/layers.cpp model/backbone.cpp model/depth_head.cpp model/bev_heads.cpp model/temporal_fusion.cpp
  model/bev_encoder.cpp model/map_decoder.cpp model/agent_decoder.cpp model/motion_decoder.cpp model/planning_head.cpp model/route_frame.cpp model/model.cpp
 train/losses.cpp train/plan_constraints.cpp inference.cpp bench.cpp profile.cpp train/batch.cpp ego_mlp.cpp ego_mlp_planner.cpp train/train.cpp
  train/trainee.cpp train/train_state.cpp eval/open_loop.cpp eval/image_swap_probe.cpp eval/decode.cpp model/gt_perception.cpp
  train/dense_metrics.cpp train/bev_cache.cpp train/previous_keyframe.cpp train/train_bench.cpp)
# Unity builds: each folder's LibTorch files compile as one translation unit, so that LibTorch's
# inline code is instantiated and compiled once per group instead of once per file (the library
# from scratch without ccache on 2 cores: 277 s -> 151 s wall). A change to one file then rebuilds
# its group: -DINVD_UNITY=OFF for file-by-file development builds. Names in an anonymous namespace
# must differ between the files of a group.
option(INVD_UNITY "compile invd_invdriver's LibTorch files one unit per folder" ON)
if(INVD_UNITY)
  set_target_properties(invd_invdriver PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  set(unity_groups
    "perception:model/backbone.cpp,model/depth_head.cpp,model/bev_encoder.cpp,model/bev_heads.cpp,model/temporal_fusion.cpp,model/map_decoder.cpp,model/agent_decoder.cpp,model/gt_perception.cpp"
    "model:model/intra_attention.cpp,model/layers.cpp,model/motion_decoder.cpp,model/planning_head.cpp,model/route_frame.cpp,model/model.cpp,fast/kernel_switch.cpp"
    "train:train/losses.cpp,train/plan_constraints.cpp,train/batch.cpp,train/train.cpp,train/trainee.cpp,train/train_state.cpp,train/dense_metrics.cpp,train/bev_cache.cpp,train/previous_keyframe.cpp,train/train_bench.cpp"
    "run:inference.cpp,bench.cpp,profile.cpp,ego_mlp.cpp,ego_mlp_planner.cpp,eval/open_loop.cpp,eval/image_swap_probe.cpp,eval/decode.cpp")
  foreach(group IN LISTS unity_groups)
    string(REPLACE ":" ";" parts "${group}")
    list(POP_FRONT parts name)
    string(REPLACE "," ";" parts "${parts}")
    set_source_files_properties(${parts} TARGET_DIRECTORY invd_invdriver PROPERTIES UNITY_GROUP ${name})
  endforeach()
endif()
# train/distributed.cpp uses c10d's Gloo process group, whose header is empty without the define.
set_source_files_properties(train/distributed.cpp TARGET_DIRECTORY invd_invdriver
                            PROPERTIES COMPILE_DEFINITIONS "USE_C10D_GLOO;USE_DISTRIBUTED")
