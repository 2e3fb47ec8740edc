# InVDriver: the model core (LibTorch). The public inference header is torch-free (pimpl).
find_package(Torch REQUIRED GLOBAL)  # GLOBAL: tests link the imported targets too
invd_library(invd_invdriver
  SOURCES config.cpp intra_attention.cpp layers.cpp backbone.cpp bev_encoder.cpp map_decoder.cpp
    agent_decoder.cpp motion_decoder.cpp planning_head.cpp model.cpp
    hungarian.cpp losses.cpp inference.cpp bench.cpp runtime.cpp
    batch.cpp dataset_index.cpp ego_mlp.cpp ego_mlp_planner.cpp train.cpp open_loop.cpp
  DEPS invd_planner invd_world nlohmann_json::nlohmann_json ${TORCH_LIBRARIES})
