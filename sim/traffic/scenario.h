// A scenario as plain structs (loaded from YAML by sim/loop/config.h), and its check against
// the network: edges, connections, lanes, positions, event targets.
#pragma once

#include <string>
#include <vector>

#include "sim/traffic/network.h"

namespace invd {

struct RouteSpec {
  std::vector<std::string> edges;  // explicit edges, or empty and from/to set
  std::string from, to;
};

struct EgoSpec {
  RouteSpec route;
  double depart_pos = 0;  // m along the first edge (front bumper, as SUMO)
  int depart_lane = -1;   // -1: the rightmost lane that allows passenger cars (resolveAndCheck)
  double depart_speed = 0;
  double arrival_pos = -1;  // m along the last edge where the route ends; < 0: its end
};

struct TrafficSpec {
  double vehicles_per_hour = 0;
  int initial_vehicles = 0;
  double pedestrians_per_hour = 0;
  double spawn_radius = 300;  // m around the ego route where background traffic starts and ends
};

struct ActorSpec {
  std::string id;
  std::string type = "car";  // car, truck, bus, bicycle, motorcycle
  RouteSpec route;           // empty = the ego route
  double depart_pos = 0;
  int depart_lane = -1;  // -1: the rightmost lane that allows passenger cars
  double depart_speed = 0;
  double max_speed = -1;  // < 0: the type's default
};

struct EventSpec {
  double at = 0;
  std::string type;               // brake, cut_in, pedestrian_crossing
  std::string target;             // actor id or "lead" (brake, cut_in)
  double decel = 6.0;             // brake
  double hold = -1;               // brake: seconds to stay stopped before driving on; < 0: for good
  std::string crossing = "auto";  // pedestrian_crossing: crossing edge id or auto
  double speed = 1.4;             // pedestrian_crossing walking speed
};

struct RenderSpec {
  double sun_elevation = 45, sun_azimuth = 135, fog = 0, brightness = 1;
};

struct ScenarioSpec {
  std::string name;
  std::string file;      // the YAML it came from
  std::string map_path;  // resolved
  double duration = 30;
  int seed = 0;
  EgoSpec ego;
  TrafficSpec traffic;
  std::vector<ActorSpec> actors;
  std::vector<EventSpec> events;
  RenderSpec render;
};

// Resolves from/to routes and checks everything against the network; throws
// std::runtime_error("<file>: <key>: <what>") on the first problem.
void resolveAndCheck(ScenarioSpec& spec, const RoadNetwork& net);

}  // namespace invd
