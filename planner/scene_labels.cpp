#include "planner/scene_labels.h"

#include <cmath>

#include "sim/world/frames.h"
#include "sim/world/polyline.h"
#include "sim/world/route_ahead.h"

namespace invd {
namespace {

const Vec2 kLo(-kRangeX, -kRangeY), kHi(kRangeX, kRangeY);

bool inRange(const Vec2& p) {
  return p.x() >= kLo.x() && p.x() <= kHi.x() && p.y() >= kLo.y() && p.y() <= kHi.y();
}

}  // namespace

DatasetSample labelScene(const Scene& scene, const std::vector<MapElement>& map) {
  DatasetSample s;
  const Pose2& ego = scene.ego.pose;
  s.time = scene.time;
  s.speed = scene.ego.speed;
  s.accel = scene.ego.accel;
  s.yaw_rate = scene.ego.yaw_rate;
  s.command = scene.command;
  s.target = worldToEgo(ego, scene.target);
  s.route = routeAhead(scene);
  for (const MapElement& el : map) {
    Polyline local;
    for (const auto& p : el.points) local.push_back(worldToEgo(ego, p));
    if (el.closed) {
      const Polyline cut = clipPolygonToBox(local, kLo, kHi);
      if (!cut.empty()) s.map.push_back({el.cls, resampleClosed(cut, kMapPoints), true});
    } else {
      for (const Polyline& part : clipToBox(local, kLo, kHi))
        if (length(part) > 1.0) s.map.push_back({el.cls, resample(part, kMapPoints), false});
    }
  }
  for (const Agent& a : scene.agents) {
    const Vec2 c = worldToEgo(ego, a.box.centre());
    if (!inRange(c)) continue;
    SampleAgent g;
    g.id = a.id;
    g.cls = a.cls;
    g.box = {c.x(), c.y(), wrapAngle(a.box.yaw - ego.yaw), a.box.length, a.box.width};
    g.height = a.height;
    const double cy = std::cos(ego.yaw), sy = std::sin(ego.yaw);
    g.velocity = {cy * a.velocity.x() + sy * a.velocity.y(),
                  -sy * a.velocity.x() + cy * a.velocity.y()};
    s.agents.push_back(std::move(g));
  }
  return s;
}

}  // namespace invd
