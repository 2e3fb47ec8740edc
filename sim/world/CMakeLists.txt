invd_library(invd_world SOURCES types.cpp frames.cpp polyline.cpp camera_rig.cpp atomic_file.cpp route_ahead.cpp DEPS Eigen3::Eigen)
