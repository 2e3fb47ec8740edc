#include "sim/world/route_ahead.h"

#include <algorithm>

#include "sim/world/frames.h"
#include "sim/world/polyline.h"

namespace invd {

std::vector<Vec2> routeAhead(const Scene& scene) {
  std::vector<Vec2> points;
  if (!scene.route || scene.route->points.empty()) return points;
  const RoutePath& path = *scene.route;
  for (int k = 1; k <= kRouteAheadPoints; ++k) {
    const double s = std::clamp(scene.route_progress + k * kRouteAheadSpacing, 0.0, path.length());
    points.push_back(worldToEgo(scene.ego.pose, pointAt(path.points, path.s, s)));
  }
  return points;
}

}  // namespace invd
