// Polyline helpers: arc length, projection, interpolation, offsetting, resampling.
#pragma once

#include "sim/world/types.h"

namespace invd {

std::vector<double> arcLengths(const Polyline& line);
double length(const Polyline& line);

struct Projection {
  double s = 0;        // arc length of the foot point
  double lateral = 0;  // signed distance, positive to the left of the direction of travel
  size_t segment = 0;
};
// Projects p onto line; segments [first, last) are searched (last = 0 means all).
Projection project(const Polyline& line, const std::vector<double>& s, const Vec2& p,
                   size_t first = 0, size_t last = 0);

Vec2 pointAt(const Polyline& line, const std::vector<double>& s, double at);
double headingAt(const Polyline& line, const std::vector<double>& s, double at);

// Offsets a polyline sideways (positive = left).
Polyline offset(const Polyline& line, double distance);
// n points evenly spaced in arc length (n >= 2).
Polyline resample(const Polyline& line, size_t n);
// n points evenly spaced along a closed polygon's perimeter, starting at its first vertex.
Polyline resampleClosed(const Polyline& polygon, size_t n);
// The parts of a polyline inside the axis-aligned box [lo, hi] (Liang-Barsky per segment).
std::vector<Polyline> clipToBox(const Polyline& line, const Vec2& lo, const Vec2& hi);
// A polygon clipped to the box (Sutherland-Hodgman); empty if nothing is inside.
Polyline clipPolygonToBox(const Polyline& polygon, const Vec2& lo, const Vec2& hi);

// Signed curvature of a path at arc length `at`, from headings `ds` apart.
double curvatureAt(const Polyline& line, const std::vector<double>& s, double at, double ds = 2.0);

}  // namespace invd
