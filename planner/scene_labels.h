// What a dataset sample holds about the scene now (ego status, command, target, and the map and
// agent labels in the perception range, ego frame): the labels of the expert dataset, and what a
// privileged planner on ground-truth perception is told. No images, no futures.
#pragma once

#include <vector>

#include "planner/dataset.h"
#include "sim/world/types.h"

namespace invd {

// `map` holds the world-frame elements near the ego (at least those that reach the perception
// range); each is clipped to the range and resampled to kMapPoints.
DatasetSample labelScene(const Scene& scene, const std::vector<MapElement>& map);

}  // namespace invd
