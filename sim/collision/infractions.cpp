#include "sim/collision/infractions.h"

#include <algorithm>
#include <cmath>

#include "sim/world/frames.h"

namespace invd {
namespace {

bool alongLane(double yaw, double lane_yaw) {
  return std::isfinite(lane_yaw) && std::abs(wrapAngle(yaw - lane_yaw)) <= 0.5 * M_PI;
}

}  // namespace

InfractionChecker::InfractionChecker(const DrivableArea& area, std::vector<int> corridor,
                                     double corridor_tolerance)
    : area_(area), corridor_(std::move(corridor)), corridor_tolerance_(corridor_tolerance) {
  std::sort(corridor_.begin(), corridor_.end());
}

bool InfractionChecker::wrongWay(const Pose2& c) const {
  const Vec2 p = c.position();
  const std::vector<int> lanes = area_.lanesNear(p, 0.0);
  if (lanes.empty() || area_.inJunction(p)) return false;
  bool any_direction = false;
  for (int lane : lanes) {
    const double dir = area_.laneDirection(lane, p);
    if (!std::isfinite(dir)) continue;
    any_direction = true;
    if (alongLane(c.yaw, dir)) return false;
  }
  return any_direction;
}

bool InfractionChecker::inCorridor(const Pose2& c) const {
  if (corridor_.empty()) return true;
  const Vec2 p = c.position();
  for (int lane : area_.lanesNear(p, corridor_tolerance_))
    if (std::binary_search(corridor_.begin(), corridor_.end(), lane) &&
        alongLane(c.yaw, area_.laneDirection(lane, p)))
      return true;
  return false;
}

void InfractionChecker::check(const Scene& scene, double front_s_before, double front_s_after,
                              TickRecord& rec) {
  const Pose2 centre{scene.ego_box.x, scene.ego_box.y, scene.ego_box.yaw};
  rec.off_road = area_.cornersOffRoad(scene.ego_box, kOffRoadTolerance);
  rec.wrong_way = wrongWay(centre);
  rec.in_corridor = inCorridor(centre);
  rec.red_light_crossed = red_lights_.update(front_s_before, front_s_after, scene.stop_lines);
  rec.ttc = timeToCollision(scene);
  rec.new_collisions = collisions_.update(scene, [this](const Box2& ego_box) {
    return area_.laneContainingBox(ego_box, kInLaneTolerance);
  });
}

}  // namespace invd
