# InVDriver: the model core (LibTorch). The public inference header is torch-free (pimpl).
find_package(Torch REQUIRED GLOBAL)  # GLOBAL: tests link the imported targets too
invd_library(invd_invdriver
  SOURCES config.cpp intra_attention.cpp layers.cpp
  DEPS invd_planner invd_world nlohmann_json::nlohmann_json ${TORCH_LIBRARIES})
