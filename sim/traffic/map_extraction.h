// Extracts the planner's map classes (dividers, road boundaries, pedestrian crossings) and the
// drivable area from a network, once per scenario, plus a spatial lookup of elements near a point.
#pragma once

#include "sim/traffic/network.h"

namespace invd {

struct ExtractedMap {
  std::vector<MapElement> elements;
  std::vector<std::pair<Vec2, Vec2>> bounds;  // axis-aligned min/max of each element
  DrivableArea drivable;

  // Elements with some part inside a radius of `centre` (bounding-box test).
  std::vector<MapElement> near(const Vec2& centre, double radius) const;
};

// Dividers: between same-direction car lanes, and the centre line of two-way roads.
// Boundaries: the outer borders of car lanes (and the left border of one-way roads).
// Crossings: closed polygons from crossing lanes. Drivable: car lanes, internal lanes, junctions.
ExtractedMap extractMap(const RoadNetwork& net);

// The route's corridor: indices into area.lanes of every car lane of the route's edges and of
// the junction connections (internal lanes) from each route edge to the next. Progress counts
// only inside it (METRICS.md route_completion).
std::vector<int> routeCorridor(const RoadNetwork& net, const DrivableArea& area,
                               const std::vector<std::string>& route_edges);

}  // namespace invd
