// Hand-made scenes for the collision tests: an ego on the world x axis and agents around it.
#pragma once

#include <string>

#include "sim/world/frames.h"
#include "sim/world/types.h"

namespace invd {
namespace testing_scene {

inline Scene egoScene(double x, double y, double yaw, double speed) {
  Scene s;
  s.ego.pose = Pose2{x, y, yaw};
  s.ego.speed = speed;
  s.ego_box = egoBox(s.ego.pose, s.ego_geometry);
  return s;
}

// A car-sized agent moving along its heading.
inline Agent car(const std::string& id, double x, double y, double yaw, double speed,
                 double length = 4.0, double width = 1.8) {
  Agent a;
  a.id = id;
  a.box = Box2{x, y, yaw, length, width};
  a.speed = speed;
  a.velocity = speed * Vec2(std::cos(yaw), std::sin(yaw));
  return a;
}

}  // namespace testing_scene
}  // namespace invd
