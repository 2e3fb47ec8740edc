// The renderer's per-tick geometry: agents as shaded boxes (body, cabin, wheels; pedestrians with
// heads), their ground shadows, traffic-light heads and stop bars at the scene's stop lines,
// debug markers, and a ground plane around the ego.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "render/mesh.h"

namespace invd {

struct DebugMarker {
  Eigen::Vector3d world;  // centre, world frame
  Rgb colour;
  double size = 0.4;  // cube edge, metres; drawn emissive (exact colour unless fogged)
};

struct DynamicGeometry {
  std::vector<Vertex> opaque;
  std::vector<TiledMesh::Tile> objects;  // one vertex range of `opaque` per object, for culling
  std::vector<Vertex> shadows;           // multiplied onto what is below
};

// ground_plane: add a grass plane of half size far + 50 m around the ego (for maps without
// terrain, or an ego near the terrain's edge).
void buildDynamicScene(const Scene& scene, const std::vector<DebugMarker>& markers,
                       const Eigen::Vector3d& sun, const Vec2& origin, double far,
                       bool ground_plane, DynamicGeometry* out);

// Vehicle body colour for an agent id (stable across runs).
Rgb agentColour(const std::string& id);

}  // namespace invd
