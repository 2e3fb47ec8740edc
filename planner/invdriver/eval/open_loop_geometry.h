// Geometry of the open-loop figures: polylines resampled for the Chamfer distance, oriented-box
// overlap (Boost.Geometry), the ego box along a plan, heading changes along a polyline and the
// roughness (jerk, zig-zag) of a trajectory.
#pragma once

#include <utility>
#include <vector>

#include "sim/world/types.h"

namespace invd {

// n points evenly spaced along the polyline (closed: along the perimeter, back to the start).
Polyline resampleForChamfer(const Polyline& line, bool closed, int n);
// Symmetric Chamfer distance (mean of both directions' mean nearest-point distance) between the
// resampled polylines, metres.
double chamferDistance(const Polyline& a, bool a_closed, const Polyline& b, bool b_closed,
                       int n = 100);
// Exact oriented-box overlap (Boost.Geometry polygons); touching counts.
bool boxesIntersect(const Box2& a, const Box2& b);
// The ego box at each plan point: centre `rear_axle_to_centre` ahead of the rear axle, heading
// from the previous point (the origin before the first), kept when the ego hardly moves.
std::vector<Box2> egoBoxesAlong(const std::vector<Vec2>& rear_axle, const EgoGeometry& ego);
// Mean absolute heading change between consecutive segments (skipping segments < 0.1 m):
// {sum, count}.
std::pair<double, double> headingChanges(const std::vector<Vec2>& pts);

// Sums over a trajectory sampled every dt seconds (its first point is where it starts):
// jerk: the squared magnitudes of its third differences / dt^3 ((m/s^3)^2) and their count;
// oscillation: of consecutive pairs of heading changes larger than 1e-3 rad (segments >= 0.1 m),
// how many flip sign, and how many pairs. A straight or constant-curvature path has no flips; a
// zig-zag flips at every pair.
struct Roughness {
  double jerk_sq_sum = 0, jerk_n = 0;
  double flips = 0, pairs = 0;
  Roughness& operator+=(const Roughness& o);
};
Roughness trajectoryRoughness(const std::vector<Vec2>& pts, double dt);

}  // namespace invd
