invd_library(invd_world SOURCES types.cpp frames.cpp polyline.cpp camera_rig.cpp atomic_file.cpp DEPS Eigen3::Eigen)
