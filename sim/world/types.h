// Value types shared by every layer: poses, boxes, polylines, map elements, agents, the ego,
// and the per-tick Scene snapshot. World frame: SUMO network metres, x east, y north, yaw CCW.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace invd {

using Vec2 = Eigen::Vector2d;
using Polyline = std::vector<Vec2>;

struct Pose2 {
  double x = 0, y = 0, yaw = 0;
  Vec2 position() const { return {x, y}; }
};

// Oriented box on the ground plane: centre, heading, length along heading, width across.
struct Box2 {
  double x = 0, y = 0, yaw = 0, length = 0, width = 0;
  Vec2 centre() const { return {x, y}; }
  // Corners counter-clockwise starting front-left.
  std::vector<Vec2> corners() const;
};

enum class MapClass { divider, ped_crossing, boundary };
enum class AgentClass { car, truck, bus, bicycle, motorcycle, pedestrian };
enum class Command { right, left, straight };  // VAD's mode order
enum class LightState { none, green, yellow, red };

const char* toString(MapClass c);
const char* toString(AgentClass c);
const char* toString(Command c);
const char* toString(LightState s);
bool isVulnerable(AgentClass c);  // pedestrian or cyclist

struct MapElement {
  MapClass cls = MapClass::divider;
  Polyline points;  // world frame; closed polygons do not repeat the first point
  bool closed = false;
};

struct Agent {
  std::string id;
  AgentClass cls = AgentClass::car;
  Box2 box;
  double height = 1.5;
  double speed = 0;  // m/s along heading
  Vec2 velocity{0, 0};
  double accel = 0;
};

// Geometry of the controlled vehicle (VAD's ego box, nuScenes rear-axle origin).
struct EgoGeometry {
  double length = 4.084;
  double width = 1.85;
  double height = 1.56;
  double rear_axle_to_centre = 1.3;  // box centre ahead of the rear-axle midpoint
  double wheelbase = 2.588;
  double frontOffset() const { return rear_axle_to_centre + 0.5 * length; }
};

struct EgoState {
  Pose2 pose;  // rear-axle midpoint
  double speed = 0, accel = 0, yaw_rate = 0, steer = 0;
};

// A signalised stop line on the ego route, at arc length `s` along the route path.
struct StopLine {
  double s = 0;
  Vec2 position{0, 0};
  LightState state = LightState::none;
};

// The ego route as one drivable lane-level path in the world frame.
struct RoutePath {
  std::vector<std::string> edges;
  Polyline points;
  std::vector<double> s;            // arc length at each point
  std::vector<double> speed_limit;  // speed limit of the segment starting at each point
  std::vector<double> turn_sign;    // +1 left turn, -1 right, 0 straight, per segment (junctions)
  double length() const { return s.empty() ? 0.0 : s.back(); }
};

// Where the ego may drive: lane outlines and junction shapes, closed polygons (world frame).
struct DrivableArea {
  std::vector<Polyline> lanes;
  // Centre line of lanes[i] in its driving direction, and its SUMO lane id. Either may be left
  // empty (hand-made areas): a lane without a centre line has no direction to drive against.
  std::vector<Polyline> lane_centres;
  std::vector<std::string> lane_ids;
  std::vector<Polyline> junctions;
};

// What became of one scripted event of a scenario: applied at `time` to `agent`, or skipped
// with the reason.
struct EventOutcome {
  size_t index = 0;  // position in the scenario's events list
  std::string type;
  double at = 0;
  bool applied = false;
  double time = 0;
  std::string agent;
  std::string reason;  // why it was skipped
};

struct Scene {
  double time = 0;
  EgoState ego;
  EgoGeometry ego_geometry;
  Box2 ego_box;
  std::vector<Agent> agents;
  std::vector<StopLine> stop_lines;  // signalised stop lines on the route with current states
  std::vector<MapElement> map;       // map elements within reach of the ego (world frame)
  const RoutePath* route = nullptr;  // owned by the traffic layer, valid for the scenario
  double route_progress = 0;         // arc length of the rear axle along the route path
  double speed_limit = 13.9;         // at the ego position
  Command command = Command::straight;
  Vec2 target{0, 0};  // world frame: the route point kTargetDistance ahead (navigation input)
};

}  // namespace invd
