// The renderer's static world, built once per scenario from the map: terrain, road surface,
// lane markings, curbs and sidewalks, zebra crossings and hashed roadside structures, in tiles.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "render/mesh.h"

namespace invd {

struct StaticScene {
  Vec2 origin{0, 0};                        // world point at the local frame's origin
  TiledMesh mesh;                           // local frame
  Vec2 terrain_lo{0, 0}, terrain_hi{0, 0};  // world box the terrain covers
};

// sun: unit vector towards the sun, world frame.
StaticScene buildStaticScene(const std::vector<MapElement>& elements, const DrivableArea& area,
                             const Eigen::Vector3d& sun);

// Point-in-drivable-area queries against lane and junction polygons.
class DrivableIndex {
 public:
  explicit DrivableIndex(const DrivableArea& area);
  bool contains(const Vec2& p) const;
  const std::vector<Polyline>& polygons() const { return polygons_; }

 private:
  std::vector<Polyline> polygons_;
  std::vector<std::pair<Vec2, Vec2>> bounds_;
};

}  // namespace invd
