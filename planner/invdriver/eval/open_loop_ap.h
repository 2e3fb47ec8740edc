// Average precision of the open-loop figures from scored detections: VOC "area" AP (MapTR's map
// AP) and nuScenes' detection AP.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace invd {

// VOC "area" AP (MapTR) and nuScenes AP (101-point, min recall / precision 0.1) from detections
// (score, tp) and the ground-truth count.
double apArea(std::vector<std::pair<double, bool>> dets, size_t num_gt);
double apNuScenes(std::vector<std::pair<double, bool>> dets, size_t num_gt);

}  // namespace invd
