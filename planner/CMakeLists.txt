invd_library(invd_planner SOURCES baselines.cpp mixture.cpp dataset.cpp planner_factory.cpp scene_labels.cpp bev_raster.cpp
  DEPS invd_world nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(invd_planner SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
if(NOT INVD_SIM_ONLY)
  add_subdirectory(invdriver)
endif()
