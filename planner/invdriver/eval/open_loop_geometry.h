// Geometry of the open-loop figures: polylines resampled for the Chamfer distance, oriented-box
// overlap (Boost.Geometry), the ego box along a plan and heading changes along a polyline.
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

}  // namespace invd
