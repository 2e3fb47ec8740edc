#include "sim/world/types.h"

#include <cmath>

namespace invd {

std::vector<Vec2> Box2::corners() const {
  const Vec2 f(std::cos(yaw), std::sin(yaw));
  const Vec2 l(-f.y(), f.x());
  const Vec2 c = centre();
  const double hl = 0.5 * length, hw = 0.5 * width;
  return {c + hl * f + hw * l, c - hl * f + hw * l, c - hl * f - hw * l, c + hl * f - hw * l};
}

const char* toString(MapClass c) {
  switch (c) {
    case MapClass::divider:
      return "divider";
    case MapClass::ped_crossing:
      return "ped_crossing";
    case MapClass::boundary:
      return "boundary";
  }
  return "?";
}

const char* toString(AgentClass c) {
  switch (c) {
    case AgentClass::car:
      return "car";
    case AgentClass::truck:
      return "truck";
    case AgentClass::bus:
      return "bus";
    case AgentClass::bicycle:
      return "bicycle";
    case AgentClass::motorcycle:
      return "motorcycle";
    case AgentClass::pedestrian:
      return "pedestrian";
  }
  return "?";
}

const char* toString(Command c) {
  switch (c) {
    case Command::right:
      return "right";
    case Command::left:
      return "left";
    case Command::straight:
      return "straight";
  }
  return "?";
}

const char* toString(LightState s) {
  switch (s) {
    case LightState::none:
      return "none";
    case LightState::green:
      return "green";
    case LightState::yellow:
      return "yellow";
    case LightState::red:
      return "red";
  }
  return "?";
}

bool isVulnerable(AgentClass c) { return c == AgentClass::pedestrian || c == AgentClass::bicycle; }

}  // namespace invd
