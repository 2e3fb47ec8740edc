// CPU-side geometry for the renderer: coloured triangle lists in a local frame (world minus an
// origin, so floats keep centimetres at SUMO's 1e4 m coordinates), Lambert shading baked into
// vertex colours, boxes, ribbons, dashes, polygon triangulation and spatial tiles. No GL here.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "sim/world/types.h"

namespace invd {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
};

struct Vertex {
  float x, y, z;
  uint8_t r, g, b, emissive;  // emissive 255: not shaded, not darkened, less fogged
};
static_assert(sizeof(Vertex) == 16, "vertex layout");

// Triangles (index triples) of a simple polygon, by ear clipping; either orientation.
std::vector<std::array<int, 3>> triangulate(const Polyline& polygon);
bool insidePolygon(const Polyline& polygon, const Vec2& p);

// A deterministic hash in [0, 1) of a string or of a quantised position (and a salt).
double hash01(const std::string& s, int salt = 0);
double hash01(const Vec2& p, double cell, int salt = 0);

class MeshBuilder {
 public:
  // sun: unit vector towards the sun (world frame); origin: subtracted from every world point.
  MeshBuilder(const Eigen::Vector3d& sun, const Vec2& origin);

  std::vector<Vertex> vertices;

  Rgb shade(Rgb base, const Eigen::Vector3d& normal) const;
  void triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                Rgb colour, bool emissive = false);
  // Quad a-b-c-d (in order), coloured as shaded by `normal`; emissive quads are not shaded.
  void quad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
            const Eigen::Vector3d& d, Rgb base, const Eigen::Vector3d& normal,
            bool emissive = false);
  // Oriented box on the ground plane from z0 to z1; `top` colours the top face.
  void box(const Vec2& centre, double yaw, double length, double width, double z0, double z1,
           Rgb side, Rgb top);
  void box(const Vec2& centre, double yaw, double length, double width, double z0, double z1,
           Rgb colour) {
    box(centre, yaw, length, width, z0, z1, colour, colour);
  }
  // Horizontal polygon at height z.
  void polygon(const Polyline& points, double z, Rgb colour);
  // Horizontal strip of half width `half` along a polyline at height z.
  void ribbon(const Polyline& line, double half, double z, Rgb colour);
  // Dashes of `dash` metres every `period` metres along a polyline.
  void dashes(const Polyline& line, double half, double z, double dash, double period, Rgb colour);

  Eigen::Vector3d local(const Vec2& world, double z) const {
    return {world.x() - origin_.x(), world.y() - origin_.y(), z};
  }

 private:
  Eigen::Vector3d sun_;
  Vec2 origin_;
};

// Triangles grouped into square tiles (by triangle centroid) for culling: each tile is a
// contiguous vertex range with the bounds of its triangles (local frame).
struct TiledMesh {
  struct Tile {
    int first = 0, count = 0;
    Eigen::Vector3f lo, hi;
  };
  std::vector<Vertex> vertices;
  std::vector<Tile> tiles;
};
TiledMesh tile(const std::vector<Vertex>& triangles, double tile_size);

// A sub-range [from, to] of a polyline by arc length (s from arcLengths).
Polyline slice(const Polyline& line, const std::vector<double>& s, double from, double to);

}  // namespace invd
