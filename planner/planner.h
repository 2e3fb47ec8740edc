// The Planner interface every driving policy implements, with the Observation it reads. A
// planner sees the world only through the Observation; only a PrivilegedPlanner is handed the
// ground-truth Scene (planFrom), so a learned planner cannot read it by construction.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/world/camera_image.h"
#include "sim/world/plan.h"
#include "sim/world/types.h"

namespace invd {

struct Observation {
  double time = 0;
  std::vector<CameraImage> images;  // the six views (empty for planners that do not need them)
  double speed = 0, accel = 0, yaw_rate = 0;
  Command command = Command::straight;
  Vec2 target{0, 0};        // navigation target point, ego frame (the route point 30 m ahead)
  std::vector<Vec2> route;  // the route ahead (sim/world/route_ahead.h), ego frame
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  // Whether it is a PrivilegedPlanner: only those read the ground-truth Scene.
  bool privileged() const;
  // sumo-expert: SUMO drives the ego; plan() is not called.
  virtual bool sumoDrivesEgo() const { return false; }
  virtual bool needsImages() const { return false; }
  // Whether it reads Scene::map (the map elements near the ego); privileged planners only.
  virtual bool needsSceneMap() const { return false; }
  virtual Plan plan(const Observation& obs) = 0;
};

// A planner that reads the ground truth (IDM, the expert, a teacher): the loop hands it the
// Scene. It implements planWithScene; plan(obs) alone throws std::logic_error.
class PrivilegedPlanner : public Planner {
 public:
  Plan plan(const Observation& obs) final;
  Plan plan(const Observation& obs, const Scene& scene) { return planWithScene(obs, scene); }

 protected:
  virtual Plan planWithScene(const Observation& obs, const Scene& scene) = 0;
};

inline bool Planner::privileged() const {
  return dynamic_cast<const PrivilegedPlanner*>(this) != nullptr;
}

inline Plan PrivilegedPlanner::plan(const Observation&) {
  throw std::logic_error(name() + " is privileged: it plans from the ground-truth Scene");
}

// The one way the loop calls a planner: the Scene goes to a PrivilegedPlanner only, every
// other planner gets the Observation alone.
inline Plan planFrom(Planner& planner, const Observation& obs, const Scene& scene) {
  if (auto* p = dynamic_cast<PrivilegedPlanner*>(&planner)) return p->plan(obs, scene);
  return planner.plan(obs);
}

}  // namespace invd
