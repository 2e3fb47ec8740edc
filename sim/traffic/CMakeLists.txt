invd_library(invd_traffic
  SOURCES network.cpp route_path.cpp map_extraction.cpp scenario.cpp traffic_sim.cpp
  DEPS invd_world Boost::boost ${SUMO_LIB})
target_include_directories(invd_traffic PRIVATE ${SUMO_INCLUDE})
