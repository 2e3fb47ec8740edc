invd_library(invd_collision
  SOURCES box_overlap.cpp drivable_area.cpp collision_checker.cpp ttc.cpp red_light.cpp
          infractions.cpp
  DEPS invd_world fcl Boost::headers)
