// The route ahead as a planner reads it: points of the route path every kRouteAheadSpacing metres
// of arc length past the ego's rear axle, the last at the navigation target's 30 m, ego frame.
#pragma once

#include <vector>

#include "sim/world/types.h"

namespace invd {

constexpr int kRouteAheadPoints = 6;
constexpr double kRouteAheadSpacing = 5.0;

// Clamped to the path's end where it ends sooner; empty when the scene has no route.
std::vector<Vec2> routeAhead(const Scene& scene);

}  // namespace invd
