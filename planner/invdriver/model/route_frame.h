// The plan in the route's frame: a head that outputs (arc length along the route ahead, lateral
// offset to its left) instead of ego-frame (x, y), so that a plan of zero offset follows the
// route's bends and rings by construction and the network learns the speed and the deviations.
#pragma once

#include <torch/torch.h>

namespace invd {

// sd (B, ..., 2): (s, d) metres; route (B, R, 2): the route ahead, ego frame (sim/world/
// route_ahead.h). The reference polyline runs from the ego origin through the route points,
// extended straight beyond both ends (a route clamped at its end, or all at the origin, extends
// along its last direction, or the ego's x axis); s is arc length along it, d the offset along
// its left normal, blended between segments so that the map is continuous. -> (B, ..., 2)
// ego-frame metres, differentiable in sd.
torch::Tensor routeFrameToEgo(const torch::Tensor& sd, const torch::Tensor& route);

}  // namespace invd
