// The Planner interface every driving policy implements, with the Observation it reads and the
// Plan it returns (ego frame: x forward, y left, origin at the rear axle).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/world/types.h"

namespace invd {

struct CameraImage {
  std::string camera;  // CAM_FRONT, ...
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // height * width * 3, row-major
};

struct Observation {
  double time = 0;
  std::vector<CameraImage> images;  // the six views (empty for planners that do not need them)
  double speed = 0, accel = 0, yaw_rate = 0;
  Command command = Command::straight;
  Vec2 target{0, 0};  // navigation target point, ego frame (the route point 30 m ahead)
};

// One planned mode: future rear-axle positions at dt, 2 dt, ... in the ego frame at plan time.
struct Trajectory {
  std::vector<Vec2> points;
  double score = 0;
};

// What a learned planner perceived, for drawing (ego frame).
struct PlanDebug {
  std::vector<MapElement> map;
  std::vector<Agent> agents;
  std::vector<std::vector<Polyline>> agent_futures;  // per agent, per mode
};

struct Plan {
  std::vector<Trajectory> modes;
  int chosen = 0;
  double dt = 0.5;
  PlanDebug debug;
  const Trajectory& best() const { return modes.at(size_t(chosen)); }
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  // Privileged planners read the ground-truth Scene; others must use only the Observation.
  virtual bool privileged() const { return false; }
  // sumo-expert: SUMO drives the ego; plan() is not called.
  virtual bool sumoDrivesEgo() const { return false; }
  virtual bool needsImages() const { return false; }
  virtual Plan plan(const Observation& obs, const Scene& scene) = 0;
};

}  // namespace invd
