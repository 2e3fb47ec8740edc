#include "sim/collision/infractions.h"

namespace invd {

InfractionChecker::InfractionChecker(const DrivableArea& area) : area_(area) {}

void InfractionChecker::check(const Scene& scene, double front_s_before, double front_s_after,
                              TickRecord& rec) {
  rec.off_road = area_.cornersOffRoad(scene.ego_box, kOffRoadTolerance);
  rec.red_light_crossed = red_lights_.update(front_s_before, front_s_after, scene.stop_lines);
  rec.ttc = timeToCollision(scene);
  // The lane test only matters for a lateral collision; skip it on the (usual) quiet tick.
  bool touching = false;
  for (const Agent& a : scene.agents)
    if (boxesOverlap(scene.ego_box, a.box)) {
      touching = true;
      break;
    }
  const int ego_lane = touching ? area_.laneContainingBox(scene.ego_box, kInLaneTolerance) : -1;
  rec.new_collisions = collisions_.update(scene, ego_lane);
}

}  // namespace invd
