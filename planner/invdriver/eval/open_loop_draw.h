// The BEV drawing of one open-loop prediction against its ground truth (PNG).
#pragma once

#include <string>

#include "planner/dataset.h"
#include "planner/invdriver/eval/prediction.h"

namespace invd {

// x forward up, y left to the left: GT map grey, predicted map by class, GT agents white
// outlines, confident predicted agents green with their modes, the expert future and the planned
// modes. The title is split onto lines at double spaces.
void drawOpenLoopBev(const DatasetSample& gt, const OpenLoopPrediction& p, const std::string& title,
                     const std::string& path);

}  // namespace invd
