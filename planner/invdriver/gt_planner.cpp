#include "planner/invdriver/gt_planner.h"

#include <stdexcept>

#include "planner/invdriver/model/perception_noise.h"
#include "planner/scene_labels.h"

namespace invd {

InvDriverGtPlanner::InvDriverGtPlanner(std::unique_ptr<InvDriverPlanner> planner)
    : planner_(std::move(planner)) {
  if (!planner_ || !groundTruthPerception(planner_->config()))
    throw std::invalid_argument("InvDriverGtPlanner needs an InVDriver on ground-truth perception");
}

Plan InvDriverGtPlanner::planWithScene(const Observation&, const Scene& scene) {
  // Scene::map holds the elements near the ego (the loop fills it: needsSceneMap).
  return planner_->planScene(labelScene(scene, scene.map), noiseKey("", 0, scene.time));
}

}  // namespace invd
