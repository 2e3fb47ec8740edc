// Point and box queries against the drivable area (lane outlines and junction shapes), built
// once per scenario into a Boost.Geometry R-tree of polygon bounding boxes.
#pragma once

#include <memory>
#include <vector>

#include "sim/world/types.h"

namespace invd {

class DrivableAreaIndex {
 public:
  // Polygons may be open or closed, either orientation, non-convex; those with fewer than
  // three points are ignored. An empty area makes every point off road.
  explicit DrivableAreaIndex(const DrivableArea& area);
  ~DrivableAreaIndex();
  DrivableAreaIndex(DrivableAreaIndex&&) noexcept;
  DrivableAreaIndex& operator=(DrivableAreaIndex&&) noexcept;

  // 0 inside any lane or junction polygon, else the distance to the nearest one (infinity
  // when there is none).
  double distanceOutside(const Vec2& p) const;
  // Whether p lies within `tolerance` of some polygon (cheaper than distanceOutside).
  bool nearDrivable(const Vec2& p, double tolerance) const;
  // Whether any corner of the box is more than `tolerance` outside the drivable area.
  bool cornersOffRoad(const Box2& box, double tolerance = 0.3) const;
  // Index into DrivableArea::lanes of a lane whose polygon holds all four corners (each within
  // `tolerance`), or -1: the box is not fully inside one lane. Junctions are not lanes.
  int laneContainingBox(const Box2& box, double tolerance = 0.1) const;

  size_t polygonCount() const;  // lanes and junctions used

  // Lanes (indices into DrivableArea::lanes) whose polygon lies within `tolerance` of p.
  std::vector<int> lanesNear(const Vec2& p, double tolerance) const;
  bool inJunction(const Vec2& p) const;
  // Driving direction (yaw) of a lane at the point of its centre line nearest p; NaN when the
  // area gave the lane no centre line.
  double laneDirection(int lane, const Vec2& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace invd
