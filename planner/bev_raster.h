// Dense BEV targets drawn from a sample's labels (no torch): drivable area, dividers,
// boundaries, crossings, vehicle and pedestrian occupancy on a BEV grid, and CenterPoint-style
// centre heatmaps with box regression targets at the agents' centres.
#pragma once

#include <array>
#include <vector>

#include "planner/dataset.h"

namespace invd {

// Rows along y from y_min, columns along x from x_min; cell (r, c) is centred at
// (x_min + (c + 0.5) dx, y_min + (r + 0.5) dy), ego frame.
struct BevGrid {
  int width = 50, height = 25;
  double x_min = -kRangeX, x_max = kRangeX, y_min = -kRangeY, y_max = kRangeY;
  double dx() const { return (x_max - x_min) / width; }
  double dy() const { return (y_max - y_min) / height; }
  Vec2 centre(int row, int col) const {
    return {x_min + (col + 0.5) * dx(), y_min + (row + 0.5) * dy()};
  }
  // The cell holding p, or false outside the grid.
  bool cellOf(const Vec2& p, int* row, int* col) const;
};

enum BevRasterChannel { kDrivable, kDivider, kBoundary, kCrossing, kVehicle, kPedestrian };
constexpr int kBevRasterChannels = 6;
constexpr std::array<const char*, kBevRasterChannels> kBevRasterNames = {
    "drivable", "divider", "boundary", "crossing", "vehicle", "pedestrian"};
// Box regression at a centre: offset of the centre from its cell's centre (cells), log length,
// log width, sin and cos of the yaw, velocity (m/s).
constexpr int kBevBoxCode = 8;

struct BevRaster {
  BevGrid grid;
  // Per channel, one 0/1 byte per cell, row-major.
  std::array<std::vector<uint8_t>, kBevRasterChannels> cells;
  // Whether the channel's target is known: drivable only for samples that carry the mask.
  std::array<bool, kBevRasterChannels> known{};
  std::vector<float> heatmap;  // per cell: the largest Gaussian of any agent centre, 1 at peaks
  std::vector<float> boxes;    // per cell kBevBoxCode values, set at the peaks
  std::vector<uint8_t> peaks;  // per cell: an agent's centre lies in it
};

// Drivable: the share of the sample's mask cells centred in a grid cell that are drivable is at
// least a half. Lines (dividers, boundaries, a crossing's outline) mark every cell that a point
// every quarter metre along them falls in; a crossing's polygon also marks the cells whose
// centre it holds. Agents mark the cells whose centre their box holds and the cell of their
// centre; bicycles and motorcycles count as vehicles. Heatmap: exp(-d^2 / (2 sigma^2)) over cell
// distances d from each agent's centre cell, sigma a sixth of the box's diagonal in cells (at
// least a half cell).
BevRaster rasterize(const DatasetSample& sample, const BevGrid& grid);

// An agent read back from a centre heatmap: its box, velocity and the peak's value.
struct BevCentre {
  Box2 box;
  Vec2 velocity{0, 0};
  double score = 0;
};

// CenterPoint's decoding, rasterize's heatmap and boxes read backwards: each cell whose value
// (a probability) reaches min_score and is the largest of its 3 x 3 neighbourhood (of equal
// values the first in row-major order) is an agent, its box from the cell's code; best first,
// at most max_count. heatmap: one value per cell; boxes: kBevBoxCode per cell, as BevRaster's.
std::vector<BevCentre> decodeCentres(const std::vector<float>& heatmap,
                                     const std::vector<float>& boxes, const BevGrid& grid,
                                     double min_score = 0.05, size_t max_count = 64);

}  // namespace invd
